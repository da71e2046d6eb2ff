// What a user sees when a constitutive law goes wrong (issue 21, part 5): the law that threw,
// returned NaN, failed or gave no wave modulus is named with its material, the particles and
// the step and time (runs) or the increment (element tests). tests/plugins/faulty_law.cpp goes
// wrong on purpose at a chosen step and particle.
#include <gtest/gtest.h>

#include <fstream>

#include "tsuchi/element_test.hpp"

#include "support.hpp"

namespace {

using namespace tsuchi;

const std::string kFaultyDir = TSUCHI_TEST_FAULTY_LAW_DIR;
const std::string kInitialStateDir = TSUCHI_TEST_INITIAL_STATE_LAW_DIR;

std::string material(const std::string& fault) {
  return "{name: soil, law: test_faulty_law, density: 1800, wave_modulus: 1.0e7, fault: " + fault +
         ", from_step: 3, at_particle: 5}";
}

// A 2-D block on a floor, 0.001 s in steps of 1e-4 s.
test::AppResult run(const std::string& fault, const std::string& command = "run") {
  const std::string dir = test::temporary_directory("law_errors_" + fault + "_" + command);
  std::ofstream(dir + "/block.yaml")
      << "tsuchi: 1\nplugin_path: [" << kFaultyDir << "]\n"
      << "grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}\n"
      << "materials:\n  - " << material(fault) << "\n"
      << "bodies:\n  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}\n"
      << "conditions:\n  - {type: velocity, face: y_min, velocity_y: 0}\n"
      << "  - {type: gravity, acceleration: [0, -9.81]}\n"
      << "time: {duration: 0.001, dt: 1.0e-4}\n";
  const std::string out = command == "run" ? " --out " + dir + "/out --quiet" : "";
  const auto r = test::run_app(command + " " + dir + "/block.yaml" + out);
  std::printf("%s %s: exit %d: %s", fault.c_str(), command.c_str(), r.exit_code, r.output.c_str());
  return r;
}

test::AppResult element_test(const std::string& fault) {
  const std::string dir = test::temporary_directory("law_errors_element_" + fault);
  std::ofstream(dir + "/tests.yaml")
      << "tsuchi: 1\nplugin_path: [" << kFaultyDir << "]\n"
      << "material: {name: soil, law: test_faulty_law, density: 1800, wave_modulus: 1.0e7, "
      << "fault: " << fault << ", from_step: 3}\n"
      << "tests:\n  - {name: squeeze, path: triaxial_compression, confining_pressure: 50.0e3, "
         "axial_strain: 0.01, steps: 10}\n";
  const auto r =
      test::run_app("element-test " + dir + "/tests.yaml --out " + dir + "/out --no-plot");
  std::printf("element test, %s: exit %d: %s", fault.c_str(), r.exit_code, r.output.c_str());
  return r;
}

void expect_parts(const test::AppResult& r, int exit_code,
                  std::initializer_list<const char*> parts) {
  EXPECT_EQ(r.exit_code, exit_code);
  for (const char* part : parts) EXPECT_NE(r.output.find(part), std::string::npos) << part;
}

TEST(LawErrors, AnExceptionFromTheLawNamesLawMaterialParticlesStepAndTime) {
  expect_parts(run("throw"), 3,
               {"constitutive law 'test_faulty_law' of material 'soil' threw at step 3, "
                "t = 0.0003 s, in the batch of particles 0 to ",
                "positions from (", "the return mapping diverged"});
}

TEST(LawErrors, ANaNStressIsNamedAsNaNWithItsParticle) {
  expect_parts(run("nan_stress"), 3,
               {"constitutive law 'test_faulty_law' of material 'soil' failed at particle 5 ",
                "at step 3", "returned a NaN stress (yy)"});
}

TEST(LawErrors, APointTheLawFailedIsNamed) {
  expect_parts(run("fail"), 3,
               {"constitutive law 'test_faulty_law' of material 'soil' failed at particle 5 ",
                "no convergence in 50 iterations"});
}

TEST(LawErrors, AZeroWaveModulusFromUpdateIsRefused) {
  // it would otherwise fall back to the initial modulus and set the step silently
  expect_parts(run("zero_modulus"), 3,
               {"constitutive law 'test_faulty_law' of material 'soil' set max_wave_modulus to "
                "0 Pa at step 3",
                "set it in update() to the batch's largest K + 4G/3 [Pa]"});
}

TEST(LawErrors, AZeroInitialWaveModulusIsRefusedOnLoad) {
  expect_parts(run("zero_initial_modulus"), 2,
               {"block.yaml:5:",
                "constitutive law 'test_faulty_law' of material 'soil' gives "
                "an initial wave modulus of 0 Pa"});
  // `check` runs no plugin code (docs/trust.md): it cannot know, and says the file is valid
  EXPECT_EQ(run("zero_initial_modulus", "check").exit_code, 0);
}

TEST(LawErrors, ElementTestsNameTheIncrementAndNaN) {
  expect_parts(element_test("throw"), 3,
               {"element test 'squeeze' of material 'soil'", "the law threw at increment 4",
                "the return mapping diverged"});
  const auto nan = element_test("nan_stress");
  expect_parts(
      nan, 3,
      {"element test 'squeeze' of material 'soil'", "returned a NaN stress (yy) at increment 4"});
  EXPECT_EQ(nan.output.find("did not converge"), std::string::npos);
}

// --- the initial state (issue 21, part 1) --------------------------------------------------

// A 2-D layer 0.4 m deep under a geostatic stress (K0 = 0.5, rho = 2000 kg/m^3, g = 10), its
// law tests/plugins/initial_state_law.cpp, which keeps the pressure, height and density each
// point had when set_initial_state ran.
std::string layer(const std::string& law_extra, const std::string& rest) {
  return "tsuchi: 1\nplugin_path: [" + kInitialStateDir + "]\n" +
         "grid: {origin: [0, 0], extent: [0.4, 0.6], cell_size: 0.05}\n"
         "materials:\n  - {name: clay, law: test_initial_state, density: 2000, "
         "wave_modulus: 1.0e7" +
         law_extra +
         "}\n"
         "bodies:\n  - {material: clay, box: {min: [0, 0], max: [0.4, 0.4]}" +
         rest;
}

TEST(InitialState, TheLawSetsEachParticlesStateFromItsInitialStress) {
  Registry registry;
  auto sim =
      load_scenario_text(layer("",
                               ", initial_stress: {surface: 0.4, gravity: 10, k0: 0.5}}\n"
                               "conditions:\n  - {type: velocity, face: y_min, velocity_y: 0}\n"
                               "time: {duration: 0.001}\n"),
                         "layer.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  solver.initialize();
  const Particles<2>& P = solver.particles;
  ASSERT_GT(P.count, 0);
  for (Index p = 0; p < P.count; ++p) {
    const double y = P.position[p * 2 + 1];
    const double vertical = 2000.0 * 10.0 * (0.4 - y);  // sigma_v; p = (1 + 2 K0) / 3 sigma_v
    EXPECT_NEAR(P.state[p * 3 + 0], (1.0 + 2.0 * 0.5) / 3.0 * vertical, 1e-9 * 8000.0) << p;
    EXPECT_EQ(P.state[p * 3 + 1], y);
    EXPECT_NEAR(P.state[p * 3 + 2], 2000.0, 1e-9);
  }
}

TEST(InitialState, AnInadmissibleStartIsRefusedNamingTheParticle) {
  const std::string dir = test::temporary_directory("initial_state_refused");
  std::ofstream(dir + "/layer.yaml")
      << layer(", refuse_above: 5000",
               ", initial_stress: {surface: 0.4, gravity: 10, k0: 0.5}}\n"
               "conditions:\n  - {type: velocity, face: y_min, "
               "velocity_y: 0}\ntime: {duration: 0.001}\n");
  const auto r = test::run_app("run " + dir + "/layer.yaml --out " + dir + "/out --quiet");
  std::printf("exit %d: %s", r.exit_code, r.output.c_str());
  // p = 2/3 sigma_v exceeds 5 kPa below 0.025 m: the deepest particle row
  expect_parts(r, 2,
               {"constitutive law 'test_initial_state' of material 'clay' refused the initial "
                "state of particle ",
                "(position (", " m, stress (",
                ") Pa) at t = 0 s: p = ", " Pa lies outside the yield surface"});
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/series.csv"));  // stopped before it began
}

// A stage that asks for it sets the state again from the stresses reached: after a gravity
// stage, each point's start pressure is its pressure then.
TEST(InitialState, AStageSetsTheStateFromTheStressesItStartsWith) {
  Registry registry;
  auto sim =
      load_scenario_text(layer("",
                               "}\nconditions:\n  - {type: velocity, face: y_min, velocity_y: 0}\n"
                               "  - {type: velocity, face: x_min, velocity_x: 0}\n"
                               "  - {type: velocity, face: x_max, velocity_x: 0}\n"
                               "  - {type: gravity, acceleration: [0, -10]}\n"
                               "stages:\n  - {name: gravity, duration: 0.02}\n"
                               "  - {name: after, duration: 0.002, set_initial_state: true}\n"
                               "time: {courant: 0.5}\n"),
                         "layer.yaml", registry);
  auto& s = test::as<2>(*sim);
  int stage = 0;
  std::vector<double> pressure_at_switch, start_after;
  s.run(test::quiet_run(), [&](const Solver<2>& sv) {
    const Particles<2>& P = sv.particles;
    if (sv.stage() == 0) {  // the pressures after the last gravity step
      pressure_at_switch.assign(P.count, 0.0);
      for (Index p = 0; p < P.count; ++p) {
        const double* sigma = &P.stress[p * kVoigt];
        pressure_at_switch[p] = -(sigma[XX] + sigma[YY] + sigma[ZZ]) / 3.0;
      }
      for (Index p = 0; p < P.count; ++p) EXPECT_EQ(P.state[p * 3 + 0], 0.0);  // t = 0: none
    } else if (stage == 0) {
      stage = 1;
      start_after.assign(P.count, 0.0);
      for (Index p = 0; p < P.count; ++p) start_after[p] = P.state[p * 3 + 0];
    }
  });
  ASSERT_EQ(stage, 1);
  ASSERT_EQ(start_after.size(), pressure_at_switch.size());
  double largest = 0.0;
  for (std::size_t p = 0; p < start_after.size(); ++p) {
    EXPECT_EQ(start_after[p], pressure_at_switch[p]) << p;
    largest = std::max(largest, start_after[p]);
  }
  EXPECT_GT(largest, 1000.0);  // the gravity stage loaded the layer
}

TEST(InitialState, ElementTestsStartFromTheLawsInitialState) {
  Registry registry;
  registry.load_directories({kInitialStateDir});
  const PluginEntry& e = registry.find(PluginKind::law, "test_initial_state", {});
  ParameterSet p;
  p.set("wave_modulus", 1.0e7, {});
  p.set("refuse_above", INFINITY, {});
  const auto law = e.make_law(p);
  ElementTestSpec spec;
  spec.name = "iso";
  spec.initial_stress = {-30e3, -60e3, -30e3, 0, 0, 0};
  spec.density = 1800.0;
  spec.control.total_change[YY] = -0.001;
  spec.steps = 2;
  const auto records = run_element_test(*law, spec);
  EXPECT_EQ(records[0].state[0], 40e3);
  EXPECT_EQ(records.back().state[0], 40e3);  // set once, at the start
  EXPECT_EQ(records[0].state[2], 1800.0);
  p.set("refuse_above", 10e3, {});
  EXPECT_THROW(run_element_test(*e.make_law(p), spec), RunError);
}

}  // namespace
