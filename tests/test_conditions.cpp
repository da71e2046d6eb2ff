// Conditions: a pressure on the top of the elastic column (the `traction` plugin, through the
// particles of the top surface), brought to rest with `local_damping` in a first stage and
// then left undamped (damping acts on the constrained nodes too and would spoil the measured
// reaction), without gravity. The exact state is uniform, sigma_yy = -p, and the base carries
// p times the width. Linear shape functions (with B-splines the stress near the loaded free
// surface is 12 % off: an open finding, docs/validation.md).
#include <gtest/gtest.h>

#include <cmath>

#include "support.hpp"

namespace {

using namespace tsuchi;

TEST(Conditions, PressureOnTheTopOfAColumn) {
  for (const char* shape : {"linear"}) {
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
    t["ramp_time"] = 2 * period;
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

}  // namespace
