// Both soil laws in a boundary-value problem, through a real scenario file
// (share/scenarios/examples/sand_column_collapse.yaml): a cohesionless sand column slumps. Mass
// is conserved, the column spreads to well beyond its width, energy is dissipated plastically,
// and no particle carries tension (c = 0: every mean stress <= 0 and every stress admissible).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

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

// The shear box built from rigid walls (share/scenarios/examples/shear_box.yaml): after the
// damped consolidation stage the lower half is driven; reactions.csv holds every wall's forces.
// While it shears at a steady speed, the x forces on the two halves balance on average (their sum
// is the rate of change of the soil's momentum, which barely changes), and the upper half is held
// back (its walls push against the drive). Row by row they differ by the contact chatter.
TEST(ShearBox, ReactionsOfTheTwoHalves) {
  YAML::Node s = test::read_yaml("share/scenarios/examples/shear_box.yaml");
  s["stages"][1]["duration"] = 0.19;  // of the 0.5 s of shearing
  Registry registry;
  auto sim = test::load(s, "examples/shear_box.yaml", registry);
  const std::string out = test::temporary_directory("shear_box");
  test::as<2>(*sim).run(test::quiet_run(out));
  std::ifstream in(out + "/reactions.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> columns;
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) columns.push_back(c);
  double worst = 0.0, upper_mean = 0.0, sum_mean = 0.0;
  int rows = 0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    double upper = 0.0, lower = 0.0, time = 0.0;
    std::string cell;
    for (std::size_t k = 0; std::getline(row, cell, ','); ++k) {
      const double v = std::stod(cell);
      const std::string& c = columns[k];
      if (c == "time") time = v;
      const bool fx = c.size() > 8 && c.compare(c.size() - 8, 8, "_force_x") == 0;
      if (fx && c.rfind("upper_", 0) == 0) upper += v;
      if (fx && c.rfind("lower_", 0) == 0) lower += v;
    }
    if (time < 0.15) continue;  // sheared from t = 0.1 s
    worst = std::max(worst, std::fabs(upper + lower) / std::fabs(upper));
    upper_mean += upper;
    sum_mean += upper + lower;
    ++rows;
  }
  ASSERT_GT(rows, 10);
  upper_mean /= rows;
  sum_mean /= rows;
  std::printf(
      "shear force on the upper half %.1f N/m (nominal tau %.2f kPa); halves balance "
      "to %.3f %% on average, %.2f %% row by row\n",
      upper_mean, -upper_mean / 0.3e3, 100 * std::fabs(sum_mean / upper_mean), 100 * worst);
  EXPECT_LT(upper_mean, 0.0);
  EXPECT_LE(std::fabs(sum_mean), 0.01 * std::fabs(upper_mean));
}

}  // namespace
