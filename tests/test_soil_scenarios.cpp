// Both soil laws in a boundary-value problem, through a real scenario file
// (share/scenarios/examples/sand_column_collapse.yaml): a cohesionless sand column slumps. Mass
// is conserved, the column spreads to well beyond its width, energy is dissipated plastically,
// and no particle carries tension (c = 0: every mean stress <= 0 and every stress admissible).
#include <gtest/gtest.h>

#include <cmath>

#include "support.hpp"
#include "tsuchi/output.hpp"
#include "tsuchi/stress.hpp"

namespace {

using namespace tsuchi;

class SoilLaws : public ::testing::TestWithParam<const char*> {};

TEST_P(SoilLaws, SandColumnCollapse) {
  YAML::Node s = test::read_yaml("share/scenarios/examples/sand_column_collapse.yaml");
  s["grid"]["cell_size"] = 0.02;  // coarser than the example, for a quick test
  s["materials"][0]["law"] = GetParam();
  if (std::string(GetParam()) == "mohr_coulomb") s["materials"][0].remove("cone");
  Registry registry;
  auto sim = test::load(s, "examples/sand_column_collapse.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const auto start = global_quantities(solver.particles);
  test::as<2>(*sim).run(test::quiet_run());
  const auto& P = solver.particles;
  const auto end = global_quantities(P);
  EXPECT_NEAR(end.mass, start.mass, 1e-12 * start.mass);
  double runout = 0.0, worst_tension = 0.0, scale = 0.0;
  int yielded = 0;
  for (Index p = 0; p < P.count; ++p) {
    runout = std::max(runout, P.position[2 * p]);
    worst_tension = std::max(worst_tension, mean_stress(&P.stress[p * kVoigt]));
    scale = std::max(scale, std::fabs(mean_stress(&P.stress[p * kVoigt])));
    yielded += P.state[p * 3] > 0.0;  // equivalent plastic strain
  }
  std::printf(
      "%s: runout %.3f m (initial width 0.1 m), %d of %lld particles yielded, "
      "stress work %.3f J/m, kinetic energy at the end %.4f J/m\n",
      GetParam(), runout, yielded, static_cast<long long>(P.count), end.internal_energy,
      end.kinetic_energy);
  EXPECT_GT(runout, 0.2);                  // it collapsed and spread
  EXPECT_GT(yielded, P.count / 2);         // by plastic flow
  EXPECT_GT(end.internal_energy, 0.0);     // which dissipates energy
  EXPECT_LE(worst_tension, 1e-6 * scale);  // cohesionless: no tension anywhere
}

INSTANTIATE_TEST_SUITE_P(Laws, SoilLaws, ::testing::Values("drucker_prager", "mohr_coulomb"));

}  // namespace
