// The `bspline` plugin, loaded from its .so: the shared property checks in 2-D and 3-D
// (including the half cells next to the grid boundary, where the modified functions apply),
// the interior weights against the quadratic B-spline formula, and interpolation at the
// boundary.
#include <cmath>

#include "shape_checks.hpp"

namespace {

using namespace tsuchi;

double quadratic_bspline(double u) {  // u = (x - x_i) / h
  const double a = std::fabs(u);
  if (a <= 0.5) return 0.75 - a * a;
  if (a <= 1.5) return 0.5 * (1.5 - a) * (1.5 - a);
  return 0.0;
}

template <int Dim>
void check_bspline() {
  Registry registry;
  auto shape = test::make_shape<Dim>(registry, "bspline", ParameterSet{});
  EXPECT_EQ(shape->support_width(), 3);
  const GridGeometry<Dim> g = test::test_grid<Dim>();
  const double half = g.cell_size / 4;
  const auto x = test::sample_positions(g, half, 200);  // C1: finite differences everywhere
  test::check_properties(
      *shape, g, x, half, [](const double*) { return true; }, static_cast<int>(x.size() / Dim));
  // the smallest grid allowed, two cells per direction
  GridGeometry<Dim> small = g;
  for (int d = 0; d < Dim; ++d) {
    small.cells[d] = 2;
    small.nodes[d] = 3;
  }
  const auto xs = test::sample_positions(small, half, 50);
  test::check_properties(
      *shape, small, xs, half, [](const double*) { return true; },
      static_cast<int>(xs.size() / Dim));
}

TEST(BSpline, TwoDimensional) {
  check_bspline<2>();
}
TEST(BSpline, ThreeDimensional) {
  check_bspline<3>();
}

TEST(BSpline, InteriorWeightsAndBoundaryInterpolation) {
  Registry registry;
  auto shape = test::make_shape<2>(registry, "bspline", ParameterSet{});
  const GridGeometry<2> g = test::test_grid<2>();
  const double h = g.cell_size;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(1.5 * h, 6.5 * h);  // no boundary node involved
  std::vector<double> x;
  for (int k = 0; k < 100; ++k) x.insert(x.end(), {g.origin[0] + u(rng), g.origin[1] + u(rng)});
  const auto r = test::evaluate(*shape, g, x, h / 4);
  for (int p = 0; p < 100; ++p)
    for (int s = 0; s < 9; ++s) {
      const auto xi = g.node_position(r.table.node(p, s));
      EXPECT_NEAR(
          r.table.weight[p * 9 + s],
          quadratic_bspline((x[2 * p] - xi[0]) / h) * quadratic_bspline((x[2 * p + 1] - xi[1]) / h),
          1e-14);
    }
  // On the boundary x = origin the boundary node carries the whole weight (per direction);
  // in the half cell next to it the modified functions are linear: N_0 = 1 - t, N_1 = t.
  const double y = g.origin[1] + 4.0 * h;  // on a node line in y: weight 3/4 there
  for (double t : {0.0, 0.1, 0.3, 0.49}) {
    const auto b = test::evaluate(*shape, g, {g.origin[0] + t * h, y}, h / 4);
    double n0 = 0.0, n1 = 0.0;
    for (int s = 0; s < 9; ++s) {
      const auto xi = g.node_position(b.table.node(0, s));
      if (std::fabs(xi[1] - y) > 1e-12) continue;
      if (std::fabs(xi[0] - g.origin[0]) < 1e-12) n0 = b.table.weight[s] / 0.75;
      if (std::fabs(xi[0] - g.origin[0] - h) < 1e-12) n1 = b.table.weight[s] / 0.75;
    }
    EXPECT_NEAR(n0, 1.0 - t, 1e-14) << t;
    EXPECT_NEAR(n1, t, 1e-14) << t;
  }
}

}  // namespace
