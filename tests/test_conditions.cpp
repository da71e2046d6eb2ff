// Conditions: a pressure on the top of the elastic column (the `traction` plugin, through the
// particles of the top surface), brought to rest with `local_damping` in a first stage and
// then left undamped (damping acts on the constrained nodes too and would spoil the measured
// reaction), without gravity. The exact state is uniform, sigma_yy = -p, and the base carries
// p times the width. Linear and uGIMP shape functions (with B-splines the stress near the
// loaded free surface is 12 % off: an open finding, docs/validation.md).
#include <gtest/gtest.h>

#include <cmath>

#include "support.hpp"

namespace {

using namespace tsuchi;

TEST(Conditions, PressureOnTheTopOfAColumn) {
  for (const char* shape : {"linear", "gimp"}) {
    YAML::Node s = test::read_yaml("share/scenarios/verification/elastic_column.yaml");
    const double H = 1.0, h = H / 16, p = 10e3, E = 9.81e6, rho = 1000.0;
    const double period = 4.0 * H / std::sqrt(E / rho);
    s["shape_function"] = shape;
    s["grid"]["cell_size"] = h;
    s["grid"]["extent"][0] = 2 * h;
    s["grid"]["extent"][1] = H + 4 * h;
    s["bodies"][0]["box"]["max"][0] = 2 * h;
    s["conditions"].remove(3);  // no gravity
    YAML::Node t(YAML::NodeType::Map);
    t["name"] = "pressure";
    t["type"] = "traction";
    t["traction"] = std::vector<double>{0.0, -p};
    t["surface"] = "y_max";
    t["box_min"] = std::vector<double>{0.0, H - 0.5 * h};
    t["box_max"] = std::vector<double>{2 * h, H};
    t["amplitude"]["half_cosine_ramp"] = 2 * period;
    s["conditions"].push_back(t);
    YAML::Node d(YAML::NodeType::Map);
    d["type"] = "local_damping";
    d["coefficient"] = 0.8;
    d["end_time"] = 30 * period;  // the damped stage; then undamped to the end
    s["conditions"].push_back(d);
    s["time"]["duration"] = 40 * period;
    Registry registry;
    auto sim = test::load(s, "verification/elastic_column.yaml", registry);
    auto& solver = test::as<2>(*sim).solver;
    test::as<2>(*sim).run(test::quiet_run());
    const auto& P = solver.particles;
    double worst = 0.0;
    for (Index q = 0; q < P.count; ++q)
      if (P.reference_position[2 * q + 1] < H - h)  // below the loaded top cell
        worst = std::max(worst, std::fabs(P.stress[q * kVoigt + YY] + p));
    const double applied = solver.conditions[3]->reactions()[1];
    const double base = solver.conditions[0]->reactions()[1];
    std::printf(
        "%s: max |sigma_yy + p| / p = %.3e below the top cell; applied %.6f, base %.6f "
        "(p w = %.6f) N/m\n",
        shape, worst / p, applied, base, p * 2 * h);
    EXPECT_NEAR(applied, -p * 2 * h, 1e-9 * p * h);  // the whole surface is loaded
    EXPECT_NEAR(base, p * 2 * h, 0.01 * p * 2 * h);  // equilibrium
    EXPECT_LE(worst, 0.01 * p);                      // uniform stress
  }
}

// A traction box that holds two rows of particles would load the surface twice (each loaded
// particle carries t A_p): refused with the positions of two particles one behind the other.
// A box around the top row alone, on a graded grid whose top cells are split, is accepted.
TEST(Conditions, TractionBoxMustHoldOneRowOfParticles) {
  const std::string head = std::string(R"(tsuchi: 1
grid:
  origin: [0, 0]
  extent: [1, 1]
  cell_size: 0.1
  refine: [{axis: y, from: 0.5, to: 0.6, cell_size: 0.05}]
)") + test::kBlockOnFloor;
  const std::string load =
      "  - {type: traction, traction: [0, -1000], surface: y_max, box_min: [0.2, 0.55], "
      "box_max: [0.8, 0.6]}\n";
  const std::string two_rows = test::replace(head, "time:", load + "time:");
  const std::string e = test::error_of(two_rows);
  EXPECT_NE(e.find("one behind the other"), std::string::npos) << e;
  EXPECT_NE(e.find("surface row"), std::string::npos) << e;
  // the block's top cell [0.5, 0.6] is split in two: its top row of particles is at 0.5875
  EXPECT_EQ(
      test::error_of(test::replace(two_rows, "box_min: [0.2, 0.55]", "box_min: [0.2, 0.575]")),
      "(no error)");
}

// grid.leaving_particles: remove. A body thrown out of the grid is removed particle by
// particle as it leaves, while a second body of another material (with state variables) is
// untouched: the mass left is exactly the second body's, and its particles keep their state
// and position. A traction on the leaving body loses the removed particles' share. With
// `linear` shapes and with cpGIMP (which keeps current half-widths: they are compacted too).
class Removal : public ::testing::TestWithParam<const char*> {};

TEST_P(Removal, ParticlesLeavingTheGridAreRemoved) {
  YAML::Node s = test::body_leaving_the_grid();
  const bool cp_gimp = std::string(GetParam()) == "cpGIMP";
  if (cp_gimp) s["shape_function"] = YAML::Load("{type: gimp, variant: cpGIMP}");
  Registry registry;
  auto sim = test::load(s, "verification/test.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  Index removed_at_half = -1;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    if (removed_at_half < 0 && sv.time >= 0.05) removed_at_half = sv.removed_particles();
  });
  const auto& P = solver.particles;
  double mass = 0.0;
  for (Index q = 0; q < P.count; ++q) mass += P.mass[q];
  std::printf("removed %lld particles (%lld by t = 0.05 s); %lld left, mass %.12f kg/m\n",
              static_cast<long long>(solver.removed_particles()),
              static_cast<long long>(removed_at_half), static_cast<long long>(P.count), mass);
  EXPECT_EQ(solver.removed_particles(), 36);  // the whole mover, 6 x 6 particles
  EXPECT_GT(removed_at_half, 0);              // a column at a time, not all at once
  EXPECT_LT(removed_at_half, 36);
  EXPECT_EQ(P.count, 81);  // the stayer's 9 x 9
  EXPECT_NEAR(mass, 1000 * 0.06 * 0.06, 1e-12);
  ASSERT_EQ(P.materials[0].end - P.materials[0].begin, 0);
  for (Index q = 0; q < P.count; ++q) {
    EXPECT_EQ(P.material[q], 1);
    EXPECT_LT(P.position[2 * q], 0.1 + 1e-9);  // the stayer stayed
  }
  EXPECT_EQ(P.state.size(), static_cast<std::size_t>(P.count * P.materials[1].state_count));
  EXPECT_DOUBLE_EQ(solver.conditions[0]->reactions()[0], 0.0);  // its particles are gone
  if (!cp_gimp) {
    EXPECT_TRUE(P.half_width.empty());  // linear keeps no current half-widths
    return;
  }
  ASSERT_EQ(P.half_width.size(), static_cast<std::size_t>(2 * P.count));
  for (Index q = 0; q < P.count; ++q)  // the stayer's own (l0 = h / 6, the mover's h / 4), F ~ I
    for (int d = 0; d < 2; ++d) EXPECT_NEAR(P.half_width[2 * q + d], 0.02 / 6, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Shapes, Removal, ::testing::Values("linear", "cpGIMP"));

}  // namespace
