// The `linear` shape plugin, loaded from its .so: partition of unity, zero gradient sum,
// linear completeness and gradients against finite differences, in 2-D and 3-D, at random
// positions and on and next to cell faces and the grid boundary.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support.hpp"

namespace {

using namespace tsuchi;

template <int Dim>
std::unique_ptr<ShapeFunction<Dim>> make_linear(Registry& registry) {
  registry.load_directories(Registry::default_search_path());
  const PluginEntry& e = registry.find(PluginKind::shape, "linear", {});
  ParameterSet none;
  return e.template shape_factory<Dim>()(none);
}

template <int Dim>
GridGeometry<Dim> grid() {
  GridGeometry<Dim> g;
  g.cell_size = 0.25;
  for (int d = 0; d < Dim; ++d) {
    g.origin[d] = -1.0 + 0.3 * d;
    g.cells[d] = 8;
    g.nodes[d] = 9;
  }
  return g;
}

template <int Dim>
std::vector<double> sample_positions(const GridGeometry<Dim>& g) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x;
  const double h = g.cell_size;
  for (int k = 0; k < 200; ++k)  // random
    for (int d = 0; d < Dim; ++d) x.push_back(g.origin[d] + u(rng) * g.cells[d] * h * (1 - 1e-12));
  for (double offset : {0.0, 1e-14, 1e-9, -1e-9}) {  // on and next to faces, and the boundary
    for (int face = 0; face <= 8; ++face) {
      for (int d = 0; d < Dim; ++d) {
        double c = face * h + offset;
        c = std::min(std::max(c, 0.0), g.cells[d] * h * (1 - 1e-12));
        x.push_back(g.origin[d] + (d == 0 ? c : 0.37 * h * (d + 1)));
      }
    }
  }
  return x;
}

template <int Dim>
void check_shape() {
  Registry registry;
  auto shape = make_linear<Dim>(registry);
  const GridGeometry<Dim> g = grid<Dim>();
  const std::vector<double> x = sample_positions(g);
  const Index n = static_cast<Index>(x.size() / Dim);
  std::vector<double> F(n * Dim * Dim, 0.0), half(n * Dim, 0.5 * g.cell_size / 2);
  StencilTable<Dim> table;
  table.allocate(n, shape->support_width());
  ShapeBatch<Dim> batch{0, n, x.data(), F.data(), half.data(), half.data(), &table};
  ASSERT_EQ(shape->evaluate(g, batch), -1);
  const int S = table.nodes_per_particle;
  for (Index p = 0; p < n; ++p) {
    double sum = 0.0, grad[Dim] = {}, moment[Dim] = {};
    for (int s = 0; s < S; ++s) {
      const Index e = p * S + s;
      const auto xi = g.node_position(table.node[e]);
      sum += table.weight[e];
      for (int d = 0; d < Dim; ++d) {
        grad[d] += table.gradient[e * Dim + d];
        moment[d] += table.weight[e] * xi[d];
      }
    }
    EXPECT_NEAR(sum, 1.0, 1e-14) << "particle " << p;
    for (int d = 0; d < Dim; ++d) {
      EXPECT_NEAR(grad[d], 0.0, 1e-12) << "particle " << p;
      EXPECT_NEAR(moment[d], x[p * Dim + d], 1e-13) << "particle " << p;  // sum N_i x_i = x_p
    }
  }
  // Gradients against central differences, at the random positions (away from faces).
  const double eps = 1e-6;
  for (Index p = 0; p < 200; ++p) {
    for (int d = 0; d < Dim; ++d) {
      std::vector<double> xp(x.begin() + p * Dim, x.begin() + (p + 1) * Dim), xm = xp;
      xp[d] += eps;
      xm[d] -= eps;
      StencilTable<Dim> tp, tm;
      tp.allocate(1, 2);
      tm.allocate(1, 2);
      ShapeBatch<Dim> bp{0, 1, xp.data(), F.data(), half.data(), half.data(), &tp};
      ShapeBatch<Dim> bm{0, 1, xm.data(), F.data(), half.data(), half.data(), &tm};
      ASSERT_EQ(shape->evaluate(g, bp), -1);
      ASSERT_EQ(shape->evaluate(g, bm), -1);
      bool same_cell = true;
      for (int s = 0; s < S; ++s) same_cell = same_cell && tp.node[s] == tm.node[s];
      if (!same_cell) continue;  // straddles a face: no derivative there
      for (int s = 0; s < S; ++s) {
        ASSERT_EQ(tp.node[s], table.node[p * S + s]);
        const double fd = (tp.weight[s] - tm.weight[s]) / (2 * eps);
        EXPECT_NEAR(table.gradient[(p * S + s) * Dim + d], fd, 1e-6) << "particle " << p;
      }
    }
  }
  // Outside the grid: reported, not evaluated.
  std::vector<double> outside(Dim, g.origin[0] - 0.1);
  StencilTable<Dim> t1;
  t1.allocate(1, 2);
  ShapeBatch<Dim> bo{0, 1, outside.data(), F.data(), half.data(), half.data(), &t1};
  EXPECT_EQ(shape->evaluate(g, bo), 0);
}

TEST(LinearShape, TwoDimensional) {
  check_shape<2>();
}
TEST(LinearShape, ThreeDimensional) {
  check_shape<3>();
}

}  // namespace
