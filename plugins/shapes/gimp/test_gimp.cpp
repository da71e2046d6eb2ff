// The `gimp` plugin, loaded from its .so: the shared property checks for uGIMP and cpGIMP in
// 2-D and 3-D at 1, 2 and 3 particles per cell; the weights against the piecewise 1-D formulas
// of Bardenhagen & Kober (2004); cpGIMP's half-widths from F; clipping at the grid boundary.
#include <cmath>

#include "shape_checks.hpp"

namespace {

using namespace tsuchi;

ParameterSet variant(const std::string& name) {
  ParameterSet p;
  p.set("variant", name, {});
  return p;
}

// The 1-D GIMP weight as the issue and the paper write it (L cell size, l half-width <= L/2).
double piecewise_gimp(double xi, double L, double l) {
  const double a = std::fabs(xi);
  if (a < l) return 1.0 - (xi * xi + l * l) / (2.0 * L * l);
  if (a < L - l) return 1.0 - a / L;
  if (a < L + l) return (L + l - a) * (L + l - a) / (4.0 * L * l);
  return 0.0;
}

template <int Dim>
void check_gimp(const std::string& name) {
  Registry registry;
  auto shape = test::make_shape<Dim>(registry, "gimp", variant(name));
  EXPECT_EQ(shape->support_width(), 3);
  const GridGeometry<Dim> g = test::test_grid<Dim>();
  for (int per_cell : {1, 2, 3}) {
    const double half = g.cell_size / (2.0 * per_cell);
    // Linear completeness holds where the particle's domain lies inside the grid.
    auto inside = [&](const double* x) {  // with a margin for the finite differences
      for (int d = 0; d < Dim; ++d)
        if (x[d] - half < g.origin[d] + 1e-5 || x[d] + half > g.upper()[d] - 1e-5) return false;
      return true;
    };
    const auto x = test::sample_positions(g, half, 150);
    test::check_properties(*shape, g, x, half, inside, static_cast<int>(x.size() / Dim));
    if (name == "cpGIMP") {  // half-widths from a stretched and sheared F (2-D or 3-D)
      std::vector<double> F(Dim * Dim, 0.0);
      for (int d = 0; d < Dim; ++d) F[d * Dim + d] = d == 0 ? 1.3 : 0.8;
      F[1] = 0.2;
      const double lx = std::min(0.5 * g.cell_size, (1.3 + 0.2) * half);
      auto inside_f = [&](const double* p) {
        if (p[0] - lx < g.origin[0] + 1e-5 || p[0] + lx > g.upper()[0] - 1e-5) return false;
        for (int d = 1; d < Dim; ++d)
          if (p[d] - half < g.origin[d] + 1e-5 || p[d] + half > g.upper()[d] - 1e-5) return false;
        return true;
      };
      test::check_properties(*shape, g, x, half, inside_f, static_cast<int>(x.size() / Dim), F);
    }
  }
}

TEST(Gimp, UGimpTwoDimensional) {
  check_gimp<2>("uGIMP");
}
TEST(Gimp, UGimpThreeDimensional) {
  check_gimp<3>("uGIMP");
}
TEST(Gimp, CpGimpTwoDimensional) {
  check_gimp<2>("cpGIMP");
}
TEST(Gimp, CpGimpThreeDimensional) {
  check_gimp<3>("cpGIMP");
}

TEST(Gimp, MatchesThePiecewiseFormulas) {
  Registry registry;
  auto shape = test::make_shape<2>(registry, "gimp", variant("uGIMP"));
  const GridGeometry<2> g = test::test_grid<2>();
  const double L = g.cell_size;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(2.0 * L, 6.0 * L);
  for (double half : {L / 2, L / 4, L / 6}) {
    std::vector<double> x;
    for (int k = 0; k < 100; ++k) x.insert(x.end(), {g.origin[0] + u(rng), g.origin[1] + u(rng)});
    const auto r = test::evaluate(*shape, g, x, half);
    ASSERT_EQ(r.outside, -1);
    for (int p = 0; p < 100; ++p)
      for (int s = 0; s < 9; ++s) {
        const auto xi = g.node_position(r.table.node(p, s));
        const double expected = piecewise_gimp(x[2 * p] - xi[0], L, half) *
                                piecewise_gimp(x[2 * p + 1] - xi[1], L, half);
        EXPECT_NEAR(r.table.weight[p * 9 + s], expected, 1e-14);
      }
  }
}

TEST(Gimp, CpGimpHalfWidthsFollowTheDeformedBoundingBox) {
  Registry registry;
  auto cp = test::make_shape<2>(registry, "gimp", variant("cpGIMP"));
  auto u = test::make_shape<2>(registry, "gimp", variant("uGIMP"));
  const GridGeometry<2> g = test::test_grid<2>();
  const double l0 = g.cell_size / 4;
  const std::vector<double> x{g.origin[0] + 1.1, g.origin[1] + 0.9, g.origin[0] + 1.1,
                              g.origin[1] + 0.9};
  // particle 0: rotation by 30 degrees with a stretch of 1.2 in x; particle 1: compression 0.5
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const std::vector<double> F{1.2 * c, -s, 1.2 * s, c, 0.5, 0.0, 0.0, 1.0};
  const auto r = test::evaluate(*cp, g, x, l0, F);
  ASSERT_EQ(r.outside, -1);
  EXPECT_NEAR(r.half_width[0], (1.2 * c + s) * l0, 1e-15);  // sum_j |F_xj| l0
  EXPECT_NEAR(r.half_width[1], (1.2 * s + c) * l0, 1e-15);
  EXPECT_NEAR(r.half_width[2], 0.5 * l0, 1e-15);
  EXPECT_NEAR(r.half_width[3], l0, 1e-15);
  // uGIMP ignores F: it keeps l0 (the core then holds no current half-widths)
  EXPECT_TRUE(cp->updates_half_width());
  EXPECT_FALSE(u->updates_half_width());
  const auto ru = test::evaluate(*u, g, x, l0, F), ru_identity = test::evaluate(*u, g, x, l0);
  ASSERT_EQ(ru.outside, -1);
  EXPECT_EQ(ru.table.first_node, ru_identity.table.first_node);
  EXPECT_EQ(ru.table.weight, ru_identity.table.weight);
  EXPECT_EQ(ru.table.gradient, ru_identity.table.gradient);
  // a stretch beyond a cell is clamped to h/2 (stencil of 3 nodes)
  const std::vector<double> big{3.0, 0.0, 0.0, 3.0, 3.0, 0.0, 0.0, 3.0};
  const auto rb = test::evaluate(*cp, g, x, l0, big);
  EXPECT_EQ(rb.half_width[0], 0.5 * g.cell_size);
}

TEST(Gimp, DomainClippedAtTheGridBoundary) {
  // A particle whose domain reaches past x = origin keeps weights summing to one, and its
  // weights per x node (summed over the y nodes) equal those of the clipped domain.
  Registry registry;
  auto shape = test::make_shape<2>(registry, "gimp", variant("uGIMP"));
  const GridGeometry<2> g = test::test_grid<2>();
  const double half = g.cell_size / 4, y = g.origin[1] + 1.0;
  const auto r = test::evaluate(*shape, g, {g.origin[0] + 0.1 * half, y}, half);
  const double lo = 0.0, hi = 1.1 * half, centre = 0.5 * (lo + hi), clipped = 0.5 * (hi - lo);
  const auto reference = test::evaluate(*shape, g, {g.origin[0] + centre, y}, clipped);
  auto x_weights = [&](const test::Evaluated<2>& e) {
    std::vector<double> w(3, 0.0);
    for (int s = 0; s < 9; ++s) w[s % 3] += e.table.weight[s];
    return w;
  };
  const auto wr = x_weights(r), wc = x_weights(reference);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(wr[k], wc[k], 1e-15) << k;
  EXPECT_NEAR(wr[0] + wr[1] + wr[2], 1.0, 1e-15);
  EXPECT_GT(wr[0], 0.8);  // the boundary node carries most of it
}

}  // namespace
