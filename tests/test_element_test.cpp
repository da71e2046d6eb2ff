// `tsuchi element-test` with the drucker_prager plugin: the report's triaxial tests
// (share/element_tests/report_triaxial.yaml; t at failure against sigma3 sin(phi) /
// (1 - sin(phi)) within 1 %), the plastic dilatancy at failure against the flow potential,
// plane-strain simple shear reaching Davis's ratio, elastic isotropic and oedometric paths
// exact, and objectivity under a superposed rotation. ElementTestStages: multi-stage paths
// (load, unload, reload, p-q stress targets, cycles), undrained triaxial compression against
// its analytic results, and the shipped clay example with its plots.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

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

namespace {

// Multi-stage paths, undrained triaxial compression and the plots (issue 21, part 6): an
// element-test file written here, read by the file reader and run in memory (the CSV holds 10
// digits; the checks go to 1e-10), and its CSV for the stage column.
using Columns = std::map<std::string, std::vector<double>>;
using Records = std::vector<tsuchi::ElementRecord>;

Columns read_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream header(line); std::getline(header, cell, ',');) names.push_back(cell);
  Columns columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    for (const std::string& name : names) {
      std::getline(row, cell, ',');
      columns[name].push_back(std::stod(cell));
    }
  }
  return columns;
}

std::string write_tests(const std::string& name, const std::string& material,
                        const std::string& tests) {
  const std::string dir = tsuchi::test::temporary_directory("element_stages_" + name);
  const std::string file = dir + "/" + name + ".yaml";
  std::ofstream(file) << "tsuchi: 1\nmaterial: " << material << "\ntests:\n" << tests;
  return file;
}

// The records of each test of an element-test file of `material` and `tests` (YAML text).
std::map<std::string, Records> run_tests(const std::string& name, const std::string& material,
                                         const std::string& tests) {
  static tsuchi::Registry registry;  // keeps the laws' plugins loaded
  const auto f = tsuchi::read_element_test_file(write_tests(name, material, tests), "", registry);
  std::map<std::string, Records> out;
  for (const auto& spec : f.tests) out[spec.name] = tsuchi::run_element_test(*f.law, spec);
  return out;
}

const std::string kElastic = "{law: linear_elastic, youngs_modulus: 10.0e6, poisson_ratio: 0.3}";
const std::string kClay =
    "{law: modified_cam_clay, lambda: 0.2, kappa: 0.04, M: 1.2, poisson_ratio: 0.3, N: 2.8, "
    "OCR: 1}";

// Compression positive, as the CSV: p, q = sqrt(3 J2), the signed sigma_a - sigma_r about y,
// the axial and volumetric strains, and the largest normal stress (the tolerances' scale).
double p_of(const tsuchi::ElementRecord& r) {
  return -(r.stress[0] + r.stress[1] + r.stress[2]) / 3;
}
double q_of(const tsuchi::ElementRecord& r) {
  return std::sqrt(3.0 * tsuchi::second_invariant(r.stress.data()));
}
double deviator_of(const tsuchi::ElementRecord& r) {
  return -r.stress[1] + 0.5 * (r.stress[0] + r.stress[2]);
}
double axial_of(const tsuchi::ElementRecord& r) {
  return -r.strain[1];
}
double volume_of(const tsuchi::ElementRecord& r) {
  return -(r.strain[0] + r.strain[1] + r.strain[2]);
}
double level_of(const tsuchi::ElementRecord& r) {
  return std::max({std::fabs(r.stress[0]), std::fabs(r.stress[1]), std::fabs(r.stress[2])});
}

