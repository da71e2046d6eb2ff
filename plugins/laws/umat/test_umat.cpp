// The `umat` adapter with real Fortran UMATs (tests/umat, built by gfortran), written from the
// Abaqus conventions: elastic and Drucker-Prager UMATs against the native plugins through the
// element tests (round-off for elasticity, 1e-6 relative for plasticity) in 3-D and plane strain
// (NTENS = 4 and NTENS = 6 embedded); an orthotropic UMAT whose three shear moduli differ
// against its analytic stiffness (catches a wrong 12/13/23 order or a missing factor 2);
// PNEWDT sub-stepping; STATEV, CMNAME and NOEL handed over; two UMATs with the same symbol side
// by side; scenarios with UMAT materials equal to the native runs; and every bad input stopping
// with a message naming the material and the library.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>

#include "support.hpp"
#include "tsuchi/element_test.hpp"
#include "tsuchi/law_check.hpp"

namespace {

using namespace tsuchi;

const std::string kUmatDir = TSUCHI_TEST_UMAT_DIR;
std::string umat_library(const std::string& name) {
  return kUmatDir + "/lib" + name + "_umat.so";
}

Registry& registry() {
  static Registry r;
  if (r.all().empty()) r.load_directories(Registry::default_search_path());
  return r;
}

// A law from parameter values, the schema's defaults filled in, as the scenario reader does.
std::unique_ptr<ConstitutiveLaw> make_law(const std::string& type,
                                          const std::map<std::string, ParamValue>& values,
                                          int dimension = 0) {
  const PluginEntry& e = registry().find(PluginKind::law, type, {});
  ParameterSet p;
  p.owner = "sand";
  p.dimension = dimension;
  for (const auto& spec : e.schema.specs())
    if (spec.default_value && !values.count(spec.name)) p.set(spec.name, *spec.default_value, {});
  for (const auto& [k, v] : values) p.set(k, v, {});
  return e.make_law(p);
}

constexpr double kE = 10e6, kNu = 0.3;

std::unique_ptr<ConstitutiveLaw> native_elastic() {
  return make_law("linear_elastic", {{"youngs_modulus", kE}, {"poisson_ratio", kNu}});
}
std::unique_ptr<ConstitutiveLaw> umat_elastic(std::vector<double> props = {kE, kNu},
                                              std::map<std::string, ParamValue> more = {}) {
  more["library"] = umat_library("elastic");
  more["props"] = props;
  return make_law("umat", more);
}
std::unique_ptr<ConstitutiveLaw> native_drucker_prager() {
  return make_law("drucker_prager", {{"youngs_modulus", kE},
                                     {"poisson_ratio", kNu},
                                     {"friction_angle", 33.0},
                                     {"dilatancy_angle", 10.0},
                                     {"cohesion", 2e3},
                                     {"cone", std::string("compression")}});
}
std::unique_ptr<ConstitutiveLaw> umat_drucker_prager(std::map<std::string, ParamValue> more = {}) {
  more["library"] = umat_library("drucker_prager");
  more["props"] = std::vector<double>{kE, kNu, 33.0, 10.0, 2e3};
  more["state_variables"] = 1L;
  return make_law("umat", more);
}

ElementTestSpec triaxial(bool plane_strain) {  // plane strain: sigma_zz free, eps_zz = 0
  ElementTestSpec s;
  s.name = "triaxial";
  s.initial_stress = {-50e3, -50e3, -50e3, 0, 0, 0};
  s.control.stress_controlled[XX] = true;
  s.control.stress_controlled[ZZ] = !plane_strain;
  s.control.total_change[YY] = -0.05;
  s.steps = 100;
  s.plane_strain = plane_strain;
  return s;
}
ElementTestSpec simple_shear() {  // plane-strain simple shear at constant sigma_yy
  ElementTestSpec s;
  s.name = "simple_shear";
  s.initial_stress = {-50e3, -50e3, -50e3, 0, 0, 0};
  s.control.stress_controlled[YY] = true;
  s.control.total_change[XY] = 0.5 * 0.1;
  s.steps = 100;
  s.plane_strain = true;
  return s;
}
ElementTestSpec strain_path(int component, double change, bool plane_strain = false) {
  ElementTestSpec s;
  s.name = "strain";
  s.control.total_change[component] = change;
  s.steps = 4;
  s.plane_strain = plane_strain;
  return s;
}

// Largest stress difference over the path, relative to the largest stress.
double stress_difference(const std::vector<ElementRecord>& a, const std::vector<ElementRecord>& b) {
  EXPECT_EQ(a.size(), b.size());
  double diff = 0.0, scale = 0.0;
  for (std::size_t r = 0; r < std::min(a.size(), b.size()); ++r)
    for (int k = 0; k < kVoigt; ++k) {
      diff = std::max(diff, std::fabs(a[r].stress[k] - b[r].stress[k]));
      scale = std::max(scale, std::fabs(a[r].stress[k]));
    }
  return diff / scale;
}

// The strains of a path one law went through, replayed through another law under strain
// control: the largest stress difference relative to the largest stress.
double replay_difference(const ConstitutiveLaw& law, const std::vector<ElementRecord>& path,
                         bool plane_strain) {
  std::array<double, kVoigt> stress = path[0].stress;
  std::vector<double> state;
  for (const auto& v : law.state_variables()) state.push_back(v.initial_value);
  double diff = 0.0, scale = 0.0;
  for (std::size_t r = 1; r < path.size(); ++r) {
    std::array<double, kVoigt> d;
    for (int k = 0; k < kVoigt; ++k) d[k] = path[r].strain[k] - path[r - 1].strain[k];
    update_point(law, stress, state, d, 1000.0,
                 {plane_strain ? 2 : 3, path[r - 1].strain, static_cast<long>(r - 1)});
    for (int k = 0; k < kVoigt; ++k) {
      diff = std::max(diff, std::fabs(stress[k] - path[r].stress[k]));
      scale = std::max(scale, std::fabs(path[r].stress[k]));
    }
  }
  return diff / scale;
}

TEST(Umat, ElasticMatchesTheNativeLawToRoundOff) {
  auto native = native_elastic();
  auto three_d = umat_elastic();
  auto embedded = umat_elastic({kE, kNu}, {{"ntens", 6L}});
  for (const ElementTestSpec& spec : {triaxial(false), triaxial(true), simple_shear(),
                                      strain_path(YZ, 0.01), strain_path(XZ, 0.01)}) {
    const auto expected = run_element_test(*native, spec);
    const double d = stress_difference(expected, run_element_test(*three_d, spec));
    const double e = stress_difference(expected, run_element_test(*embedded, spec));
    std::printf("%s%s: UMAT - native %.2e (NTENS %d), %.2e (NTENS 6)\n", spec.name.c_str(),
                spec.plane_strain ? " (plane strain)" : "", d, spec.plane_strain ? 4 : 6, e);
    // strain-controlled paths: the same arithmetic, equal to round-off; stress-controlled ones
    // (triaxial) stop their Newton iteration at 1e-10 of the stress level, so the two may
    // differ by that much; the native path's strains replayed through the UMAT under strain
    // control give its stresses to round-off
    const bool stress_controlled = spec.name == "triaxial";
    EXPECT_LT(d, stress_controlled ? 2e-10 : 1e-15);
    EXPECT_LT(e, stress_controlled ? 2e-10 : 1e-15);
    const double replayed = replay_difference(*three_d, expected, spec.plane_strain);
    const double replayed_6 = replay_difference(*embedded, expected, spec.plane_strain);
    std::printf("  the native strains replayed through the UMAT: %.2e, %.2e (NTENS 6)\n", replayed,
                replayed_6);
    EXPECT_LT(replayed, 1e-14);
    EXPECT_LT(replayed_6, 1e-14);
  }
}

TEST(Umat, DruckerPragerMatchesTheNativeLawWithin1e6) {
  auto native = native_drucker_prager();
  auto umat = umat_drucker_prager();
  auto embedded = umat_drucker_prager({{"ntens", 6L}});
  for (const ElementTestSpec& spec : {triaxial(false), triaxial(true), simple_shear()}) {
    const auto expected = run_element_test(*native, spec);
    const auto got = run_element_test(*umat, spec);
    const double d = stress_difference(expected, got);
    const double e = stress_difference(expected, run_element_test(*embedded, spec));
    // the equivalent plastic strain is STATEV(1) and the native law's first state variable
    const double kappa = expected.back().state[0], kappa_umat = got.back().state[0];
    std::printf("%s%s: UMAT - native %.2e, embedded %.2e; eps_p %.6g vs %.6g\n", spec.name.c_str(),
                spec.plane_strain ? " (plane strain)" : "", d, e, kappa_umat, kappa);
    EXPECT_GT(kappa, 0.01);  // the path reaches plastic flow
    EXPECT_LT(d, 1e-6);
    EXPECT_LT(e, 1e-6);
    EXPECT_NEAR(kappa_umat, kappa, 1e-6 * kappa);
  }
}

TEST(Umat, OrthotropicShearModuliAndStiffnessInTheirOwnComponents) {
  const double E1 = 20e6, E2 = 10e6, E3 = 5e6, nu12 = 0.25, nu13 = 0.2, nu23 = 0.3;
  const double G12 = 3e6, G13 = 2e6, G23 = 1e6;
  auto law = make_law(
      "umat", {{"library", umat_library("orthotropic")},
               {"props", std::vector<double>{E1, E2, E3, nu12, nu13, nu23, G12, G13, G23}}});
  Eigen::Matrix3d S;  // compliance of the direct block
  S << 1 / E1, -nu12 / E1, -nu13 / E1, -nu12 / E1, 1 / E2, -nu23 / E2, -nu13 / E1, -nu23 / E2,
      1 / E3;
  const Eigen::Matrix3d C = S.inverse();
  const double strain = 1e-3;
  // tensor shear strain eps_ij = strain: tau_ij = G_ij * 2 eps_ij
  const std::pair<int, double> shears[] = {{XY, G12}, {XZ, G13}, {YZ, G23}};
  for (auto [component, modulus] : shears) {
    const auto r = run_element_test(*law, strain_path(component, strain)).back();
    for (int k = 0; k < kVoigt; ++k)
      EXPECT_NEAR(r.stress[k], k == component ? 2 * modulus * strain : 0.0, 1e-9 * modulus)
          << "component " << k << " under shear " << component;
  }
  for (int a = 0; a < 3; ++a) {
    const auto r = run_element_test(*law, strain_path(a, strain)).back();
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(r.stress[b], C(b, a) * strain, 1e-9 * C(0, 0));
  }
  // A 3-D-only UMAT in plane strain through the embedding: xy shear and in-plane compression
  // (sigma_zz from the out-of-plane constraint)
  auto embedded =
      make_law("umat", {{"library", umat_library("orthotropic")},
                        {"props", std::vector<double>{E1, E2, E3, nu12, nu13, nu23, G12, G13, G23}},
                        {"ntens", 6L}});
  const auto shear = run_element_test(*embedded, strain_path(XY, strain, true)).back();
  EXPECT_NEAR(shear.stress[XY], 2 * G12 * strain, 1e-9 * G12);
  const auto squeeze = run_element_test(*embedded, strain_path(XX, -strain, true)).back();
  for (int b = 0; b < 3; ++b) EXPECT_NEAR(squeeze.stress[b], -C(b, 0) * strain, 1e-9 * C(0, 0));
  // Without the embedding it gets NTENS = 4 and says so with NaN: a clear failure
  auto plain = make_law(
      "umat", {{"library", umat_library("orthotropic")},
               {"props", std::vector<double>{E1, E2, E3, nu12, nu13, nu23, G12, G13, G23}}});
  try {
    run_element_test(*plain, strain_path(XY, strain, true));
    ADD_FAILURE() << "NTENS = 4 for a 3-D-only UMAT must fail";
  } catch (const RunError& e) {
    const std::string what = e.what();
    std::printf("%s\n", what.c_str());
    EXPECT_NE(what.find("orthotropic_umat.so (umat_): returned a non-finite stress"),
              std::string::npos);
  }
}

TEST(Umat, PnewdtSubsteppingGivesTheWholeIncrementAndStopsWhenItCannot) {
  // The UMAT takes strain increments of at most 1e-4 per component and asks for PNEWDT below
  // that; the element test's 5e-4 steps are split, elasticity gives the same stress.
  auto native = native_elastic();
  auto substepped = umat_elastic({kE, kNu, 1e-4});
  const ElementTestSpec spec = triaxial(false);
  const double d =
      stress_difference(run_element_test(*native, spec), run_element_test(*substepped, spec));
  std::printf("sub-stepped elastic UMAT - native: %.2e (Newton tolerance 1e-10)\n", d);
  EXPECT_LT(d, 2e-10);
  EXPECT_LT(stress_difference(run_element_test(*native, simple_shear()),  // the pieces' sum
                              run_element_test(*substepped, simple_shear())),
            1e-13);
  // The UMAT scribbles on STRESS and STATEV before it asks for a smaller piece: restored.
  // STRAN and TIME go on from piece to piece: STATEV(5) = STRAN(2) + DSTRAN(2) and STATEV(4)
  // = TIME(2) + DTIME of the last piece are the whole increment's.
  auto tracked = umat_elastic({kE, kNu, 1e-4}, {{"state_variables", 5L}});
  const auto pieces = run_element_test(*tracked, spec);
  EXPECT_LT(stress_difference(run_element_test(*native, spec), pieces), 2e-10);
  EXPECT_NEAR(pieces.back().state[0], pieces.back().strain[YY], 1e-15);
  EXPECT_NEAR(pieces.back().state[4], pieces.back().strain[YY], 1e-15);
  EXPECT_NEAR(pieces.back().state[3], spec.steps, 1e-9);
  // A PNEWDT the adapter cannot give: it tries pieces down to 1/max_substeps, then stops.
  auto impossible = umat_elastic({kE, kNu, 1e-12}, {{"max_substeps", 8L}});
  try {
    run_element_test(*impossible, spec);
    ADD_FAILURE() << "a PNEWDT the adapter cannot give must fail";
  } catch (const RunError& e) {
    const std::string what = e.what();
    std::printf("%s\n", what.c_str());
    EXPECT_NE(what.find("elastic_umat.so (umat_): asked for PNEWDT"), std::string::npos);
    EXPECT_NE(what.find("for a piece of 0.125 of the increment, the smallest max_substeps 8"),
              std::string::npos);
  }
}

TEST(Umat, StateVariablesNameAndElementNumberReachTheUmat) {
  auto law = umat_elastic({kE, kNu}, {{"state_variables", 6L},
                                      {"cmname", std::string("Dense_sand")},
                                      {"initial_state", std::vector<double>{0.5, 0, 0, 0, 0, 0}}});
  ASSERT_EQ(law->state_variables().size(), 6u);
  EXPECT_EQ(law->state_variables()[0].name, "statev_1");
  const ElementTestSpec spec = triaxial(false);
  const auto records = run_element_test(*law, spec);
  const ElementRecord& last = records.back();
  EXPECT_NEAR(last.state[0], 0.5 + last.strain[YY], 1e-15);  // STATEV kept between increments
  EXPECT_EQ(last.state[1], 10.0);                            // LEN_TRIM(CMNAME): "DENSE_SAND"
  EXPECT_EQ(last.state[2], 1.0);                             // NOEL: the point's number
  EXPECT_EQ(last.state[3], spec.steps);                      // TIME(2) + DTIME, one per step
  EXPECT_NEAR(last.state[4], last.strain[YY], 1e-15);        // STRAN(2) + DSTRAN(2)
  EXPECT_EQ(last.state[5], 80.0);  // LEN(CMNAME) of CHARACTER*(*): the hidden length argument
}

TEST(Umat, TwoUmatsWithTheSameSymbolKeepTheirOwn) {
  // Both libraries define umat_ and a helper test_umat_helper (2 for the elastic one's shear
  // modulus, 3 for the other's bulk modulus); loaded RTLD_LOCAL, each calls its own helper
  // (loaded RTLD_GLOBAL, the second library's calls would reach the first one's).
  auto elastic = umat_elastic();
  auto plastic = umat_drucker_prager();
  const ElementTestSpec spec = triaxial(false);
  const auto e = run_element_test(*elastic, spec).back();
  const auto p = run_element_test(*plastic, spec).back();
  const auto n = run_element_test(*native_drucker_prager(), spec).back();
  EXPECT_NEAR(p.stress[YY], n.stress[YY], 1e-6 * std::fabs(n.stress[YY]));
  EXPECT_LT(e.stress[YY], 2 * p.stress[YY]);  // the elastic one is far stronger
  EXPECT_LT(stress_difference(run_element_test(*native_elastic(), spec),
                              run_element_test(*elastic, spec)),
            2e-10);
}

// What the core hands over in a run, checked by the probe UMAT itself on every call: DSTRAN
// is the symmetric part of (DFGRD1 - DFGRD0) DFGRD0^-1 in Abaqus order with engineering
// shears, and DROT its rotation (Hughes-Winget). Two elastic disks colliding off-centre
// (they shear and spin), plane strain with NTENS 4 and NTENS 6.
TEST(Umat, ProbeSeesStrainIncrementRotationAndDeformationGradientAgree) {
  for (long ntens : {4L, 6L}) {
    YAML::Node s = test::read_yaml("share/scenarios/verification/colliding_disks.yaml");
    YAML::Node m = YAML::Load("{name: elastic, law: umat, density: 1000, state_variables: 3}");
    m["library"] = umat_library("probe");
    m["props"] = std::vector<double>{1000.0, 0.3};
    m["ntens"] = ntens;
    s["materials"][0] = m;
    s["bodies"][1]["circle"]["centre"] = std::vector<double>{0.7, 0.8};
    s["time"]["duration"] = 2.0;
    s.remove("output");
    Registry r;
    auto sim = test::load(s, "verification/colliding_disks.yaml", r);
    test::as<2>(*sim).run(test::quiet_run());
    const auto& P = test::as<2>(*sim).solver.particles;
    double strain = 0.0, rotation = 0.0, spin = 0.0;
    for (Index q = 0; q < P.count; ++q) {
      strain = std::max(strain, P.state[3 * q]);
      rotation = std::max(rotation, P.state[3 * q + 1]);
      spin = std::max(spin, P.state[3 * q + 2]);
    }
    std::printf("NTENS %ld: DSTRAN vs F %.2e, DROT vs W %.2e, largest |W dt| %.2e\n", ntens, strain,
                rotation, spin);
    EXPECT_GT(spin, 1e-5);
    EXPECT_LT(strain, 1e-6);  // relative to |L dt| + 1e-8 (F1 - F0 cancels to 1e-16)
    EXPECT_LT(rotation, 1e-14);
  }
}

// The command users run: `tsuchi element-test` on the same tests with the native law and with
// the UMAT; the CSV files agree within 1e-6 of the stress level.
std::vector<std::vector<double>> read_csv(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    rows.emplace_back();
    while (std::getline(row, cell, ',')) rows.back().push_back(std::stod(cell));
  }
  return rows;
}

