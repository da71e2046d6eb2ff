// The `linear` shape plugin, loaded from its .so: the shared property checks
// (tests/support/shape_checks.hpp) in 2-D and 3-D, on a uniform and on a graded grid.
#include "shape_checks.hpp"

namespace {

using namespace tsuchi;

template <int Dim>
void check_linear(bool graded) {
  Registry registry;
  auto shape = test::make_shape<Dim>(registry, "linear", ParameterSet{});
  EXPECT_EQ(shape->support_width(), 2);
  EXPECT_TRUE(shape->supports_graded_grid());
  const GridGeometry<Dim> g = graded ? test::graded_test_grid<Dim>() : test::test_grid<Dim>();
  const double half = g.cell_size / 4;
  // Away from faces the gradient is smooth; at a face it jumps, so the finite-difference
  // check runs on the random positions only.
  test::check_properties(
      *shape, g, test::sample_positions(g, half, 200), half, [](const double*) { return true; },
      200);
}

TEST(LinearShape, TwoDimensional) {
  check_linear<2>(false);
}
TEST(LinearShape, ThreeDimensional) {
  check_linear<3>(false);
}
TEST(LinearShape, GradedTwoDimensional) {
  check_linear<2>(true);
}
TEST(LinearShape, GradedThreeDimensional) {
  check_linear<3>(true);
}

// On a graded axis each cell's hats are its own: at a quarter of a cell of width w the
// weights are 3/4 and 1/4 and the gradients -+1/w, in the coarse and in the finest cells.
TEST(LinearShape, GradedCellsUseTheirOwnWidth) {
  Registry registry;
  auto shape = test::make_shape<2>(registry, "linear", ParameterSet{});
  const GridGeometry<2> g = test::graded_test_grid<2>();
  for (int c : {0, 4, 9, g.cells[0] - 1}) {
    const double w = g.cell_width(0, c), y = g.origin[1] + 0.5 * g.cell_width(1, 0);
    const auto r = test::evaluate(*shape, g, {g.node_coordinate(0, c) + 0.25 * w, y}, 0.0);
    ASSERT_EQ(r.outside, -1);
    EXPECT_EQ(g.multi(r.table.node(0, 0))[0], c);
    EXPECT_NEAR(r.table.weight[0] + r.table.weight[2], 0.75, 1e-14) << c;
    EXPECT_NEAR(r.table.weight[1] + r.table.weight[3], 0.25, 1e-14) << c;
    EXPECT_NEAR(r.table.gradient[0] + r.table.gradient[4], -1.0 / w, 1e-10) << c;
  }
}

}  // namespace