TEST(ElementTestStages, ElasticLoadUnloadReloadReturnsToTheStart) {
  // Strain-controlled triaxial load, unload and reload, and isotropic p targets out and back:
  // a linear-elastic point ends where it started (to the Newton tolerance, 1e-10 of the
  // stress level, and round-off).
  const std::string tests = R"(
  - name: triaxial
    initial_pressure: 100.0e3
    stages:
      - {path: triaxial_compression, axial_strain: 0.01, steps: 50}
      - {path: triaxial_compression, axial_strain: 0, steps: 50}
      - {path: triaxial_compression, axial_strain: 0.01, steps: 20}
      - {path: triaxial_compression, axial_strain: 0, steps: 30}
  - name: isotropic
    initial_pressure: 100.0e3
    steps: 40
    stages: [{p: 1.0e6}, {p: 200.0e3}, {p: 2.0e6, spacing: log}, {p: 100.0e3}]
)";
  const auto r = run_tests("elastic_lur", kElastic, tests);
  const Records& t = r.at("triaxial");
  ASSERT_EQ(t.size(), 151u);
  EXPECT_EQ(t[0].stage, 0);
  EXPECT_EQ(t[50].stage, 1);
  EXPECT_EQ(t[51].stage, 2);
  EXPECT_EQ(t[150].stage, 4);
  const double peak_q = q_of(t[50]);
  EXPECT_NEAR(peak_q, kE * 0.01, 1e-9 * kE * 0.01);  // sigma_3 constant: dq = E d eps_a
  EXPECT_NEAR(q_of(t[120]), peak_q, 1e-9 * peak_q);  // reloaded to the same point
  double worst = 0.0;
  for (int k = 0; k < 6; ++k)
    worst = std::max(worst, std::fabs(t.back().stress[k] - t[0].stress[k]));
  std::printf(
      "triaxial load-unload-reload: q peak %.6f kPa (E eps_a %.6f), end |sigma - "
      "sigma_0| %.3e Pa, axial strain %.3e\n",
      peak_q / 1e3, kE * 0.01 / 1e3, worst, axial_of(t.back()));
  EXPECT_LE(worst, 1e-10 * 100e3);
  EXPECT_LE(std::fabs(axial_of(t.back())), 1e-17);
  const Records& iso = r.at("isotropic");
  ASSERT_EQ(iso.size(), 161u);
  double miss = 0.0;
  for (std::size_t row : {40u, 80u, 120u, 160u}) {
    const double target = row == 40 ? 1e6 : row == 80 ? 200e3 : row == 120 ? 2e6 : 100e3;
    EXPECT_NEAR(p_of(iso[row]), target, 1e-10 * level_of(iso[row])) << row;
    EXPECT_LE(q_of(iso[row]), 2e-10 * level_of(iso[row])) << row;
    miss = std::max(miss, std::fabs(p_of(iso[row]) - target) / level_of(iso[row]));
  }
  std::printf(
      "isotropic 100 -> 1000 -> 200 -> 2000 -> 100 kPa: p targets missed by %.2e of "
      "the stress level at most, eps_v at the end %.3e\n",
      miss, volume_of(iso.back()));
  EXPECT_LE(std::fabs(volume_of(iso.back())), 1e-15);
  // the CSV: one file per test, every stage in it, the stage column numbering them
  const std::string dir = tsuchi::test::temporary_directory("element_stages_elastic_csv");
  tsuchi::Registry registry;
  tsuchi::run_element_test_file(write_tests("elastic_lur_csv", kElastic, tests), dir, registry);
  const Columns csv = read_csv(dir + "/triaxial.csv");
  ASSERT_EQ(csv.at("stage").size(), 151u);
  EXPECT_EQ(csv.at("stage")[0], 0);
  EXPECT_EQ(csv.at("stage")[1], 1);
  EXPECT_EQ(csv.at("stage")[100], 2);
  EXPECT_EQ(csv.at("stage")[101], 3);
  EXPECT_EQ(csv.at("stage")[150], 4);
  EXPECT_EQ(csv.at("step")[150], 150);
}

