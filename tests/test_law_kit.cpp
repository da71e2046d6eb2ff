// The law test kit (tsuchi/law_check.hpp, `tsuchi law-check`, issue 21 part 3): every in-tree
// law passes every check, in 3-D and plane strain, with the settings that exercise its corners
// (softening, apex, tension cut-off, cones); and the kit fails the laws that break a check on
// purpose (tests/plugins/faulty_law.cpp: not objective, NaN, an understated wave modulus).
#include <gtest/gtest.h>

#include <fstream>

#include "support.hpp"
#include "tsuchi/element_test.hpp"

namespace {

using namespace tsuchi;

const std::string kFaultyDir = TSUCHI_TEST_FAULTY_LAW_DIR;

// The kit's report on a material block (and an optional law_check block).
LawCheckReport check(const std::string& name, const std::string& material,
                     const std::string& options = "") {
  const std::string dir = test::temporary_directory("law_kit_" + name);
  std::ofstream(dir + "/check.yaml") << "tsuchi: 1\nplugin_path: [" << kFaultyDir << "]\n"
                                     << "material: " << material << "\n"
                                     << (options.empty() ? "" : "law_check: " + options + "\n");
  Registry registry;
  LawCheckReport report = run_law_check_file(dir + "/check.yaml", registry);
  for (const LawCheckResult& r : report.results)
    std::printf("%s: %-4s %-15s %s\n", name.c_str(), r.passed ? "ok" : "FAIL", r.check.c_str(),
                r.detail.c_str());
  return report;
}

void expect_all_pass(const std::string& name, const std::string& material) {
  for (const char* dimension : {"", "{plane_strain: true}"}) {
    const LawCheckReport report = check(name, material, dimension);
    EXPECT_EQ(report.results.size(), 6u);
    for (const LawCheckResult& r : report.results)
      EXPECT_TRUE(r.passed) << name << (*dimension ? " (plane strain)" : "") << ": " << r.check
                            << ": " << r.detail;
  }
}

bool passed(const LawCheckReport& report, const std::string& check) {
  for (const LawCheckResult& r : report.results)
    if (r.check == check) return r.passed;
  ADD_FAILURE() << "no check '" << check << "'";
  return false;
}

TEST(LawKit, LinearElasticPassesEveryCheck) {
  expect_all_pass("linear_elastic",
                  "{law: linear_elastic, youngs_modulus: 2.0e7, poisson_ratio: 0.3}");
}

TEST(LawKit, DruckerPragerPassesEveryCheckWithEachCorner) {
  expect_all_pass("dp_sand",
                  "{law: drucker_prager, youngs_modulus: 2.0e7, poisson_ratio: 0.3, "
                  "friction_angle: 33, dilatancy_angle: 0, cohesion: 0}");
  expect_all_pass("dp_cutoff",
                  "{law: drucker_prager, youngs_modulus: 2.0e7, poisson_ratio: 0.25, "
                  "friction_angle: 30, dilatancy_angle: 10, cohesion: 5.0e3, "
                  "tension_cutoff: 2.0e3, cone: plane_strain}");
  expect_all_pass("dp_softening",
                  "{law: drucker_prager, youngs_modulus: 2.0e7, poisson_ratio: 0.3, "
                  "friction_angle: 40, dilatancy_angle: 10, cohesion: 10.0e3, "
                  "residual_friction_angle: 30, residual_cohesion: 0, softening_start: 0.001, "
                  "softening_end: 0.02, cone: inscribed}");
}

TEST(LawKit, MohrCoulombPassesEveryCheckWithEachCorner) {
  expect_all_pass("mc_sand",
                  "{law: mohr_coulomb, youngs_modulus: 2.0e7, poisson_ratio: 0.3, "
                  "friction_angle: 33, dilatancy_angle: 0, cohesion: 0}");
  expect_all_pass("mc_cutoff",
                  "{law: mohr_coulomb, youngs_modulus: 2.0e7, poisson_ratio: 0.25, "
                  "friction_angle: 30, dilatancy_angle: 10, cohesion: 5.0e3, "
                  "tension_cutoff: 2.0e3}");
  // Tresca with c = 20 kPa: the second default start (q = 44.7 kPa) lies outside; the kit says so
  const std::string tresca =
      "{law: mohr_coulomb, youngs_modulus: 3.0e6, poisson_ratio: 0.45, "
      "friction_angle: 0, dilatancy_angle: 0, cohesion: 20.0e3}";
  const LawCheckReport outside = check("mc_tresca_outside", tresca);
  ASSERT_EQ(outside.results.size(), 1u);
  EXPECT_FALSE(outside.results[0].passed);
  EXPECT_NE(outside.results[0].detail.find("start stress 2 lies outside the law's yield surface"),
            std::string::npos);
  for (const char* dimension : {"", "plane_strain: true, "}) {
    const LawCheckReport report =
        check("mc_tresca", tresca,
              std::string("{") + dimension +
                  "start_stresses: [[-100e3, -100e3, -100e3, 0, 0, 0], [-90e3, -110e3, -90e3, 0, "
                  "0, -5e3]]}");
    ASSERT_EQ(report.results.size(), 6u);
    for (const LawCheckResult& r : report.results)
      EXPECT_TRUE(r.passed) << r.check << ": " << r.detail;
  }
}

TEST(LawKit, ModifiedCamClayPassesEveryCheck) {
  expect_all_pass("mcc_nc",
                  "{law: modified_cam_clay, lambda: 0.2, kappa: 0.04, M: 1.2, "
                  "poisson_ratio: 0.3, N: 2.8, OCR: 1}");
  expect_all_pass("mcc_oc",
                  "{law: modified_cam_clay, lambda: 0.15, kappa: 0.03, "
                  "friction_angle_cs: 30, poisson_ratio: 0.25, e0: 0.8, OCR: 4}");
}

// The faulty law adds its stiffness to the normal components only: rotated, it answers
// differently; and it reports half its stiffness as the wave modulus when told to.
TEST(LawKit, FailsALawThatBreaksACheck) {
  const std::string faulty =
      "{law: test_faulty_law, wave_modulus: 1.0e7, from_step: 1000000, fault: ";
  const LawCheckReport anisotropic = check("not_objective", faulty + "fail}");
  EXPECT_FALSE(passed(anisotropic, "objectivity"));
  EXPECT_TRUE(passed(anisotropic, "zero increment"));
  EXPECT_TRUE(passed(anisotropic, "wave modulus"));
  const LawCheckReport understated = check("understated", faulty + "understated_modulus}");
  EXPECT_FALSE(passed(understated, "wave modulus"));
  const LawCheckReport nan =
      check("nan", "{law: test_faulty_law, wave_modulus: 1.0e7, from_step: 0, fault: nan_stress}");
  EXPECT_FALSE(passed(nan, "random paths"));
  for (const LawCheckResult& r : nan.results)
    if (r.check == "random paths") {
      EXPECT_NE(r.detail.find("NaN stress (yy)"), std::string::npos);
    }
}

TEST(LawKit, TheCommandRunsOnAnElementTestFile) {
  const auto ok =
      test::run_app("law-check " + test::source_path("share/element_tests/report_triaxial.yaml"));
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("every check passed"), std::string::npos) << ok.output;
  const std::string dir = test::temporary_directory("law_kit_command");
  std::ofstream(dir + "/faulty.yaml")
      << "tsuchi: 1\nplugin_path: [" << kFaultyDir << "]\n"
      << "material: {law: test_faulty_law, wave_modulus: 1.0e7, from_step: 1000000, fault: fail}\n"
      << "law_check: {paths: 2, increments: 5, seed: 7}\n";
  const auto failed = test::run_app("law-check " + dir + "/faulty.yaml");
  EXPECT_EQ(failed.exit_code, 1) << failed.output;
  EXPECT_NE(failed.output.find("FAIL objectivity"), std::string::npos) << failed.output;
  std::ofstream(dir + "/bad.yaml") << "tsuchi: 1\nmaterial: {law: linear_elastic, youngs_modulus: "
                                      "1e7, poisson_ratio: 0.3}\nlaw_check: {pathz: 2}\n";
  const auto bad = test::run_app("law-check " + dir + "/bad.yaml");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("bad.yaml:3:"), std::string::npos) << bad.output;
}

