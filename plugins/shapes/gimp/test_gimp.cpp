// The `gimp` plugin, loaded from its .so: the shared property checks for uGIMP and cpGIMP in
// 2-D and 3-D at 1, 2 and 3 particles per cell; the weights against the piecewise 1-D formulas
// of Bardenhagen & Kober (2004); cpGIMP's half-widths from F; clipping at the grid boundary;
// the same checks on a graded grid.
#include <algorithm>
#include <cmath>
#include <map>
#include <random>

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

// On a graded grid: particles small enough never to be clamped (a quarter of the finest
// cell), so that the weights are smooth everywhere, and particles of half a coarse cell, which
// are clamped to half their own cell (their weights jump where the cell size does: the
// finite-difference check then takes the random positions only).
template <int Dim>
void check_gimp_graded(const std::string& name) {
  Registry registry;
  auto shape = test::make_shape<Dim>(registry, "gimp", variant(name));
  EXPECT_TRUE(shape->supports_graded_grid());
  const GridGeometry<Dim> g = test::graded_test_grid<Dim>();
  for (double half : {g.smallest_cell_size() / 4, g.cell_size / 2}) {
    auto inside = [&](const double* x) {
      for (int d = 0; d < Dim; ++d)
        if (x[d] - half < g.origin[d] + 1e-5 || x[d] + half > g.upper(d) - 1e-5) return false;
      return true;
    };
    const auto x = test::sample_positions(g, half, 150);
    const bool clamped = half > g.smallest_cell_size() / 2;
    test::check_properties(*shape, g, x, half, inside,
                           clamped ? 150 : static_cast<int>(x.size() / Dim));
  }
}

// Where the grid is graded but the cells a particle's domain covers are of the coarse size,
// its weights and gradients are the uniform grid's, node by node, to round-off (a stencil node
// the domain does not reach, at another position, has weight and gradient zero); and a
// particle clamped in a fine cell keeps half that cell's width (cpGIMP reports it).
TEST(Gimp, GradedMatchesUniformWhereTheCellsAreEqual) {
  Registry registry;
  auto shape = test::make_shape<2>(registry, "gimp", variant("cpGIMP"));
  const GridGeometry<2> u = test::test_grid<2>(), g = test::graded_test_grid<2>();
  const double L = u.cell_size, half = L / 4;
  // coarse cell 6 along x and 2 along y are unsplit, and the domain lies within them
  const std::vector<double> x{u.origin[0] + 6.4 * L, u.origin[1] + 2.4 * L};
  const auto ru = test::evaluate(*shape, u, x, half), rg = test::evaluate(*shape, g, x, half);
  ASSERT_EQ(ru.outside, -1);
  ASSERT_EQ(rg.outside, -1);
  int matched = 0;
  for (int s = 0; s < 9; ++s) {
    const auto xg = g.node_position(rg.table.node(0, s));
    int same = -1;
    for (int t = 0; t < 9; ++t) {
      const auto xu = u.node_position(ru.table.node(0, t));
      if (std::fabs(xu[0] - xg[0]) < 1e-12 && std::fabs(xu[1] - xg[1]) < 1e-12) same = t;
    }
    const double w = same >= 0 ? ru.table.weight[same] : 0.0;
    const double gx = same >= 0 ? ru.table.gradient[2 * same] : 0.0;
    const double gy = same >= 0 ? ru.table.gradient[2 * same + 1] : 0.0;
    EXPECT_NEAR(rg.table.weight[s], w, 1e-14) << s;
    EXPECT_NEAR(rg.table.gradient[2 * s], gx, 1e-12) << s;
    EXPECT_NEAR(rg.table.gradient[2 * s + 1], gy, 1e-12) << s;
    matched += same >= 0 && w > 0.0;
  }
  EXPECT_EQ(matched, 4);                   // the domain covers one cell, two nodes, along each axis
  const double fine = g.cell_width(0, 0);  // L / 4
  const auto rc =
      test::evaluate(*shape, g, {g.origin[0] + 0.6 * fine, g.origin[1] + 0.6 * fine}, half);
  EXPECT_EQ(rc.half_width[0], 0.5 * fine);
}

// Across cells of different sizes the weights are the hats' averages over the particle's
// domain: against a midpoint rule of 20000 points over the domain (its half-width clamped to
// half the cell that holds x_p, clipped to the grid) along x, at random positions over the
// graded grid, for particles of a quarter of the finest cell and of half a coarse cell. Were
// the domain to reach a node outside the stencil, the stencil's integrals would fall short of
// its weights, which sum to one.
TEST(Gimp, GradedWeightsAreTheHatsAveragesOverTheDomain) {
  Registry registry;
  auto shape = test::make_shape<2>(registry, "gimp", variant("uGIMP"));
  const GridGeometry<2> g = test::graded_test_grid<2>();
  auto X = [&](int i) { return g.node_coordinate(0, i); };
  auto hat = [&](int i, double x) {  // node i's piecewise-linear hat along x
    if (i > 0 && x >= X(i - 1) && x <= X(i)) return (x - X(i - 1)) / (X(i) - X(i - 1));
    if (i < g.cells[0] && x >= X(i) && x <= X(i + 1)) return (X(i + 1) - x) / (X(i + 1) - X(i));
    return 0.0;
  };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double y = g.origin[1] + 2.5 * g.cell_size;  // inside an unsplit coarse cell
  for (double half : {g.smallest_cell_size() / 4, g.cell_size / 2}) {
    for (int k = 0; k < 200; ++k) {
      const double x = g.origin[0] + u(rng) * (g.upper(0) - g.origin[0]) * (1 - 1e-12);
      const auto r = test::evaluate(*shape, g, {x, y}, half);
      ASSERT_EQ(r.outside, -1);
      const double l = std::min(half, 0.5 * g.cell_width(0, g.cell_of(0, x)));
      const double lo = std::max(x - l, g.origin[0]), hi = std::min(x + l, g.upper(0));
      std::map<int, double> weight;  // x node: its weight, summed over the y nodes
      for (int s = 0; s < 9; ++s) weight[g.multi(r.table.node(0, s))[0]] += r.table.weight[s];
      for (const auto& [i, w] : weight) {
        const int n = 20000;
        double sum = 0.0;
        for (int q = 0; q < n; ++q) sum += hat(i, lo + (q + 0.5) * (hi - lo) / n);
        EXPECT_NEAR(w, sum / n, 1e-7) << "x = " << x << ", node " << i << ", half " << half;
      }
    }
  }
}

// Each variant in 2-D and 3-D, on the uniform and on the graded grid.
TEST(Gimp, UGimp) {
  check_gimp<2>("uGIMP");
  check_gimp<3>("uGIMP");
  check_gimp_graded<2>("uGIMP");
  check_gimp_graded<3>("uGIMP");
}
TEST(Gimp, CpGimp) {
  check_gimp<2>("cpGIMP");
  check_gimp<3>("cpGIMP");
  check_gimp_graded<2>("cpGIMP");
  check_gimp_graded<3>("cpGIMP");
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
