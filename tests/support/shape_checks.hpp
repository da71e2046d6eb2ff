#pragma once
// Property checks shared by the shape-function plugins' tests: partition of unity, zero
// gradient sum, linear completeness and gradients against central differences, in 2-D and
// 3-D, at random positions and on and next to cell faces and the grid boundary.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tsuchi/registry.hpp"

namespace tsuchi::test {

template <int Dim>
std::unique_ptr<ShapeFunction<Dim>> make_shape(Registry& registry, const std::string& name,
                                               const ParameterSet& params) {
  registry.load_directories(Registry::default_search_path());
  return registry.find(PluginKind::shape, name, {}).template shape_factory<Dim>()(params);
}

template <int Dim>
GridGeometry<Dim> test_grid() {  // 8 x 7 (x 6) cells of 0.25 m, origin off zero
  GridGeometry<Dim> g;           // (unequal counts: a node-stride mix-up shows)
  g.cell_size = 0.25;
  for (int d = 0; d < Dim; ++d) {
    g.origin[d] = -1.0 + 0.3 * d;
    g.cells[d] = 8 - d;
    g.nodes[d] = 9 - d;
  }
  return g;
}

// The same grid graded along every axis (coarse cells split into 1, 2 or 4: neighbouring cells
// differ by a factor of two at most), with split cells at both of its boundaries:
// levels 2 1 0 1 2 1 0 1 (8 coarse cells), 2 1 0 1 2 1 1 (7), 2 1 0 1 2 1 (6).
template <int Dim>
GridGeometry<Dim> graded_test_grid() {
  GridGeometry<Dim> g = test_grid<Dim>();
  for (int d = 0; d < Dim; ++d) {
    std::vector<int> level(g.cells[d], 0);
    level[0] = 2;
    level[1] = 1;
    level[3] = 1;
    level[4] = 2;
    level[5] = 1;
    level.back() = std::max(level.back(), 1);
    g.grade(d, level);
  }
  return g;
}

// Stencils of particles at `x` (Dim per particle) with half-widths `half` and deformation
// gradient F (identity when empty).
template <int Dim>
struct Evaluated {
  StencilTable<Dim> table;
  std::vector<double> half_width;
  Index outside = -1;
};
template <int Dim>
Evaluated<Dim> evaluate(const ShapeFunction<Dim>& shape, const GridGeometry<Dim>& g,
                        const std::vector<double>& x, double half, std::vector<double> F = {}) {
  const Index n = static_cast<Index>(x.size() / Dim);
  if (F.empty()) {
    F.assign(n * Dim * Dim, 0.0);
    for (Index p = 0; p < n; ++p)
      for (int d = 0; d < Dim; ++d) F[p * Dim * Dim + d * Dim + d] = 1.0;
  }
  Evaluated<Dim> r;
  std::vector<double> initial(n * Dim, half);
  r.half_width.assign(n * Dim, half);
  r.table.allocate(n, shape.support_width(), g);
  ShapeBatch<Dim> batch{0,
                        n,
                        x.data(),
                        F.data(),
                        initial.data(),
                        shape.updates_half_width() ? r.half_width.data() : nullptr,
                        &r.table};
  r.outside = shape.evaluate(g, batch);
  return r;
}

// Random positions, positions on and next to every cell face, and positions within `half`
// of the grid boundary (x = origin, origin + half, upper - half, just below upper).
template <int Dim>
std::vector<double> sample_positions(const GridGeometry<Dim>& g, double half, int random) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x;
  for (int k = 0; k < random; ++k)
    for (int d = 0; d < Dim; ++d)
      x.push_back(g.origin[d] + u(rng) * (g.upper(d) - g.origin[d]) * (1 - 1e-12));
  // Along each axis in turn: every face, just off it, i + 1/2, and the ends (offsets in the
  // width h of the narrower cell beside the face); the other coordinates off the faces.
  for (int axis = 0; axis < Dim; ++axis) {
    const double length = g.upper(axis) - g.origin[axis];
    std::vector<double> along;
    for (int face = 0; face <= g.cells[axis]; ++face) {
      double h = g.cell_size;
      if (face > 0) h = std::min(h, g.cell_width(axis, face - 1));
      if (face < g.cells[axis]) h = std::min(h, g.cell_width(axis, face));
      for (double offset : {0.0, 1e-14, 1e-9, -1e-9, 0.5 * half, -0.5 * half, 0.125 * h, -0.125 * h,
                            0.5 * h, 0.5 * h + 1e-9, 0.5 * h - 1e-9})
        along.push_back(g.node_coordinate(axis, face) - g.origin[axis] + offset);
    }
    const double h = g.cell_size;
    for (double c : {half, 1e-3 * h, length - half, length - 1e-3 * h}) along.push_back(c);
    for (double c : along) {
      c = std::min(std::max(c, 0.0), length * (1 - 1e-12));
      for (int d = 0; d < Dim; ++d) x.push_back(g.origin[d] + (d == axis ? c : 0.37 * h * (d + 1)));
    }
  }
  // and the corners
  for (double c : {0.0, 1e-3 * g.cell_size, -1.0})
    for (int d = 0; d < Dim; ++d)
      x.push_back(c < 0 ? g.origin[d] + (g.upper(d) - g.origin[d]) * (1 - 1e-12) : g.origin[d] + c);
  return x;
}