TEST(Umat, ElementTestCommandGivesTheNativeCurves) {
  const std::string dir = test::temporary_directory("umat_element_test");
  const std::string tests =
      "tests:\n"
      "  - {name: triaxial, path: triaxial_compression, confining_pressure: 50e3, axial_strain: "
      "0.05, steps: 50}\n"
      "  - {name: biaxial, path: triaxial_compression, confining_pressure: 50e3, axial_strain: "
      "0.05, steps: 50, plane_strain: true}\n"
      "  - {name: shear, path: simple_shear, normal_stress: 50e3, shear_strain: 0.1, steps: 50, "
      "plane_strain: true}\n";
  std::ofstream(dir + "/native.yaml")
      << "tsuchi: 1\nmaterial: {law: drucker_prager, youngs_modulus: 10e6, poisson_ratio: 0.3, "
         "friction_angle: 33, dilatancy_angle: 10, cohesion: 2000, cone: compression}\n"
      << tests;
  std::ofstream(dir + "/umat.yaml")
      << "tsuchi: 1\nmaterial: {name: sand, law: umat, library: " << umat_library("drucker_prager")
      << ", props: [10e6, 0.3, 33, 10, 2000], state_variables: 1}\n"
      << tests;
  for (const char* name : {"native", "umat"}) {
    const auto r = test::run_app("element-test " + dir + "/" + name + ".yaml --out " + dir + "/" +
                                 name + " --no-plot");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  for (const char* name : {"triaxial", "biaxial", "shear"}) {
    const auto a = read_csv(dir + "/native/" + name + ".csv");
    const auto b = read_csv(dir + "/umat/" + name + ".csv");
    ASSERT_EQ(a.size(), b.size());
    double diff = 0.0, scale = 0.0;
    for (std::size_t r = 0; r < a.size(); ++r)
      for (int col = 7; col < 13; ++col) {  // the six stresses
        diff = std::max(diff, std::fabs(a[r][col] - b[r][col]));
        scale = std::max(scale, std::fabs(a[r][col]));
      }
    std::printf("tsuchi element-test %s: UMAT - native %.2e of %.0f Pa\n", name, diff / scale,
                scale);
    EXPECT_LT(diff / scale, 1e-6);
  }
}

// A UMAT that fails in `tsuchi element-test`: the message names the test, the material, the
// library and the increment; the exit code is the app's for a failed run (3).
// `tsuchi element-test` of a triaxial test of material `material` (a YAML flow map's inside).
test::AppResult triaxial_through_the_app(const std::string& name, const std::string& material) {
  const std::string dir = test::temporary_directory("umat_" + name);
  std::ofstream(dir + "/" + name + ".yaml")
      << "tsuchi: 1\nmaterial: {name: sand, law: umat, " << material << "}\n"
      << "tests:\n  - {name: triaxial, path: triaxial_compression, confining_pressure: 50e3, "
         "axial_strain: 0.05, steps: 50}\n";
  const auto r =
      test::run_app("element-test " + dir + "/" + name + ".yaml --out " + dir + "/out --no-plot");
  std::printf("exit %d: %s", r.exit_code, r.output.c_str());
  return r;
}

TEST(Umat, ElementTestFailureNamesMaterialLibraryAndIncrement) {
  const auto r =
      triaxial_through_the_app("element_test_failure", "library: " + umat_library("elastic") +
                                                           ", props: [10e6, 0.3, 0, 1e-3]");
  EXPECT_EQ(r.exit_code, 3);
  for (const char* part : {"element test 'triaxial' of material 'sand'", "at increment ",
                           "elastic_umat.so (umat_): returned a non-finite"})
    EXPECT_NE(r.output.find(part), std::string::npos) << part;
}

// NPROPS = 0 or NSTATV = 0 (props or state_variables left out): the UMAT gets arrays of one
// NaN, never a null pointer, so a UMAT that reads PROPS(1) anyway computes NaN and is named
// for it; one that needs no state runs. (Null arrays crashed check, run and element-test.)
TEST(Umat, LeftOutPropsAndStateVariablesArriveAsNaNNotNull) {
  try {  // the adapter's own zero-increment call asks DDSDDE of a UMAT that reads props(1..5)
    make_law("umat", {{"library", umat_library("drucker_prager")}});
    ADD_FAILURE() << "a Drucker-Prager UMAT without props has no stiffness";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gives no stiffness"), std::string::npos) << e.what();
  }
  const auto r = triaxial_through_the_app(
      "no_props", "wave_modulus: 13.5e6, library: " + umat_library("drucker_prager"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("returned a non-finite stress"), std::string::npos);
  // without state variables (NSTATV = 0) a UMAT that guards STATEV gives the native curve
  auto stateless = make_law("umat", {{"library", umat_library("drucker_prager")},
                                     {"props", std::vector<double>{kE, kNu, 33.0, 10.0, 2e3}}});
  EXPECT_TRUE(stateless->state_variables().empty());
  const auto expected = run_element_test(*native_drucker_prager(), triaxial(false));
  EXPECT_LT(stress_difference(expected, run_element_test(*stateless, triaxial(false))), 1e-6);
}

// The law test kit passes both test UMATs, in 3-D and plane strain (NTENS 6 and 4).
TEST(Umat, UmatsPassTheLawTestKit) {
  for (int dimension : {3, 2})
    for (auto* law : {umat_elastic().release(), umat_drucker_prager().release()}) {
      const std::unique_ptr<ConstitutiveLaw> owned(law);
      LawCheckOptions options;
      options.dimension = dimension;
      for (const LawCheckResult& r : check_law(*owned, options))
        EXPECT_TRUE(r.passed) << dimension << "-D: " << r.check << ": " << r.detail;
    }
}

// --- scenarios -------------------------------------------------------------------------------

std::string column(int dimension, const std::string& material) {
  std::ostringstream s;
  const bool d3 = dimension == 3;
  s << "tsuchi: 1\ndimension: " << dimension << "\n"
    << "grid: {origin: [0, 0" << (d3 ? ", 0" : "") << "], extent: [0.2, 1.2" << (d3 ? ", 0.2" : "")
    << "], cell_size: 0.1}\n"
    << "shape_function: gimp\n"
    << "materials:\n  - " << material << "\n"
    << "bodies: [{material: soil, box: {min: [0, 0" << (d3 ? ", 0" : "") << "], max: [0.2, 1"
    << (d3 ? ", 0.2" : "") << "]}}]\n"
    << "conditions:\n"
    << "  - {type: velocity, face: y_min, velocity_y: 0}\n"
    << "  - {type: velocity, face: x_min, velocity_x: 0}\n"
    << "  - {type: velocity, face: x_max, velocity_x: 0}\n"
    << (d3 ? "  - {type: velocity, face: z_min, velocity_z: 0}\n"
             "  - {type: velocity, face: z_max, velocity_z: 0}\n"
           : "")
    << "  - {type: gravity, acceleration: [0, -9.81" << (d3 ? ", 0" : "") << "]}\n"
    << "time: {duration: 0.1, courant: 0.5}\n";
  return s.str();
}

struct FinalState {
  std::vector<double> stress, state;
};

template <int Dim>
FinalState final_state(const std::string& material) {
  Registry r;
  auto sim =
      load_scenario_text(column(Dim, material), test::source_path("tests/umat/column.yaml"), r);
  test::as<Dim>(*sim).run(test::quiet_run());
  const auto& particles = test::as<Dim>(*sim).solver.particles;
  return {particles.stress, particles.state};
}

// Stresses equal within `tolerance` of the largest; returns the largest state variable.
template <int Dim>
double scenario_matches(const std::string& native, const std::string& umat, double tolerance) {
  const auto a = final_state<Dim>(native), b = final_state<Dim>(umat);
  EXPECT_EQ(a.stress.size(), b.stress.size());
  double diff = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < std::min(a.stress.size(), b.stress.size()); ++k) {
    diff = std::max(diff, std::fabs(a.stress[k] - b.stress[k]));
    scale = std::max(scale, std::fabs(a.stress[k]));
  }
  std::printf("%d-D column: stresses of the UMAT run - native %.2e of the largest (%.0f Pa)\n", Dim,
              diff / scale, scale);
  EXPECT_GT(scale, 1e3);
  EXPECT_LT(diff / scale, tolerance);
  return b.state.empty() ? 0.0 : *std::max_element(b.state.begin(), b.state.end());
}

const std::string kNativeDp =
    "{name: soil, law: drucker_prager, density: 2000, youngs_modulus: 1e6, poisson_ratio: 0.3, "
    "friction_angle: 20, dilatancy_angle: 0, cohesion: 1000, cone: compression}";
std::string umat_dp() {
  return "{name: soil, law: umat, density: 2000, library: " + umat_library("drucker_prager") +
         ", props: [1e6, 0.3, 20, 0, 1000], state_variables: 1}";
}

TEST(Umat, ScenarioWithUmatMaterialsEqualsTheNativeRun) {
  // A column settling under its own weight, soft enough to yield at the base, in plane strain
  // (NTENS 4) and 3-D: the same stresses as the native laws.
  EXPECT_GT(scenario_matches<2>(kNativeDp, umat_dp(), 1e-6), 1e-4);  // it yields (STATEV(1))
  EXPECT_GT(scenario_matches<3>(kNativeDp, umat_dp(), 1e-6), 1e-4);
  scenario_matches<2>(
      "{name: soil, law: linear_elastic, density: 2000, youngs_modulus: 1e6, poisson_ratio: 0.3}",
      "{name: soil, law: umat, density: 2000, library: " + umat_library("elastic") +
          ", props: [1e6, 0.3], thread_safe: true}",
      1e-12);
  // NOEL is the particle's number (index + 1): STATEV(3) of the elastic UMAT
  const auto end =
      final_state<2>("{name: soil, law: umat, density: 2000, library: " + umat_library("elastic") +
                     ", props: [1e6, 0.3], state_variables: 3}");
  for (std::size_t q = 0; q < end.state.size() / 3; ++q)
    EXPECT_EQ(end.state[3 * q + 2], static_cast<double>(q + 1));
}

// --- bad input -------------------------------------------------------------------------------

test::AppResult check_material(const std::string& name, const std::string& material,
                               const std::string& command = "check") {
  const std::string dir = test::temporary_directory("umat_" + name);
  const std::string file = dir + "/column.yaml";
  std::ofstream(file) << column(2, material);
  return test::run_app(command + " " + file + (command == "run" ? " --out " + dir + "/out" : ""));
}

// Issue 17: `tsuchi check` called the UMAT (its stiffness probe), so `library: libc.so.6,
// symbol: abort` ended check with SIGABRT. check now reads the library as a file: the symbol
// must be exported, nothing is called, and the step estimate waits for the run (or
// wave_modulus). A missing symbol is still found.
TEST(Umat, CheckReadsTheLibraryAndCallsNothing) {
  const auto aborting = check_material("check_abort",
                                       "{name: soil, law: umat, density: 2000, library: libc.so.6, "
                                       "symbol: abort}");
  EXPECT_EQ(aborting.exit_code, 0) << aborting.output;
  EXPECT_NE(aborting.output.find("# steps: not estimated here: the wave speed of material 'soil' "
                                 "is known at the run"),
            std::string::npos)
      << aborting.output;
  const auto missing = check_material(
      "check_no_symbol",
      "{name: soil, law: umat, density: 2000, library: libc.so.6, symbol: no_such_umat}");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("the library has no symbol 'no_such_umat'"), std::string::npos)
      << missing.output;
  const auto given =
      check_material("check_wave_modulus",
                     "{name: soil, law: umat, density: 2000, library: " + umat_library("elastic") +
                         ", props: [1e6, 0.3], wave_modulus: "
                         "1.35e6}");
  EXPECT_EQ(given.exit_code, 0) << given.output;
  EXPECT_NE(given.output.find("# about "), std::string::npos) << given.output;  // the estimate
}