TEST(ElementTestStages, DruckerPragerUnloadsElasticallyAfterYield) {
  // Drained triaxial compression onto the cone (sigma_3 = 20 kPa, axial 2 %), unloaded by
  // 0.1 % and reloaded to 3 %: the unloading is elastic, dq / d eps_a = E and
  // d eps_v / d eps_a = 1 - 2 nu at constant sigma_3; the reload yields again at the same t.
  const auto r = run_tests("dp_unload",
                           "{law: drucker_prager, youngs_modulus: 10.0e6, poisson_ratio: 0.3, "
                           "friction_angle: 33, dilatancy_angle: 0, cohesion: 0, cone: "
                           "compression}",
                           R"(
  - name: unload
    initial_pressure: 20.0e3
    stages:
      - {path: triaxial_compression, axial_strain: 0.02, steps: 400}
      - {path: triaxial_compression, axial_strain: 0.019, steps: 10}
      - {path: triaxial_compression, axial_strain: 0.03, steps: 200}
)");
  const Records& c = r.at("unload");
  const auto& peak = c[400];
  const auto& low = c[410];
  const double slope = (q_of(peak) - q_of(low)) / (axial_of(peak) - axial_of(low));
  const double dilatancy = (volume_of(peak) - volume_of(low)) / (axial_of(peak) - axial_of(low));
  std::printf(
      "DP unloading after yield: dq/d eps_a = %.9g (E %.9g, %.2e rel.), d eps_v/d eps_a "
      "= %.12f (1 - 2 nu = 0.4), plastic strain %.6e -> %.6e\n",
      slope, kE, slope / kE - 1, dilatancy, peak.state[0], low.state[0]);
  EXPECT_GT(peak.state[0], 0.0);  // it had yielded
  EXPECT_NEAR(slope, kE, 1e-9 * kE);
  EXPECT_NEAR(dilatancy, 1 - 2 * kNu, 1e-9);
  for (std::size_t row = 401; row <= 410; ++row)
    EXPECT_EQ(c[row].state[0], peak.state[0]) << row;  // no plastic strain on the way down
  const double phi = 33.0 * M_PI / 180.0;
  const auto sp = tsuchi::principal_stresses(c.back().stress);
  EXPECT_NEAR(0.5 * (sp[2] - sp[0]), 20e3 * std::sin(phi) / (1 - std::sin(phi)), 1e-6 * 20e3);
  EXPECT_GT(c.back().state[0], peak.state[0]);  // yields again
}

TEST(ElementTestStages, StressTargetsAreReached) {
  // Modified Cam Clay from NC at 100 kPa: isotropic to p = 200 kPa, q to 150 kPa at constant
  // sigma_3, q back to 50 kPa at constant p, then to p = 300 kPa, q = 90 kPa. Each stage ends
  // on its target to the Newton tolerance (1e-10 of the stress level), and the held quantity
  // holds on every row.
  const auto r = run_tests("targets", kClay, R"(
  - name: targets
    initial_pressure: 100.0e3
    steps: 50
    stages:
      - {p: 200.0e3}
      - {q: 150.0e3}
      - {q: 50.0e3, constant: p}
      - {p: 300.0e3, q: 90.0e3, steps: 100}
)");
  const Records& c = r.at("targets");
  ASSERT_EQ(c.size(), 251u);
  const std::size_t ends[4] = {50, 100, 150, 250};
  const double targets[4][2] = {{200e3, 0}, {250e3, 150e3}, {250e3, 50e3}, {300e3, 90e3}};
  double worst = 0.0;
  for (int k = 0; k < 4; ++k) {
    const auto& e = c[ends[k]];
    const double tol = 1e-10 * level_of(e);
    EXPECT_NEAR(p_of(e), targets[k][0], tol) << k;
    EXPECT_NEAR(deviator_of(e), targets[k][1], 2 * tol) << k;
    worst = std::max({worst, std::fabs(p_of(e) - targets[k][0]) / level_of(e),
                      std::fabs(deviator_of(e) - targets[k][1]) / level_of(e)});
  }
  for (std::size_t row = 51; row <= 100; ++row) {  // constant sigma_3
    EXPECT_NEAR(c[row].stress[0], -200e3, 1e-10 * level_of(c[row]));
    EXPECT_NEAR(c[row].stress[2], -200e3, 1e-10 * level_of(c[row]));
  }
  for (std::size_t row = 101; row <= 150; ++row)  // constant p
    EXPECT_NEAR(p_of(c[row]), 250e3, 1e-10 * level_of(c[row]));
  std::printf("stress targets: largest miss %.2e of the stress level; p_c %.3f kPa at the end\n",
              worst, c.back().state[0] / 1e3);
  EXPECT_GT(c[100].state[0], 250e3);  // loading at constant sigma_3 hardened the clay
}