// Checks every property on `x`. Linear completeness and the finite-difference check of the
// gradients apply where `complete(x)` is true: for GIMP, where the particle's domain lies in
// the grid (a clipped domain's gradient is the mean of grad N over the clipped box, which is
// not the derivative of its weight).
// `finite_difference_count` positions get the finite-difference check (all of them for
// shapes whose gradient is continuous; the random ones only for `linear`). F, when given, is
// one deformation gradient applied to every particle (for cpGIMP).
template <int Dim, class Complete>
void check_properties(const ShapeFunction<Dim>& shape, const GridGeometry<Dim>& g,
                      const std::vector<double>& x, double half, Complete complete,
                      int finite_difference_count, const std::vector<double>& F_one = {}) {
  const Index count = static_cast<Index>(x.size() / Dim);
  std::vector<double> F;
  for (Index p = 0; !F_one.empty() && p < count; ++p) F.insert(F.end(), F_one.begin(), F_one.end());
  const Evaluated<Dim> r = evaluate(shape, g, x, half, F);
  ASSERT_EQ(r.outside, -1);
  const Index n = static_cast<Index>(x.size() / Dim);
  const int S = r.table.nodes_per_particle;
  const Index nodes = g.node_count();
  const int W = r.table.width;
  for (Index p = 0; p < n; ++p) {
    double sum = 0.0, grad[Dim] = {}, moment[Dim] = {};
    // Layout: the lowest corner first, then flat-index order, x fastest (the scatter relies on
    // the first entry being the lowest node).
    const auto corner = g.multi(r.table.node(p, 0));
    for (int s = 0; s < S; ++s) {
      std::array<int, Dim> expect;
      int rest = s;
      for (int d = 0; d < Dim; ++d) {
        expect[d] = corner[d] + rest % W;
        rest /= W;
      }
      ASSERT_EQ(r.table.node(p, s), g.flat(expect)) << "particle " << p << " entry " << s;
    }
    for (int s = 0; s < S; ++s) {
      const Index e = p * S + s;
      ASSERT_GE(r.table.node(p, s), 0);
      ASSERT_LT(r.table.node(p, s), nodes);
      const auto xi = g.node_position(r.table.node(p, s));
      sum += r.table.weight[e];
      EXPECT_GE(r.table.weight[e], -1e-15) << "particle " << p;
      for (int d = 0; d < Dim; ++d) {
        grad[d] += r.table.gradient[e * Dim + d];
        moment[d] += r.table.weight[e] * xi[d];
      }
    }
    EXPECT_NEAR(sum, 1.0, 1e-14) << "particle " << p;
    for (int d = 0; d < Dim; ++d) {
      EXPECT_NEAR(grad[d], 0.0, 1e-12) << "particle " << p;
      if (complete(&x[p * Dim])) {
        EXPECT_NEAR(moment[d], x[p * Dim + d], 1e-13) << "particle " << p;
      }
    }
  }
  // Gradients against central differences at the first positions (random ones). Where the
  // stencil changes between x - eps and x + eps the weights of both are compared node by node.
  // eps = 1e-7: where the second derivative jumps (GIMP and B-splines are only C1) the
  // central difference is off by O(eps), which 1e-7 keeps below the 2e-6 tolerance. That
  // error scales with the jump of the second derivative, 1 / (h l): on a graded grid, whose
  // finest cells are h_min, eps is smaller by (h_min / h)^2 and a margin of four.
  const double fine = g.smallest_cell_size() / g.cell_size;
  const double eps = g.graded() ? 0.25e-7 * fine * fine : 1e-7;
  for (Index p = 0; p < std::min<Index>(n, finite_difference_count); ++p) {
    if (!complete(&x[p * Dim])) continue;
    bool near_edge = false;  // x +- eps must stay in the grid
    for (int d = 0; d < Dim; ++d)
      near_edge = near_edge || x[p * Dim + d] - 2 * eps < g.origin[d] ||
                  x[p * Dim + d] + 2 * eps >= g.upper()[d];
    if (near_edge) continue;
    for (int d = 0; d < Dim; ++d) {
      std::vector<double> xp(x.begin() + p * Dim, x.begin() + (p + 1) * Dim), xm = xp;
      xp[d] += eps;
      xm[d] -= eps;
      const Evaluated<Dim> plus = evaluate(shape, g, xp, half, F_one),
                           minus = evaluate(shape, g, xm, half, F_one);
      ASSERT_EQ(plus.outside, -1);
      ASSERT_EQ(minus.outside, -1);
      for (int s = 0; s < S; ++s) {
        const NodeId node = r.table.node(p, s);
        double wp = 0.0, wm = 0.0;
        for (int t = 0; t < S; ++t) {
          if (plus.table.node(0, t) == node) wp = plus.table.weight[t];
          if (minus.table.node(0, t) == node) wm = minus.table.weight[t];
        }
        EXPECT_NEAR(r.table.gradient[(p * S + s) * Dim + d], (wp - wm) / (2 * eps), 2e-6)
            << "particle " << p << " node " << node << " direction " << d;
      }
    }
  }
  // A position outside the grid, or NaN, is reported, not evaluated.
  std::vector<double> outside(Dim, g.origin[0] - 0.1);
  EXPECT_EQ(evaluate(shape, g, outside, half).outside, 0);
  std::vector<double> nan(Dim, std::nan(""));
  EXPECT_EQ(evaluate(shape, g, nan, half).outside, 0);
}

}  // namespace tsuchi::test
