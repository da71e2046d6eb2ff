// The energy ledger (docs/theory.md, "Energy ledger") against analytic work and energy:
// - the elastic column (share/scenarios/verification/elastic_column.yaml, 1 m, rho0 g H / E =
//   1e-3, laterally confined, nu = 0) under gravity ramped over thirty periods: the work of
//   gravity and the strain energy are both U = (rho g)^2 H^3 w / (6 E) (a slow, proportional
//   load: W = F u / 2); with gravity applied at once and local damping, gravity does 2U at rest
//   and the damper takes U; with a ramped traction q on its top instead, its work and the
//   strain energy are q^2 H w / (2 E);
// - the sliding block (sliding_block.yaml, mu = 0.3): the floor's work is -mu M g s over the
//   distance s its centre of mass slid, and the block's kinetic energy goes into it;
// - the colliding disks (no condition): the balance error is the drift of the total energy;
// - a rigid plate dragged over an elastic block (rigid_plate_drag.yaml, PIC): its drive's work
//   is the plate's kinetic energy and the friction's dissipation, and the contacts' work (the
//   plate's side and the block's) is that dissipation.
// Tolerances: 2 % where the discretisation enters (32 cells, linear shapes: the stresses' L2
// error is 0.8 % of rho0 g H, docs/validation.md, and an energy's relative error is at most
// twice its stress's), 2 % for the block (the floor's contact resolves within
// its layer of nodes), 1e-4 U for the balance of a quasi-static run (time integration only),
// and 1e-3 U for the plastic dissipation of an elastic law (the stress work of the rate form
// and the stored energy differ at the order of the strain, 1e-3).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support.hpp"
#include "tsuchi/output.hpp"