TEST(ElementTestStages, CyclesRepeatTheirStages) {
  // {cycles: 3, stages: [q +50 kPa, q -50 kPa (extension), q 0]} at constant p after an
  // isotropic stage, elastic: 1 + 9 stages numbered in order, every cycle's ends on target.
  const auto r = run_tests("cycles", kElastic, R"(
  - name: cyclic
    initial_pressure: 100.0e3
    steps: 10
    stages:
      - {p: 150.0e3}
      - cycles: 3
        stages: [{q: 50.0e3, constant: p}, {q: -50.0e3, constant: p}, {q: 0, constant: p, steps: 5}]
)");
  const Records& c = r.at("cyclic");
  ASSERT_EQ(c.size(), 1u + 10 + 3 * 25);
  EXPECT_EQ(c.back().stage, 10);
  for (int cycle = 0; cycle < 3; ++cycle) {
    const std::size_t base = 10 + 25 * cycle;
    EXPECT_EQ(c[base + 1].stage, 2 + 3 * cycle);
    EXPECT_NEAR(deviator_of(c[base + 10]), 50e3, 1e-10 * 2e5);
    EXPECT_NEAR(deviator_of(c[base + 20]), -50e3, 1e-10 * 2e5);  // extension
    EXPECT_NEAR(c[base + 20].stress[1], -(150e3 - 2 * 50e3 / 3), 1e-10 * 2e5);
    EXPECT_NEAR(q_of(c[base + 25]), 0.0, 2e-10 * 2e5);
    EXPECT_NEAR(p_of(c[base + 25]), 150e3, 1e-10 * 2e5);
  }
}

TEST(ElementTestStages, UndrainedTriaxialOfLinearElasticity) {
  // Constant volume with sigma_xx = sigma_zz: p stays (Delta p = 0) and q = 3 G eps_a.
  const auto r = run_tests("undrained_elastic", kElastic, R"(
  - {name: undrained, path: undrained_triaxial, confining_pressure: 100.0e3, axial_strain: 0.01, steps: 20}
)");
  const Records& c = r.at("undrained");
  ASSERT_EQ(c.size(), 21u);
  const double G = kE / (2 * (1 + kNu));
  double worst_q = 0.0, worst_p = 0.0, worst_v = 0.0;
  for (const auto& row : c) {
    const double ea = axial_of(row);
    worst_q = std::max(worst_q, std::fabs(q_of(row) - 3 * G * ea) / (3 * G * 0.01));
    worst_p = std::max(worst_p, std::fabs(p_of(row) - 100e3) / 100e3);
    worst_v = std::max(worst_v, std::fabs(volume_of(row)));
    EXPECT_EQ(row.stress[0], row.stress[2]);
  }
  std::printf(
      "undrained elastic: q against 3 G eps_a %.2e rel., Delta p %.2e rel., eps_v %.2e, "
      "q at 1 %% %.6f kPa\n",
      worst_q, worst_p, worst_v, q_of(c.back()) / 1e3);
  EXPECT_LE(worst_q, 1e-10);
  EXPECT_LE(worst_p, 1e-10);
  EXPECT_LE(worst_v, 1e-15);
}

