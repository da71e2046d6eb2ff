// The `linear` shape plugin, loaded from its .so: the shared property checks
// (tests/support/shape_checks.hpp) in 2-D and 3-D.
#include "shape_checks.hpp"

namespace {

using namespace tsuchi;

template <int Dim>
void check_linear() {
  Registry registry;
  auto shape = test::make_shape<Dim>(registry, "linear", ParameterSet{});
  EXPECT_EQ(shape->support_width(), 2);
  const GridGeometry<Dim> g = test::test_grid<Dim>();
  const double half = g.cell_size / 4;
  // Away from faces the gradient is smooth; at a face it jumps, so the finite-difference
  // check runs on the random positions only.
  test::check_properties(
      *shape, g, test::sample_positions(g, half, 200), half, [](const double*) { return true; },
      200);
}

TEST(LinearShape, TwoDimensional) {
  check_linear<2>();
}
TEST(LinearShape, ThreeDimensional) {
  check_linear<3>();
}

}  // namespace