TEST(Umat, BadInputStopsWithTheMaterialAndTheLibrary) {
  const std::string lib = umat_library("elastic");
  struct Case {
    std::string name, material, expected;
  };
  const Case cases[] = {
      {"missing_library", "{name: soil, law: umat, density: 2000, library: no_such_umat.so}",
       "parameter 'library' of material 'soil' (UMAT no_such_umat.so): the library cannot be "
       "loaded"},
      {"missing_symbol",
       "{name: soil, law: umat, density: 2000, library: " + lib + ", symbol: umat_missing}",
       "of material 'soil' (UMAT " + lib + "): the library has no symbol 'umat_missing'"},
      {"wrong_ntens",
       "{name: soil, law: umat, density: 2000, library: " + lib + ", props: [1e6, 0.3], ntens: 5}",
       "parameter 'ntens' of material 'soil' (UMAT " + lib + "): must be 4 (plane strain"},
  };
  for (const Case& c : cases) {
    // a bare library name is the dynamic loader's to find: `run` looks for it, `check` does not
    const auto r =
        check_material(c.name, c.material, c.name == "missing_library" ? "run" : "check");
    std::printf("%s: exit %d: %s", c.name.c_str(), r.exit_code, r.output.c_str());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find(c.expected), std::string::npos);
    EXPECT_NE(r.output.find("column.yaml:6:"), std::string::npos);  // the material's line
  }
  // ntens 4 in 3-D
  const std::string dir = test::temporary_directory("umat_ntens_3d");
  std::ofstream(dir + "/column.yaml")
      << column(3, "{name: soil, law: umat, density: 2000, library: " + lib +
                       ", props: [1e6, 0.3], ntens: 4}");
  const auto r = test::run_app("check " + dir + "/column.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("4 is plane strain; a 3-D scenario needs 6"), std::string::npos)
      << r.output;
}