// `tsuchi new-law` writes the template's five files with the name filled in, and refuses a bad
// name or a folder in use, writing nothing. (tests/test_out_of_tree.sh builds and tests what it
// writes against an installed Tsuchi.)
TEST(LawKit, NewLawWritesTheTemplateProject) {
  const std::string dir = test::temporary_directory("law_kit_new_law");
  const auto r = test::run_app("new-law wet_clay " + dir + "/wet_clay");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"wet_clay.cpp", "test_wet_clay.cpp", "CMakeLists.txt",
                           "element_tests.yaml", "scenario.yaml", "README.md"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/wet_clay/" + file)) << file;
  std::ifstream law(dir + "/wet_clay/wet_clay.cpp");
  const std::string text((std::istreambuf_iterator<char>(law)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("class WetClay final : public ConstitutiveLaw"), std::string::npos);
  EXPECT_NE(text.find("TSUCHI_PLUGIN(\"wet_clay\", registry)"), std::string::npos);
  EXPECT_EQ(text.find("@"), std::string::npos);  // every placeholder filled
  const auto again = test::run_app("new-law wet_clay " + dir + "/wet_clay");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.output.find("exists and is not empty"), std::string::npos) << again.output;
  const auto bad = test::run_app("new-law Wet-Clay " + dir + "/bad");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("use lower-case letters, digits and '_'"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad"));
}

}  // namespace
