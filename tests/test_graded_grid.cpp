// Graded grids (grid.refine, docs/theory.md "Graded grids"): the node coordinates a band
// gives, cell look-up at and next to nodes, the particles filled into cells of different
// sizes (their count, half-widths and total volume), the time step from the smallest cell,
// and the errors for a band that cannot be built. The physics on graded grids is checked in
// test_elastic_column and test_vibrating_bar, and in test_direct_shear.
#include <gtest/gtest.h>

#include <random>

#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "support.hpp"
#include "tsuchi/node_set.hpp"

namespace {

using namespace tsuchi;
using test::error_of;
using test::replace;

// A 1 m square of 0.1 m cells, the band 0.4 <= y <= 0.5 refined to 0.025 m (two halvings).
const std::string kGraded = std::string(R"(tsuchi: 1
grid:
  origin: [0, 0]
  extent: [1, 1]
  cell_size: 0.1
  refine:
    - {axis: y, from: 0.4, to: 0.5, cell_size: 0.025}
)") + test::kBlockOnFloor;

TEST(GradedGrid, BandGivesHalvingCells) {
  Registry registry;
  auto sim = load_scenario_text(kGraded, "case.yaml", registry);
  const GridGeometry<2>& g = test::as<2>(*sim).solver.grid.geometry;
  EXPECT_FALSE(g.graded(0));
  EXPECT_TRUE(g.graded(1));
  EXPECT_EQ(g.cells[0], 10);
  // y: 0.1 m cells, 0.05 m in the coarse cells beside the band, 0.025 m in it
  const std::vector<double> y{0,     0.1, 0.2,  0.3, 0.35, 0.4, 0.425, 0.45,
                              0.475, 0.5, 0.55, 0.6, 0.7,  0.8, 0.9,   1.0};
  ASSERT_EQ(g.nodes[1], static_cast<int>(y.size()));
  for (int i = 0; i < g.nodes[1]; ++i) EXPECT_NEAR(g.node_coordinate(1, i), y[i], 1e-15) << i;
  EXPECT_NEAR(g.smallest_cell_size(), 0.025, 1e-15);
  EXPECT_DOUBLE_EQ(g.upper(1), 1.0);
  // cell look-up: inside cells, on nodes (the cell above), just below nodes, outside
  for (int c = 0; c < g.cells[1]; ++c) {
    const double lo = g.node_coordinate(1, c), hi = g.node_coordinate(1, c + 1);
    EXPECT_EQ(g.cell_of(1, lo), c);
    EXPECT_EQ(g.cell_of(1, 0.5 * (lo + hi)), c);
    EXPECT_EQ(g.cell_of(1, std::nextafter(hi, lo)), c);
  }
  EXPECT_EQ(g.cell_of(1, -1e-12), -1);
  EXPECT_EQ(g.cell_of(1, 1.0), -1);
  EXPECT_EQ(g.cell_of(1, std::nan("")), -1);
  EXPECT_EQ(g.node_at_or_above(1, 0.44, 1e-9), 7);  // 0.45
  EXPECT_EQ(g.node_at_or_below(1, 0.44, 1e-9), 6);  // 0.425
  EXPECT_EQ(g.node_at_or_above(1, 0.45, 1e-9), 7);
  EXPECT_EQ(g.node_at_or_below(1, 0.45, 1e-9), 7);
  EXPECT_EQ(g.node_at_or_above(1, -0.3, 1e-9), 0);
  EXPECT_EQ(g.node_at_or_below(1, 1.7, 1e-9), g.cells[1]);
  // The resolved scenario keeps the band and loads again to the same grid.
  EXPECT_NE(sim->resolved_yaml.find("refine"), std::string::npos);
  Registry again;
  auto reloaded = load_scenario_text(sim->resolved_yaml, "resolved.yaml", again);
  EXPECT_EQ(test::as<2>(*reloaded).solver.grid.geometry.coordinate[1], g.coordinate[1]);
}

TEST(GradedGrid, ParticlesFillEachCellAtItsOwnSpacing) {
  Registry registry;
  auto sim = load_scenario_text(kGraded, "case.yaml", registry);
  const Particles<2>& P = test::as<2>(*sim).solver.particles;
  // x: 6 cells x 2; y from 0.2 to 0.6: 2 + 2 x 2 + 4 x 2 + 2 x 2 rows
  ASSERT_EQ(P.count, 12 * 18);
  double volume = 0.0;
  int fine = 0;
  for (Index p = 0; p < P.count; ++p) {
    volume += P.volume[p];
    const double y = P.position[p * 2 + 1];
    const double cell = y > 0.4 && y < 0.5 ? 0.025 : (y > 0.3 && y < 0.6 ? 0.05 : 0.1);
    EXPECT_NEAR(P.initial_half_width[p * 2], 0.025, 1e-15);
    EXPECT_NEAR(P.initial_half_width[p * 2 + 1], cell / 4, 1e-15) << y;
    EXPECT_NEAR(P.volume[p], 0.05 * cell / 2, 1e-15);
    fine += cell == 0.025;
  }
  EXPECT_EQ(fine, 12 * 8);
  EXPECT_NEAR(volume, 0.6 * 0.4, 1e-14);  // the body's area, exactly
}

TEST(GradedGrid, TimeStepFromTheSmallestCell) {
  Registry uniform_registry, graded_registry;
  const std::string uniform_text =
      replace(kGraded, "  refine:\n    - {axis: y, from: 0.4, to: 0.5, cell_size: 0.025}\n", "");
  auto uniform = load_scenario_text(uniform_text, "case.yaml", uniform_registry);
  auto graded = load_scenario_text(kGraded, "case.yaml", graded_registry);
  test::as<2>(*uniform).solver.initialize();
  test::as<2>(*graded).solver.initialize();
  // the particles are at rest: dt = C h / c, the same c
  EXPECT_NEAR(test::as<2>(*graded).solver.time_step() / test::as<2>(*uniform).solver.time_step(),
              0.25, 1e-12);
}

TEST(GradedGrid, OverlappingBandsTakeTheFinerLevel) {
  Registry registry;
  const std::string text =
      replace(kGraded, "    - {axis: y, from: 0.4, to: 0.5, cell_size: 0.025}\n",
              "    - {axis: y, from: 0.4, to: 0.5, cell_size: 0.025}\n"
              "    - {axis: y, from: 0.35, to: 0.45, cell_size: 0.05}\n"
              "    - {axis: x, from: 0.0, to: 0.1, cell_size: 0.05}\n");
  auto sim = load_scenario_text(text, "case.yaml", registry);
  const GridGeometry<2>& g = test::as<2>(*sim).solver.grid.geometry;
  EXPECT_EQ(g.cells[1], 15);  // the second band adds nothing finer
  EXPECT_EQ(g.cells[0], 11);  // x: the first coarse cell split in two
  EXPECT_NEAR(g.node_coordinate(0, 1), 0.05, 1e-15);
}

// Issue 17: a velocity condition on a face scanned every node of the grid (20-28 s for 10^9
// cells before the model was refused). select_nodes visits only the face's or the box's index
// range; it must select exactly the nodes the full scan's criterion selects, on uniform and
// graded axes, for boxes inside, across and outside the grid.
TEST(GradedGrid, NodeSetsSelectWhatAFullScanSelects) {
  Registry registry;
  auto graded = load_scenario_text(kGraded, "case.yaml", registry);
  Registry again;
  auto uniform = load_scenario_text(
      replace(kGraded, "  refine:\n    - {axis: y, from: 0.4, to: 0.5, cell_size: 0.025}\n", ""),
      "case.yaml", again);
  std::mt19937 random(17);
  std::uniform_real_distribution<double> coordinate(-0.3, 1.3);
  for (Simulation* sim : {graded.get(), uniform.get()}) {
    const GridGeometry<2>& g = test::as<2>(*sim).solver.grid.geometry;
    auto full_scan = [&](const NodeSelection& s) {
      std::vector<NodeId> nodes;
      const double tol = 1e-9 * g.cell_size;
      for (NodeId id = 0; id < static_cast<NodeId>(g.node_count()); ++id) {
        const auto ijk = g.multi(id);
        bool keep = true;
        if (s.face_axis >= 0)
          keep = ijk[s.face_axis] == (s.face_upper ? g.nodes[s.face_axis] - 1 : 0);
        else
          for (int d = 0; d < 2; ++d) {
            const double x = g.node_coordinate(d, ijk[d]);
            keep = keep && x >= s.box_min[d] - tol && x <= s.box_max[d] + tol;
          }
        if (keep) nodes.push_back(id);
      }
      return nodes;
    };
    for (int axis = 0; axis < 2; ++axis)
      for (bool upper : {false, true}) {
        NodeSelection s;
        s.face_axis = axis;
        s.face_upper = upper;
        EXPECT_EQ(select_nodes(g, s), full_scan(s));
      }
    for (int k = 0; k < 500; ++k) {
      NodeSelection s;
      double a = coordinate(random), b = coordinate(random), c = coordinate(random),
             d = coordinate(random);
      if (k % 5 == 0) b = a = 0.1 * std::round(a * 10);  // on a node line
      s.box_min = {std::min(a, b), std::min(c, d)};
      s.box_max = {std::max(a, b), std::max(c, d)};
      EXPECT_EQ(select_nodes(g, s), full_scan(s)) << s.box_min[0] << " " << s.box_max[0];
    }
    NodeSelection huge;  // a box of 1e300: clamped before any conversion to int
    huge.box_min = {-1e300, -1e300};
    huge.box_max = {1e300, 1e300};
    EXPECT_EQ(select_nodes(g, huge).size(), static_cast<std::size_t>(g.node_count()));
  }
}

// GridGeometry::grade refuses levels whose neighbours differ by more than one (the GIMP
// stencil's three nodes rely on it), and grading an axis back to all zeros makes it uniform.
TEST(GradedGrid, GradeChecksItsLevelsAndCanUndoThem) {
  GridGeometry<2> g;
  g.cell_size = 0.5;
  g.cells = {4, 2};
  g.nodes = {5, 3};
  EXPECT_THROW(g.grade(0, {0, 2, 1, 0}), std::invalid_argument);
  EXPECT_THROW(g.grade(0, {0, -1, 0, 0}), std::invalid_argument);
  g.grade(1, {1, 1});
  EXPECT_TRUE(g.graded(1));
  EXPECT_EQ(g.cells[1], 4);
  g.grade(1, {0, 0});
  EXPECT_FALSE(g.graded(1));
  EXPECT_EQ(g.cells[1], 2);
  EXPECT_EQ(g.nodes[1], 3);
  EXPECT_DOUBLE_EQ(g.upper(1), 1.0);
}

TEST(GradedGrid, ErrorsNameTheBandAndTheFix) {
  const std::string band = "    - {axis: y, from: 0.4, to: 0.5, cell_size: 0.025}";
  // each wrong band and a piece of the message it must give (the first also its place)
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"    - {axis: y, from: 0.4, to: 0.5, cell_size: 0.03}", "halved a whole number of times"},
      {"    - {axis: y, from: 0.4, to: 1.5, cell_size: 0.025}", "must lie within the grid"},
      {"    - {axis: y, from: 0.5, to: 0.4, cell_size: 0.025}", "from < to"},
      {"    - {axis: z, from: 0.4, to: 0.5, cell_size: 0.025}", "no axis z; give x or y"},
      {"    - {from: 0.4, to: 0.5, cell_size: 0.025}", "axis"},
      {"    - {axis: y, from: 0.4, to: 0.5, cell: 0.025}", "cell_size"},
      {"    {axis: y}", "expected a list of bands"},
      // bands so fine that the grid would be too large are refused before it is built
      {"    - {axis: x, from: 0, to: 1, cell_size: 9.5367431640625e-08}\n"
       "    - {axis: y, from: 0, to: 1, cell_size: 9.5367431640625e-08}",
       "more than 2e9 nodes"},
  };
  for (const auto& [wrong, message] : cases) {
    const std::string e = error_of(replace(kGraded, band, wrong));
    EXPECT_NE(e.find(message), std::string::npos) << e;
  }
  EXPECT_NE(error_of(replace(kGraded, band, cases[0].first)).find("case.yaml:7:"),
            std::string::npos);
  // a shape function without graded support is refused, naming those with it
  const std::string e =
      error_of(replace(kGraded, "materials:", "shape_function: bspline\nmaterials:"));
  EXPECT_NE(e.find("case.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("does not support a graded grid"), std::string::npos) << e;
  EXPECT_NE(e.find("gimp"), std::string::npos) << e;
}

}  // namespace