TEST(ElementTestStages, UndrainedTriaxialOfModifiedCamClayFromNC) {
  // From NC the effective stress path ends on the critical state at p / p0 = 2^(-Lambda),
  // Lambda = (lambda - kappa) / lambda = 0.8: 0.57435; q / p = M there. Also as a stage after
  // a drained isotropic unloading from 400 to 100 kPa (OCR R = 4): there the void ratio of the
  // start meets the critical state line at p / p0 = (R / 2)^Lambda = 1.74110.
  const auto r = run_tests("undrained_clay", kClay, R"(
  - {name: undrained, path: undrained_triaxial, confining_pressure: 100.0e3, axial_strain: 0.3, steps: 600}
  - name: overconsolidated
    initial_pressure: 400.0e3
    stages:
      - {p: 100.0e3, steps: 50}
      - {path: undrained_triaxial, axial_strain: 0.3, steps: 600}
)");
  const Records& c = r.at("undrained");
  const double ratio = p_of(c.back()) / 100e3, exact = std::pow(2.0, -0.8);
  const double eta = q_of(c.back()) / p_of(c.back());
  std::printf("undrained MCC: p/p0 = %.5f (2^-0.8 = %.5f, %.3f %%), q/p = %.5f, eps_v %.2e\n",
              ratio, exact, 100 * (ratio / exact - 1), eta, std::fabs(volume_of(c.back())));
  EXPECT_NEAR(ratio, exact, 0.01 * exact);
  EXPECT_NEAR(eta, 1.2, 0.01 * 1.2);
  EXPECT_LE(std::fabs(volume_of(c.back())), 1e-15);
  EXPECT_NEAR(c.back().state[1], c.front().state[1], 1e-14);  // the void ratio: no drainage
  const Records& oc = r.at("overconsolidated");
  const double v50 = volume_of(oc[50]);
  double drift = 0.0;
  for (std::size_t row = 51; row < oc.size(); ++row)
    drift = std::max(drift, std::fabs(volume_of(oc[row]) - v50));
  const double rise = p_of(oc.back()) / p_of(oc[50]), heavy = std::pow(2.0, 0.8);
  std::printf(
      "undrained MCC from OCR 4: p %.2f -> %.2f kPa: p/p0 = %.5f ((R/2)^0.8 = %.5f, "
      "%.3f %%), q/p %.5f, volume held to %.1e\n",
      p_of(oc[50]) / 1e3, p_of(oc.back()) / 1e3, rise, heavy, 100 * (rise / heavy - 1),
      q_of(oc.back()) / p_of(oc.back()), drift);
  EXPECT_LE(drift, 1e-15);
  EXPECT_NEAR(rise, heavy, 0.01 * heavy);
  EXPECT_NEAR(q_of(oc.back()) / p_of(oc.back()), 1.2, 0.01 * 1.2);
}

TEST(ElementTestStages, TheShippedClayExamplePlots) {
  // share/examples/modified_cam_clay/element_tests.yaml through the app, with its plots (e-ln
  // p: the law has a void_ratio; eps_v-eps_a: the triaxial tests).
  const std::string dir = tsuchi::test::temporary_directory("element_stages_clay_example");
  const auto r = tsuchi::test::run_app(
      "element-test " +
      tsuchi::test::source_path("share/examples/modified_cam_clay/element_tests.yaml") + " --out " +
      dir + "/out");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const Columns lur = read_csv(dir + "/out/isotropic_load_unload_reload.csv");
  ASSERT_EQ(lur.at("p").size(), 301u);
  EXPECT_NEAR(lur.at("p")[100], 1e6, 1e-4);  // 10 digits in the CSV
  EXPECT_NEAR(lur.at("p")[200], 100e3, 1e-5);
  EXPECT_NEAR(lur.at("p")[300], 2e6, 1e-3);
  EXPECT_EQ(lur.at("stage")[300], 3);
  auto slope = [&](std::size_t a, std::size_t b) {
    return (lur.at("void_ratio")[b] - lur.at("void_ratio")[a]) /
           std::log(lur.at("p")[b] / lur.at("p")[a]);
  };
  // reloading in steps of 19 kPa: row 247 at 993 kPa (below p_c = 1 MPa), 253 at 1.107 MPa
  std::printf(
      "clay example: de/d ln p = %.6f loading, %.6f unloading, %.6f reloading below "
      "p_c, %.6f beyond\n",
      slope(0, 100), slope(100, 200), slope(200, 247), slope(253, 300));
  EXPECT_NEAR(slope(0, 100), -0.2, 1e-3 * 0.2);
  EXPECT_NEAR(slope(200, 247), -0.04, 1e-3 * 0.04);
  EXPECT_NEAR(slope(253, 300), -0.2, 1e-3 * 0.2);
  EXPECT_NEAR(slope(100, 200), -0.04, 1e-3 * 0.04);
  if (std::filesystem::exists("/usr/bin/python3")) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/out/element_tests.png")) << r.output;
  }
}

}  // namespace