namespace {

using namespace tsuchi;

struct Ledger {
  std::vector<std::string> names;  // of the conditions
  std::vector<double> work;        // per condition
  double contact = 0.0, strain = 0.0, dissipation = 0.0, error = 0.0, kinetic = 0.0;
  double start_kinetic = 0.0, mass = 0.0, displacement_x = 0.0;  // mean, of the particles
  double csv_error = NAN;  // energy_balance_error in series.csv's last row
  std::string directory;   // of the run's output
  double work_of(const std::string& name) const {
    for (std::size_t c = 0; c < names.size(); ++c)
      if (names[c] == name) return work[c];
    ADD_FAILURE() << "no condition " << name;
    return NAN;
  }
};

// The last value of `column` in the CSV file at `path`.
double last_value(const std::string& path, const std::string& column) {
  std::ifstream in(path);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<std::string> names, cells;
  std::stringstream h(header), l(last);
  for (std::string s; std::getline(h, s, ',');) names.push_back(s);
  for (std::string s; std::getline(l, s, ',');) cells.push_back(s);
  for (std::size_t k = 0; k < names.size() && k < cells.size(); ++k)
    if (names[k] == column) return std::stod(cells[k]);
  return NAN;
}

Ledger run(const YAML::Node& scenario, const std::string& name) {
  Registry registry;
  auto sim = test::load(scenario, name, registry);
  Solver<2>& sv = test::as<2>(*sim).solver;
  Ledger r;
  const std::string dir = test::temporary_directory(  // one per test: ctest runs them at once
      std::string("ledger_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::vector<double> start_position;
  test::as<2>(*sim).run(test::quiet_run(dir), [&](const Solver<2>& solver) {
    if (start_position.empty()) start_position = solver.particles.reference_position;
  });
  const auto q = global_quantities(sv.particles);
  for (const auto& c : sv.conditions) r.names.push_back(c.name);
  r.work = sv.condition_work();
  r.contact = sv.contact_work();
  r.strain = sv.strain_energy();
  r.dissipation = q.internal_energy - (r.strain - sv.start_strain_energy());
  double total_work = r.contact;
  for (const double w : r.work) total_work += w;
  r.error = q.kinetic_energy + q.internal_energy - sv.start_energy() - total_work;
  r.kinetic = q.kinetic_energy;
  r.mass = q.mass;
  for (Index p = 0; p < sv.particles.count; ++p)
    r.displacement_x += sv.particles.mass[p] *
                        (sv.particles.position[2 * p] - sv.particles.reference_position[2 * p]);
  r.displacement_x /= q.mass;
  r.csv_error = last_value(dir + "/series.csv", "energy_balance_error");
  r.directory = dir;
  return r;
}

YAML::Node column() {
  return test::read_yaml("share/scenarios/verification/elastic_column.yaml");
}

// U = (rho g)^2 H^3 w / (6 E) of the column's self-weight [J/m]
const double kWeightEnergy = std::pow(1000.0 * 9.81, 2) * 1.0 * 0.0625 / (6.0 * 9.81e6);

TEST(EnergyLedger, AColumnUnderGravityStoresTheWorkOfGravity) {
  const Ledger r = run(column(), "verification/elastic_column.yaml");
  std::printf(
      "ramped gravity: work %.6f, strain energy %.6f, U %.6f J/m; balance %.2e, "
      "dissipation %.2e, base %.2e\n",
      r.work_of("gravity"), r.strain, kWeightEnergy, r.error, r.dissipation, r.work_of("base"));
  EXPECT_NEAR(r.work_of("gravity"), kWeightEnergy, 0.02 * kWeightEnergy);
  EXPECT_NEAR(r.strain, kWeightEnergy, 0.02 * kWeightEnergy);
  EXPECT_LT(std::fabs(r.error), 1e-4 * kWeightEnergy);
  EXPECT_LT(std::fabs(r.dissipation), 1e-3 * kWeightEnergy);
  EXPECT_LT(std::fabs(r.work_of("base")), 1e-4 * kWeightEnergy);  // a fixed base does none
  EXPECT_NEAR(r.csv_error, r.error, 1e-9 * kWeightEnergy);        // series.csv says the same
}

TEST(EnergyLedger, DampingTakesHalfTheWorkOfASuddenWeight) {
  YAML::Node s = column();
  YAML::Node conditions = s["conditions"];
  conditions[3].remove("amplitude");  // gravity at once
  conditions.push_back(YAML::Load("{name: damping, type: local_damping, coefficient: 0.8}"));
  const Ledger r = run(s, "verification/elastic_column.yaml");
  std::printf(
      "sudden gravity, damped: gravity %.6f (2U %.6f), damping %.6f, kinetic %.2e, "
      "balance %.2e\n",
      r.work_of("gravity"), 2 * kWeightEnergy, r.work_of("damping"), r.kinetic, r.error);
  EXPECT_NEAR(r.work_of("gravity"), 2.0 * kWeightEnergy, 0.04 * kWeightEnergy);
  EXPECT_NEAR(r.work_of("damping"), -kWeightEnergy, 0.02 * kWeightEnergy);
  EXPECT_LT(r.kinetic, 1e-6 * kWeightEnergy);  // at rest
  EXPECT_LT(std::fabs(r.error), 1e-4 * kWeightEnergy);
}

TEST(EnergyLedger, ATractionsWorkIsTheStrainEnergyItLeaves) {
  YAML::Node s = column();
  s["conditions"][3] = YAML::Load(
      "{name: load, type: traction, traction: [0, -9810], surface: y_max, box_min: [0, 0.985], "
      "box_max: [0.0625, 1.0], amplitude: {half_cosine_ramp: 1.212}}");
  const Ledger r = run(s, "verification/elastic_column.yaml");
  const double U = 9810.0 * 9810.0 * 1.0 * 0.0625 / (2.0 * 9.81e6);  // q^2 H w / (2 E)
  std::printf("traction: work %.6f, strain %.6f, U %.6f J/m, balance %.2e\n", r.work_of("load"),
              r.strain, U, r.error);
  EXPECT_NEAR(r.work_of("load"), U, 0.02 * U);
  EXPECT_NEAR(r.strain, U, 0.02 * U);
  EXPECT_LT(std::fabs(r.error), 1e-4 * U);
}

TEST(EnergyLedger, TheFloorsFrictionWorkIsMuNs) {
  const Ledger r = run(test::read_yaml("share/scenarios/verification/sliding_block.yaml"),
                       "verification/sliding_block.yaml");
  const double friction = -0.3 * r.mass * 9.81 * r.displacement_x;  // -mu N s
  const double start_kinetic = 0.5 * r.mass * 1.0 * 1.0;
  std::printf(
      "sliding block: floor %.4f, -mu N s %.4f (s = %.4f m), kinetic at start %.4f, end "
      "%.2e, balance %.2e J/m\n",
      r.work_of("floor"), friction, r.displacement_x, start_kinetic, r.kinetic, r.error);
  EXPECT_NEAR(r.work_of("floor"), friction, 0.02 * std::fabs(friction));
  EXPECT_NEAR(r.work_of("floor"), -start_kinetic, 0.02 * start_kinetic);  // it took it all
  EXPECT_LT(std::fabs(r.error), 0.01 * start_kinetic);
}

TEST(EnergyLedger, ClosedDisksBalanceIsTheirEnergyDrift) {
  const Ledger r = run(test::read_yaml("share/scenarios/verification/colliding_disks.yaml"),
                       "verification/colliding_disks.yaml");
  EXPECT_TRUE(r.work.empty());
  EXPECT_EQ(r.contact, 0.0);
  EXPECT_LT(std::fabs(r.error), 0.05 * 2.6);  // MUSL keeps their 2.6 J/m to 5 %
  EXPECT_NEAR(r.csv_error, r.error, 1e-9);
}

// The plate (200 kg/m, rotation held, y free) dragged over the block at 0.05 m/s, mu = 0.3, PIC
// (no transfer noise): the work its drive does on its held x is what the plate gains in
// kinetic energy, M v^2 / 2, plus what friction dissipates (the contact's friction_work),
// within 1 % (the block's elastic energy and the normal contact's losses are the rest:
// measured +0.07 %); the work of the contacts' impulses, the plate's side and the block's, is
// minus that dissipation within 1 % (measured 1e-4); and the balance closes to 1e-3 of the
// drive's work (measured 3e-4). Unbooked, the drive's 11.3 J/m stood in the balance error.
TEST(EnergyLedger, ADraggedPlatesDriveDoesItsEnergyAndTheFrictionsWork) {
  YAML::Node s = test::read_yaml("share/scenarios/verification/rigid_plate_drag.yaml");
  s["velocity_transfer"] = YAML::Load("{scheme: pic}");
  s["output"] = YAML::Load("{field_interval: 1.0, series_interval: 0.05}");
  const Ledger r = run(s, "verification/rigid_plate_drag.yaml");
  const double drive = r.work_of("plate");
  const double friction =
      last_value(r.directory + "/reactions.csv", "contact_plate_block_friction_work");
  const double plate_kinetic = 0.5 * 200.0 * 0.05 * 0.05;
  std::printf(
      "dragged plate: drive %.4f J/m, plate's kinetic energy %.4f + friction work %.4f = %.4f "
      "(%+.3f %%); contacts' work %.4f; balance %.2e (%.1e of the drive's)\n",
      drive, plate_kinetic, friction, plate_kinetic + friction,
      100.0 * (drive / (plate_kinetic + friction) - 1.0), r.contact, r.error, r.error / drive);
  EXPECT_GT(friction, 1.0);  // it slid
  EXPECT_NEAR(drive, plate_kinetic + friction, 0.01 * drive);
  EXPECT_NEAR(r.contact, -friction, 0.01 * friction);
  EXPECT_LT(std::fabs(r.error), 1e-3 * drive);
  EXPECT_NEAR(r.csv_error, r.error, 1e-9 * drive);
}

}  // namespace