TEST(Umat, RunTimeFailureNamesMaterialLibraryParticleAndStep) {
  struct Case {
    std::string name, props, expected;
  };
  const Case cases[] = {
      // the elastic UMAT breaks (NaN) once |eps_yy| exceeds 1e-3; the column compresses further
      {"nan", "[1e6, 0.3, 0, 1e-3]", "elastic_umat.so (umat_): returned a non-finite"},
      // a PNEWDT the adapter cannot give: increments of 1e-12 at most, 16 pieces at the smallest
      {"pnewdt", "[1e6, 0.3, 1e-12], max_substeps: 16",
       "elastic_umat.so (umat_): asked for PNEWDT"},
  };
  for (const Case& c : cases) {
    const auto r = check_material(c.name,
                                  "{name: soil, law: umat, density: 2000, library: " +
                                      umat_library("elastic") + ", props: " + c.props + "}",
                                  "run");
    std::printf("exit %d: %s", r.exit_code, r.output.c_str());
    EXPECT_EQ(r.exit_code, 3);
    for (const std::string& part : {std::string("material 'soil'"), c.expected,
                                    std::string("at particle "), std::string("at step ")})
      EXPECT_NE(r.output.find(part), std::string::npos) << part;
  }
}

}  // namespace

// Restart: a UMAT that may keep SAVE or COMMON state cannot be checkpointed, so a run that
// asks for checkpoints is refused, naming the way out; declared thread_safe, it runs, and a
// run stopped and restarted ends where the whole run does.
TEST(Umat, CheckpointsAreRefusedForAUmatThatMayKeepItsOwnState) {
  const std::string law =
      "{name: soil, law: umat, density: 2000, library: " + umat_library("elastic") +
      ", props: [1e6, 0.3]";
  const std::string dir = test::temporary_directory("umat_restart");
  const std::string file = dir + "/column.yaml";
  std::ofstream(file) << column(2, law + "}") << "output: {checkpoint_interval: 0.01}\n";
  const test::AppResult refused = test::run_app("run " + file + " --out " + dir + "/a --quiet");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("thread_safe: true"), std::string::npos) << refused.output;
  std::ofstream(file) << column(2, law + ", thread_safe: true}")
                      << "output: {checkpoint_interval: 0.01}\n";
  const test::AppResult stopped =
      test::run_app("run " + file + " --out " + dir + "/b --quiet --stop-after-step 20");
  EXPECT_EQ(stopped.exit_code, 4) << stopped.output;
  const test::AppResult rest = test::run_app("run " + file + " --restart " + dir + "/b --quiet");
  EXPECT_EQ(rest.exit_code, 0) << rest.output;
  const test::AppResult whole = test::run_app("run " + file + " --out " + dir + "/c --quiet");
  EXPECT_EQ(whole.exit_code, 0) << whole.output;
  std::ifstream b(dir + "/b/series.csv"), c(dir + "/c/series.csv");
  const std::string sb((std::istreambuf_iterator<char>(b)), {}),
      sc((std::istreambuf_iterator<char>(c)), {});
  EXPECT_FALSE(sb.empty());
  EXPECT_EQ(sb, sc);
}
