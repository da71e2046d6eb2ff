// What a user sees when a constitutive law goes wrong (issue 21, part 5): the law that threw,
// returned NaN, failed or gave no wave modulus is named with its material, the particles and
// the step and time (runs) or the increment (element tests). tests/plugins/faulty_law.cpp goes
// wrong on purpose at a chosen step and particle.
#include <gtest/gtest.h>

#include <fstream>

#include "support.hpp"

namespace {

using namespace tsuchi;

const std::string kFaultyDir = TSUCHI_TEST_FAULTY_LAW_DIR;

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

}  // namespace
