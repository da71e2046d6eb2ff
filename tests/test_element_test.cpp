// `tsuchi element-test` with the drucker_prager plugin: the report's triaxial tests
// (share/element_tests/report_triaxial.yaml; t at failure against sigma3 sin(phi) /
// (1 - sin(phi)) within 1 %), the plastic dilatancy at failure against the flow potential,
// plane-strain simple shear reaching Davis's ratio, elastic isotropic and oedometric paths
// exact, and objectivity under a superposed rotation.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "support.hpp"
#include "tsuchi/element_test.hpp"
#include "tsuchi/kinematics.hpp"
#include "tsuchi/stress.hpp"

namespace {

using namespace tsuchi;

constexpr double kE = 10e6, kNu = 0.3;
const double kK = kE / (3 * (1 - 2 * kNu));

std::unique_ptr<ConstitutiveLaw> drucker_prager(double phi, double psi, const std::string& cone) {
  static Registry registry;
  if (registry.all().empty()) registry.load_directories(Registry::default_search_path());
  const PluginEntry& e = registry.find(PluginKind::law, "drucker_prager", {});
  ParameterSet p;
  const std::map<std::string, ParamValue> values{
      {"youngs_modulus", kE},   {"poisson_ratio", kNu}, {"friction_angle", phi},
      {"dilatancy_angle", psi}, {"cohesion", 0.0},      {"cone", cone},
      {"softening_start", 0.0}, {"softening_end", 0.0}, {"band_width", 0.0}};
  for (const auto& [k, v] : values) p.set(k, v, {});
  return e.make_law(p);
}

ElementTestSpec triaxial(double sigma3, double axial, int steps) {
  ElementTestSpec s;
  s.name = "triaxial";
  s.initial_stress = {-sigma3, -sigma3, -sigma3, 0, 0, 0};
  s.control.stress_controlled[XX] = s.control.stress_controlled[ZZ] = true;
  s.control.total_change[YY] = -axial;
  s.steps = steps;
  return s;
}

TEST(ElementTest, ReportTriaxialFailureStress) {
  // The ready-made input of share/, through the file reader and the CSV writer.
  const std::string out = test::temporary_directory("report_triaxial");
  Registry registry;
  const auto files = run_element_test_file(
      test::source_path("share/element_tests/report_triaxial.yaml"), out, registry);
  ASSERT_EQ(files.size(), 3u);
  const double phi = 33.0 * M_PI / 180.0;
  int k = 0;
  for (double sigma3 : {10e3, 20e3, 30e3}) {
    std::ifstream csv(files[k++]);
    std::string header, line, last;
    std::getline(csv, header);
    while (std::getline(csv, line)) last = line;
    // column "t" is the 17th (step, 6 strains, 6 stresses, p, q, s, t)
    std::stringstream row(last);
    std::string cell;
    double t = 0.0;
    for (int col = 0; col < 17 && std::getline(row, cell, ','); ++col) t = std::stod(cell);
    const double exact = sigma3 * std::sin(phi) / (1 - std::sin(phi));
    std::printf("sigma3 = %.0f kPa: t_f = %.4f kPa, exact %.4f kPa\n", sigma3 / 1e3, t / 1e3,
                exact / 1e3);
    EXPECT_NEAR(t, exact, 0.01 * exact);
  }
}

TEST(ElementTest, PlasticDilatancyAtFailureFollowsThePotential) {
  // Compression cone, psi = 10 deg: at failure (stress constant) all strain is plastic and
  // d eps_v / d eps_axial = 3 eta_bar / (eta_bar - sqrt(3)) for g = sqrt(J2) + eta_bar p.
  for (double psi : {0.0, 10.0, 33.0}) {
    auto law = drucker_prager(33.0, psi, "compression");
    const auto r = run_element_test(*law, triaxial(20e3, 0.1, 2000));
    const auto& a = r[r.size() - 11];
    const auto& b = r.back();
    const double dv =
        (b.strain[XX] + b.strain[YY] + b.strain[ZZ]) - (a.strain[XX] + a.strain[YY] + a.strain[ZZ]);
    const double da = b.strain[YY] - a.strain[YY];
    const double s = std::sin(psi * M_PI / 180.0);
    const double eta_bar = 6 * s / (std::sqrt(3.0) * (3 - s));
    const double expected = 3 * eta_bar / (eta_bar - std::sqrt(3.0));
    std::printf("psi = %.0f: d eps_v / d eps_a = %.6f (potential: %.6f)\n", psi, dv / da, expected);
    EXPECT_NEAR(dv / da, expected, 1e-6);
    EXPECT_NEAR(b.state[1] - a.state[1], dv, 1e-9);  // all of it plastic
  }
}

TEST(ElementTest, PlaneStrainSimpleShearReachesDavisRatio) {
  // Constant normal stress, shear strain driven; the plane-strain match fitted to psi gives
  // tau / sigma_n = sin(phi) cos(psi) / (1 - sin(phi) sin(psi)) (Davis 1968).
  for (double psi : {0.0, 33.0}) {
    auto law = drucker_prager(33.0, psi, "plane_strain");
    ElementTestSpec s;
    s.name = "simple_shear";
    s.initial_stress = {-100e3, -100e3, -100e3, 0, 0, 0};
    s.control.stress_controlled[YY] = true;
    s.control.total_change[XY] = 0.5 * 2.0;  // gamma = 200 %: the steady state
    s.steps = 4000;
    const auto r = run_element_test(*law, s);
    const double ratio = std::fabs(r.back().stress[XY]) / 100e3;
    const double f = std::sin(33.0 * M_PI / 180), c = std::cos(psi * M_PI / 180),
                 g = std::sin(psi * M_PI / 180);
    const double davis = f * c / (1 - f * g);
    std::printf("psi = %.0f: tau / sigma_n = %.6f, Davis %.6f\n", psi, ratio, davis);
    EXPECT_NEAR(ratio, davis, 1e-3 * davis);
    EXPECT_NEAR(r.back().stress[YY], -100e3, 1e-3);  // the control held the normal stress
  }
}

TEST(ElementTest, ElasticPathsAreExact) {
  auto law = drucker_prager(33.0, 0.0, "compression");
  ElementTestSpec iso;
  iso.initial_stress = {-10e3, -10e3, -10e3, 0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    iso.control.stress_controlled[k] = true;
    iso.control.total_change[k] = -90e3;
  }
  iso.steps = 9;
  const auto r = run_element_test(*law, iso);
  const double ev = r.back().strain[XX] + r.back().strain[YY] + r.back().strain[ZZ];
  EXPECT_NEAR(ev, -90e3 / kK, 1e-12);
  // Oedometer from an isotropic state, small strain (stays elastic): d sigma_h / d sigma_v =
  // nu / (1 - nu).
  ElementTestSpec oed;
  oed.initial_stress = {-50e3, -50e3, -50e3, 0, 0, 0};
  oed.control.total_change[YY] = -1e-4;
  oed.steps = 5;
  const auto o = run_element_test(*law, oed);
  EXPECT_EQ(o.back().state[2], 0.0);
  EXPECT_NEAR((o.back().stress[XX] + 50e3) / (o.back().stress[YY] + 50e3), kNu / (1 - kNu), 1e-12);
}

TEST(ElementTest, ObjectiveUnderASuperposedRotation) {
  // A stressed point at failure, rotated rigidly by 90 degrees about z in small increments
  // through the core's Jaumann update and the law (zero strain increment): its invariants are
  // kept and the tensor is the rotated one.
  auto law = drucker_prager(33.0, 0.0, "compression");
  auto r = run_element_test(*law, triaxial(20e3, 0.02, 400));  // on the cone
  std::array<double, 6> s = r.back().stress;
  std::vector<double> state = r.back().state;
  const double p0 = mean_stress(s.data()), j0 = second_invariant(s.data());
  const double sxx = s[XX], syy = s[YY];
  const int steps = 20000;
  const double w[3] = {0.0, 0.0, -0.5 * M_PI / steps};
  const double zero[6] = {};
  for (int n = 0; n < steps; ++n) {
    rotate_stress_jaumann(s.data(), w);
    MaterialPointBatch b;
    b.count = 1;
    b.stress = s.data();
    b.strain_increment = zero;
    b.rotation_increment = w;
    b.state = state.data();
    law->update(b);
  }
  EXPECT_NEAR(mean_stress(s.data()), p0, 1e-9 * std::fabs(p0));
  EXPECT_NEAR(second_invariant(s.data()), j0, 2e-4 * j0);  // explicit rotation: O(dtheta)
  EXPECT_NEAR(s[XX], syy, 1e-3 * std::fabs(syy));          // axes swapped
  EXPECT_NEAR(s[YY], sxx, 1e-3 * std::fabs(syy));
}

}  // namespace

namespace {

// Issue 17: an output folder named to break out of a shell's quotes ran `id` when the app
// plotted through system(). The plot now runs through posix_spawn with an argument vector:
// the folder is only a folder, and the plot lands in it.
TEST(ElementTest, AnOutputFolderNameIsNeverRunByAShell) {
  const std::string dir = tsuchi::test::temporary_directory("element_test_quotes");
  const std::string file = dir + "/quotes.yaml";
  std::ofstream(file) << R"(tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: oedometer, path: oedometer, vertical_strain: 0.01, steps: 10}
output:
  directory: "x'; id > INJECTED.txt; echo '"
)";
  const auto r = tsuchi::test::run_app(
      "element-test " + file, "cd " + dir + " && " + tsuchi::test::binary_path("bin/tsuchi"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/INJECTED.txt")) << r.output;
  const std::filesystem::path folder = std::filesystem::path(dir) / "x'; id > INJECTED.txt; echo '";
  EXPECT_TRUE(std::filesystem::exists(folder / "oedometer.csv")) << r.output;
  if (std::filesystem::exists("/usr/bin/python3")) {  // the plot too, where it can be made
    EXPECT_TRUE(std::filesystem::exists(folder / "element_tests.png")) << r.output;
  }
}

}  // namespace
