// The `modified_cam_clay` plugin, loaded from its .so: the e-ln p lines (lambda, kappa), the
// critical state of drained and undrained triaxial compression from normal consolidation, the
// yield point of a heavily overconsolidated sample, low and tensile pressures, the initial
// state and its refusal, a zero increment, objectivity, bad parameters, and a geostatic layer
// in an MPM run that stays elastic only if set_initial_state set its preconsolidation.
#include <gtest/gtest.h>

#include <cmath>

#include "support.hpp"
#include "tsuchi/element_test.hpp"
#include "tsuchi/stress.hpp"

namespace {

using namespace tsuchi;

constexpr double kLambda = 0.2, kKappa = 0.04, kM = 1.2, kNu = 0.3, kN = 2.8;
enum { kPc = 0, kVoid = 1, kPlasticVolume = 2, kPlasticShear = 3 };

std::unique_ptr<ConstitutiveLaw> make(std::map<std::string, ParamValue> extra = {}) {
  static Registry registry;
  if (registry.all().empty()) registry.load_directories(Registry::default_search_path());
  const PluginEntry& e = registry.find(PluginKind::law, "modified_cam_clay", {});
  std::map<std::string, ParamValue> values{{"lambda", kLambda},    {"kappa", kKappa}, {"M", kM},
                                           {"poisson_ratio", kNu}, {"N", kN},         {"OCR", 1.0},
                                           {"p_min", 1000.0}};
  for (auto& [k, v] : extra) {
    if (k == "friction_angle_cs") values.erase("M");
    if (k == "e0") values.erase("N");
    if (k == "preconsolidation_pressure") values.erase("OCR");
    values[k] = v;
  }
  ParameterSet p;
  for (auto& [k, v] : values) p.set(k, v, {});
  return e.make_law(p);
}

double pressure(const std::array<double, 6>& s) {
  return -mean_stress(s.data());
}
double deviator(const std::array<double, 6>& s) {
  return std::sqrt(3.0 * second_invariant(s.data()));
}

// One material point driven by strain increments.
struct Point {
  explicit Point(std::unique_ptr<ConstitutiveLaw> made) : law(std::move(made)) {}
  std::unique_ptr<ConstitutiveLaw> law;
  std::array<double, 6> stress{};
  std::vector<double> state;
  double wave_modulus = 0.0;

  // Sets the state from `start` (set_initial_state); false if refused, with why.
  bool start(const std::array<double, 6>& start_stress, std::string* why = nullptr) {
    stress = start_stress;
    state.clear();
    for (const auto& v : law->state_variables()) state.push_back(v.initial_value);
    const double position[3] = {}, density = 1800.0;
    InitialStateBatch b;
    b.count = 1;
    b.stress = stress.data();
    b.position = position;
    b.density = &density;
    b.state = state.data();
    law->set_initial_state(b);
    if (why) *why = b.refusal;
    return b.refused < 0;
  }
  void strain(const std::array<double, 6>& d, int steps = 1) {
    std::array<double, 6> part;
    for (int k = 0; k < 6; ++k) part[k] = d[k] / steps;
    const double spin[3] = {};
    for (int n = 0; n < steps; ++n) {
      MaterialPointBatch b;
      b.count = 1;
      b.stress = stress.data();
      b.strain_increment = part.data();
      b.rotation_increment = spin;
      b.state = state.data();
      b.dt = 1e-3;
      law->update(b);
      ASSERT_EQ(b.failed, -1) << b.failure;
      wave_modulus = b.max_wave_modulus;
    }
  }
};

std::array<double, 6> isotropic(double p) {
  return {-p, -p, -p, 0, 0, 0};
}

// lambda on the NCL and kappa on a swelling line: -de / d ln p, from a strain-controlled
// isotropic compression of a normally consolidated point and its unloading, in many steps and
// in one.
TEST(ModifiedCamClay, IsotropicLinesHaveSlopesLambdaAndKappa) {
  for (int steps : {200, 1}) {
    Point pt{make()};
    ASSERT_TRUE(pt.start(isotropic(100e3)));
    const double e0 = pt.state[kVoid], p0 = pressure(pt.stress);
    pt.strain({-0.05, -0.05, -0.05, 0, 0, 0}, steps);  // eps_v = 15 %
    const double e1 = pt.state[kVoid], p1 = pressure(pt.stress);
    EXPECT_NEAR(pt.state[kPc], p1, 1e-9 * p1);      // still on the NCL
    pt.strain({0.01, 0.01, 0.01, 0, 0, 0}, steps);  // unloading by 3 %
    const double e2 = pt.state[kVoid], p2 = pressure(pt.stress);
    const double lambda = -(e1 - e0) / std::log(p1 / p0);
    const double kappa = -(e2 - e1) / std::log(p2 / p1);
    std::printf(
        "%d steps: p %.1f -> %.1f -> %.1f kPa, e %.5f -> %.5f -> %.5f: lambda %.6f (%.2e "
        "rel.), kappa %.6f (%.2e rel.)\n",
        steps, p0 / 1e3, p1 / 1e3, p2 / 1e3, e0, e1, e2, lambda, lambda / kLambda - 1, kappa,
        kappa / kKappa - 1);
    EXPECT_NEAR(lambda, kLambda, 0.005 * kLambda);
    EXPECT_NEAR(kappa, kKappa, 0.005 * kKappa);
    EXPECT_NEAR(pt.state[kPc], p1, 1e-9 * p1);  // unloading is elastic
    EXPECT_GT(p1, 3.0 * p0);
    EXPECT_LT(p2, 0.6 * p1);
  }
}

ElementTestSpec triaxial(double p0, double axial, int steps) {
  ElementTestSpec spec;
  spec.name = "triaxial";
  spec.initial_stress = isotropic(p0);
  spec.control.stress_controlled[XX] = spec.control.stress_controlled[ZZ] = true;
  spec.control.total_change[YY] = -axial;
  spec.steps = steps;
  return spec;
}

// Drained triaxial compression from NC at constant sigma_3: the critical state q = M p on the
// stress path p = p0 + q / 3, so p = 3 p0 / (3 - M). Approached asymptotically: q/p is 3 %
// short of M at 40 % axial strain, 0.7 % at 60 %; the test goes to 100 %.
TEST(ModifiedCamClay, DrainedTriaxialEndsAtTheCriticalState) {
  const double p0 = 100e3;
  const auto law = make();
  const auto records = run_element_test(*law, triaxial(p0, 1.0, 1000));
  const auto& end = records.back().stress;
  const double p = pressure(end), q = deviator(end), p_cs = 3.0 * p0 / (3.0 - kM);
  std::printf("drained: q/p = %.5f (M = %.3f, %.3f %%), p = %.2f kPa (theory %.2f, %.3f %%)\n",
              q / p, kM, 100 * (q / p / kM - 1), p / 1e3, p_cs / 1e3, 100 * (p / p_cs - 1));
  EXPECT_NEAR(q / p, kM, 0.01 * kM);
  EXPECT_NEAR(p, p_cs, 0.01 * p_cs);
  EXPECT_NEAR(end[XX], -p0, 1e-6 * p0);  // sigma_3 held
}

// Undrained triaxial compression from NC, strain-controlled at constant volume:
// d_eps = (d/2, -d, d/2). With v constant, kappa ln(p / p0) + (lambda - kappa) ln(p_c / p_c0)
// = 0 and at the critical state p_c = 2 p: p / p0 = 2^(-Lambda), Lambda = 1 - kappa / lambda.
TEST(ModifiedCamClay, UndrainedTriaxialEndsAtTheCriticalState) {
  const double p0 = 100e3;
  Point pt{make()};
  ASSERT_TRUE(pt.start(isotropic(p0)));
  const double e0 = pt.state[kVoid];
  pt.strain({0.15, -0.3, 0.15, 0, 0, 0}, 600);
  const double p = pressure(pt.stress), q = deviator(pt.stress);
  const double expected = std::pow(2.0, -(kLambda - kKappa) / kLambda);
  std::printf("undrained: p/p0 = %.5f (theory %.5f, %.3f %%), q/p = %.5f (%.3f %%)\n", p / p0,
              expected, 100 * (p / p0 / expected - 1), q / p, 100 * (q / p / kM - 1));
  EXPECT_NEAR(p / p0, expected, 0.01 * expected);
  EXPECT_NEAR(q / p, kM, 0.01 * kM);
  EXPECT_NEAR(pt.state[kVoid], e0, 1e-12);  // no volume change
}

// OCR = 10 (p_c = 1 MPa from p0 = 100 kPa): elastic along p = p0 + q/3 until the ellipse,
// 9 (p - p0)^2 = M^2 p (p_c - p); the first plastic step is there.
TEST(ModifiedCamClay, HeavilyOverconsolidatedYieldsOnTheEllipse) {
  const double p0 = 100e3, pc = 1e6;
  const auto law = make({{"OCR", 10.0}});
  const auto records = run_element_test(*law, triaxial(p0, 0.15, 3000));
  // 9 (p - p0)^2 = M^2 p (pc - p): (9 + M^2) p^2 - (18 p0 + M^2 pc) p + 9 p0^2 = 0; the upper
  // root (the lower one, below p0, is on the extension side q < 0)
  const double a = 9 + kM * kM, b = -(18 * p0 + kM * kM * pc), c = 9 * p0 * p0;
  const double p_y = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
  const double ratio = 3 * (p_y - p0) / p_y;
  std::size_t first = 0;
  for (std::size_t n = 0; n < records.size() && first == 0; ++n)
    if (records[n].state[kPlasticShear] > 0.0) first = n;
  ASSERT_GT(first, 1u);
  EXPECT_EQ(records[first - 1].state[kPlasticVolume], 0.0);
  const auto& s = records[first].stress;
  const double measured = deviator(s) / pressure(s);
  std::printf(
      "OCR 10: yields at q/p = %.5f (theory %.5f, %.3f %%), p = %.2f kPa (theory %.2f); "
      "then softens to q/p = %.4f, dilating (eps_v^p = %.3g)\n",
      measured, ratio, 100 * (measured / ratio - 1), pressure(s) / 1e3, p_y / 1e3,
      deviator(records.back().stress) / pressure(records.back().stress),
      records.back().state[kPlasticVolume]);
  EXPECT_NEAR(measured, ratio, 0.01 * ratio);
  EXPECT_LT(records.back().state[kPlasticVolume], 0.0);  // dry side: dilation
  EXPECT_LT(records.back().state[kPc], pc);              // and softening
}

// As p -> 0: a point unloaded isotropically to zero and far into extension, with and without
// shear, in small steps and in one, stays finite: below p_min the bulk modulus is v p_min /
// kappa, a tensile trial returns to the ellipse (the apex p = q = 0 when stretched), p_c
// softens but not below p_min, and the wave modulus stays positive.
TEST(ModifiedCamClay, LowAndTensilePressuresStayFinite) {
  for (int steps : {1000, 1}) {
    for (double shear : {0.0, 0.02}) {
      Point pt{make()};
      ASSERT_TRUE(pt.start(isotropic(100e3)));
      pt.strain({0.1, 0.1, 0.1, 0, 0, shear}, steps);
      for (double s : pt.stress) EXPECT_TRUE(std::isfinite(s));
      for (double v : pt.state) EXPECT_TRUE(std::isfinite(v));
      const double p = pressure(pt.stress), q = deviator(pt.stress);
      std::printf(
          "stretched by 30 %% (%d steps, shear %.2f): p = %.3g Pa, q = %.3g Pa, p_c = "
          "%.6g Pa, eps_v^p = %.4f, e = %.4f, K + 4G/3 = %.4g Pa\n",
          steps, shear, p, q, pt.state[kPc], pt.state[kPlasticVolume], pt.state[kVoid],
          pt.wave_modulus);
      const double pc = pt.state[kPc];
      EXPECT_GE(p, -1e-9 * pc);                                             // no tension
      EXPECT_NEAR(q * q / (kM * kM) + p * (p - pc), 0.0, 1e-10 * pc * pc);  // on the ellipse
      if (shear == 0.0) {                                                   // at its apex
        EXPECT_NEAR(p, 0.0, 1e-9 * pc);
        EXPECT_EQ(q, 0.0);
      }
      EXPECT_GE(pt.state[kPc], 1000.0);  // p_c >= p_min
      EXPECT_LT(pt.state[kPlasticVolume], 0.0);
      EXPECT_GT(pt.wave_modulus, 0.0);
      // and recompressed from there
      pt.strain({-0.12, -0.12, -0.12, 0, 0, 0}, steps);
      EXPECT_GT(pressure(pt.stress), 1000.0);
      for (double s : pt.stress) EXPECT_TRUE(std::isfinite(s));
    }
  }
  // unloaded through zero in small steps: p falls to p_min (exponentially), to 0 (linearly)
  // and stays there, never tensile
  Point pt{make()};
  ASSERT_TRUE(pt.start(isotropic(100e3)));
  double previous = 100e3;
  bool reached_zero = false;
  for (int n = 0; n < 400; ++n) {
    pt.strain({2.5e-4, 2.5e-4, 2.5e-4, 0, 0, 0});
    const double p = pressure(pt.stress);
    ASSERT_GE(p, -1e-6) << n;
    ASSERT_LE(p, previous + 1e-6) << n;
    previous = p;
    reached_zero = reached_zero || p < 1e-6;
  }
  EXPECT_TRUE(reached_zero);
  // a point starting at zero stress (a free surface) is admissible and loads from there
  Point z{make()};
  ASSERT_TRUE(z.start(isotropic(0.0)));
  EXPECT_EQ(z.state[kPc], 1000.0);
  z.strain({0, 0, 0, 0, 0, 0});
  EXPECT_GT(z.wave_modulus, 0.0);
  z.strain({-0.01, -0.01, -0.01, 0, 0, 0.005}, 10);
  EXPECT_GT(pressure(z.stress), 1000.0);
}

TEST(ModifiedCamClay, TheInitialStateComesFromTheStress) {
  // K0 = 0.5 at sigma_v = 150 kPa: p = 100 kPa, q = 75 kPa; OCR 1.5 on the ellipse
  const std::array<double, 6> k0 = {-75e3, -150e3, -75e3, 0, 0, 0};
  const double p = 100e3, q = 75e3, p_y = p + q * q / (kM * kM * p);
  Point a{make({{"OCR", 1.5}})};
  ASSERT_TRUE(a.start(k0));
  EXPECT_NEAR(a.state[kPc], 1.5 * p_y, 1e-9 * p_y);
  const double e = kN - kLambda * std::log(1.5 * p_y / 1e3) + kKappa * std::log(1.5 * p_y / p) - 1;
  EXPECT_NEAR(a.state[kVoid], e, 1e-12);
  EXPECT_EQ(a.state[kPlasticVolume], 0.0);
  // OCR 1: on the ellipse, a point that starts there yields at once
  Point b{make({{"e0", 0.9}})};
  ASSERT_TRUE(b.start(k0));
  EXPECT_NEAR(b.state[kPc], p_y, 1e-9 * p_y);
  EXPECT_EQ(b.state[kVoid], 0.9);
  // a given p_c: refused outside it, naming p, q and p_c
  Point c{make({{"preconsolidation_pressure", 120e3}})};
  std::string why;
  EXPECT_FALSE(c.start(k0, &why));
  std::printf("refused: %s\n", why.c_str());
  EXPECT_NE(why.find("p = 100000 Pa, q = 75000 Pa lies outside the yield surface of p_c = "
                     "120000 Pa"),
            std::string::npos)
      << why;
  EXPECT_TRUE(c.start(isotropic(110e3)));
  EXPECT_EQ(c.state[kPc], 120e3);
  // tension lies outside every ellipse
  Point t{make()};
  EXPECT_FALSE(t.start(isotropic(-1e3), &why));
  // the law's K0: Jaky with sin(phi_cs) = 3 M / (6 + M)
  EXPECT_NEAR(make()->at_rest_earth_pressure(), 0.5, 1e-12);
  // M from the friction angle: 30 degrees -> 1.2
  Point f{make({{"friction_angle_cs", 30.0}})};
  ASSERT_TRUE(f.start(k0));
  EXPECT_NEAR(f.state[kPc], p_y, 1e-9 * p_y);
  // an element test refuses the start too
  auto spec = triaxial(200e3, 0.01, 10);
  EXPECT_THROW(run_element_test(*make({{"preconsolidation_pressure", 120e3}}), spec), RunError);
}

TEST(ModifiedCamClay, AZeroIncrementChangesNothing) {
  Point pt{make()};
  ASSERT_TRUE(pt.start({-80e3, -120e3, -90e3, 5e3, -3e3, 8e3}));
  pt.strain({1e-3, -4e-3, 5e-4, 1e-4, 0, 2e-3}, 20);  // plastic: on the surface now
  ASSERT_GT(pt.state[kPlasticShear], 0.0);
  const auto stress = pt.stress;
  const auto state = pt.state;
  pt.strain({0, 0, 0, 0, 0, 0});
  for (int k = 0; k < 6; ++k) EXPECT_EQ(pt.stress[k], stress[k]) << k;
  for (std::size_t k = 0; k < state.size(); ++k) EXPECT_EQ(pt.state[k], state[k]) << k;
  Point inside{make({{"OCR", 2.0}})};
  ASSERT_TRUE(inside.start({-80e3, -120e3, -90e3, 5e3, -3e3, 8e3}));
  const auto s0 = inside.stress;
  const auto st0 = inside.state;
  inside.strain({0, 0, 0, 0, 0, 0});
  for (int k = 0; k < 6; ++k) EXPECT_EQ(inside.stress[k], s0[k]) << k;
  for (std::size_t k = 0; k < st0.size(); ++k) EXPECT_EQ(inside.state[k], st0[k]) << k;
}

using Matrix = std::array<std::array<double, 3>, 3>;
Matrix tensor(const std::array<double, 6>& v) {
  return {{{v[XX], v[XY], v[XZ]}, {v[XY], v[YY], v[YZ]}, {v[XZ], v[YZ], v[ZZ]}}};
}
std::array<double, 6> voigt(const Matrix& m) {
  return {m[0][0], m[1][1], m[2][2], m[1][2], m[0][2], m[0][1]};
}
std::array<double, 6> rotate(const Matrix& R, const std::array<double, 6>& v) {
  const Matrix a = tensor(v);
  Matrix r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) r[i][j] += R[i][k] * a[k][l] * R[j][l];
  return voigt(r);
}

// Rotating the start and the increment rotates the result: R sigma R^T to 1e-10.
TEST(ModifiedCamClay, TheResponseIsObjective) {
  // R from the axis (1, 2, 3) / |.| and the angle 0.7 (Rodrigues)
  const double n0 = 1 / std::sqrt(14.0), n[3] = {n0, 2 * n0, 3 * n0}, t = 0.7;
  Matrix R{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      R[i][j] = (i == j ? std::cos(t) : 0.0) + (1 - std::cos(t)) * n[i] * n[j];
      const int k = 3 - i - j;
      if (i != j) R[i][j] += ((j - i + 3) % 3 == 1 ? -1.0 : 1.0) * std::sin(t) * n[k];
    }
  const std::array<double, 6> s0 = {-80e3, -120e3, -90e3, 5e3, -3e3, 8e3};
  for (const std::array<double, 6>& d :
       {std::array<double, 6>{1e-3, -4e-3, 5e-4, 1e-4, 0, 2e-3},  // plastic, wet
        std::array<double, 6>{-2e-2, -1e-2, 0, 3e-3, 1e-2, 0},    // large
        std::array<double, 6>{1e-4, 2e-4, -1e-4, 0, 1e-4, 0}}) {  // elastic
    Point a{make({{"OCR", 1.2}})}, b{make({{"OCR", 1.2}})};
    ASSERT_TRUE(a.start(s0));
    ASSERT_TRUE(b.start(rotate(R, s0)));
    a.strain(d);
    b.strain(rotate(R, d));
    const auto expected = rotate(R, a.stress);
    double scale = 0.0;
    for (double s : expected) scale = std::max(scale, std::fabs(s));
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(b.stress[k], expected[k], 1e-10 * scale) << k;
    for (std::size_t k = 0; k < a.state.size(); ++k)
      EXPECT_NEAR(b.state[k], a.state[k], 1e-10 * std::max(1.0, std::fabs(a.state[k]))) << k;
  }
}

// Large increments (up to 20 % shear or 60 % volume in one step) converge and land on the
// surface, or stay elastic inside it.
TEST(ModifiedCamClay, LargeIncrementsReturnToTheSurface) {
  for (double ocr : {1.0, 3.0, 20.0}) {
    for (const std::array<double, 6>& d : {std::array<double, 6>{0.05, -0.1, 0.05, 0, 0, 0},
                                           std::array<double, 6>{0, 0, 0, 0, 0, 0.2},
                                           std::array<double, 6>{-0.2, -0.3, -0.1, 0.05, 0, 0}}) {
      Point pt{make({{"OCR", ocr}})};
      ASSERT_TRUE(pt.start(isotropic(100e3)));
      pt.strain(d);
      const double p = pressure(pt.stress), q = deviator(pt.stress), pc = pt.state[kPc];
      const double f = q * q / (kM * kM) + p * (p - pc);
      EXPECT_LE(f, 1e-10 * pc * pc);  // inside or on the ellipse
      if (pt.state[kPlasticShear] > 0.0 || pt.state[kPlasticVolume] != 0.0)
        EXPECT_NEAR(f, 0.0, 1e-10 * pc * pc) << ocr;  // on it after a return
      else
        EXPECT_GE(ocr, 3.0);  // only an overconsolidated point stays elastic
    }
  }
}

TEST(ModifiedCamClay, BadParametersAreRefused) {
  const std::string base =
      "tsuchi: 1\ngrid: {origin: [0, 0], extent: [1, 1], cell_size: 0.25}\n"
      "bodies: [{material: m, box: {min: [0.25, 0.25], max: [0.75, 0.75]}}]\n"
      "time: {duration: 0.001}\nmaterials:\n  - {name: m, law: modified_cam_clay, density: 1800, "
      "lambda: 0.2, poisson_ratio: 0.3, ";
  auto error = [&](const std::string& params) {
    Registry registry;
    try {
      load_scenario_text(base + params + "}\n", "mcc.yaml", registry);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error("kappa: 0.04, M: 1.2, N: 2.8, OCR: 1"), "(no error)");
  EXPECT_EQ(error("kappa: 0.04, friction_angle_cs: 25, e0: 1.1, preconsolidation_pressure: 2e5"),
            "(no error)");
  EXPECT_NE(error("kappa: 0.2, M: 1.2, N: 2.8, OCR: 1").find("must be below lambda"),
            std::string::npos);
  const std::string both = error("kappa: 0.04, M: 1.2, friction_angle_cs: 30, N: 2.8, OCR: 1");
  std::printf("%s\n", both.c_str());
  EXPECT_NE(both.find("the critical state"), std::string::npos) << both;
  EXPECT_NE(error("kappa: 0.04, M: 1.2, OCR: 1").find("the void ratio"), std::string::npos);
  EXPECT_NE(error("kappa: 0.04, M: 1.2, N: 2.8").find("the preconsolidation"), std::string::npos);
  EXPECT_NE(error("kappa: 0.04, M: 1.2, N: 2.8, OCR: 0.5").find("OCR"), std::string::npos);
  EXPECT_NE(error("kappa: 0.04, M: 1.2, N: 2.8, preconsolidation_pressure: 500")
                .find("must be at least p_min"),
            std::string::npos);
}

// A geostatic layer (K0 = 1 - sin(phi_cs) = 0.5 from the law, OCR 1.5, rho = 2000 kg/m^3,
// g = 10, 2 m deep) on a fixed base with roller sides, damped: it starts in equilibrium and
// inside its yield surface, so it stays elastic and barely settles. Without set_initial_state
// every p_c would be p_min and the layer would compact plastically under its own weight (with
// the hook disabled: 356 mm, every particle yielded, plastic volumetric strain up to 0.56).
TEST(ModifiedCamClay, AGeostaticLayerStartsInEquilibrium) {
  const double H = 2.0, rho = 2000.0, g = 10.0;
  Registry registry;
  auto sim = load_scenario_text(
      "tsuchi: 1\ngrid: {origin: [0, 0], extent: [0.4, 2.3], cell_size: 0.1}\n"
      "materials:\n  - {name: clay, law: modified_cam_clay, density: 2000, lambda: 0.2, "
      "kappa: 0.04, M: 1.2, poisson_ratio: 0.3, N: 2.8, OCR: 1.5}\n"
      "bodies:\n  - {material: clay, box: {min: [0, 0], max: [0.4, 2.0]}, "
      "initial_stress: {surface: 2.0, gravity: 10}}\n"
      "conditions:\n  - {type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}\n"
      "  - {type: velocity, face: x_min, velocity_x: 0}\n"
      "  - {type: velocity, face: x_max, velocity_x: 0}\n"
      "  - {type: gravity, acceleration: [0, -10]}\n"
      "  - {type: local_damping, coefficient: 0.7}\n"
      "time: {duration: 0.5}\n",
      "layer.yaml", registry);
  auto& s = test::as<2>(*sim);
  s.run(test::quiet_run());
  const Particles<2>& P = s.solver.particles;
  double settlement = 0.0, plastic = 0.0, worst_stress = 0.0;
  int yielded = 0;
  for (Index p = 0; p < P.count; ++p) {
    const double Y = P.reference_position[p * 2 + 1];
    if (Y > H - 0.05) settlement = std::max(settlement, Y - P.position[p * 2 + 1]);
    plastic = std::max(plastic, std::fabs(P.state[p * 4 + kPlasticVolume]));
    yielded += P.state[p * 4 + kPlasticShear] > 0.0;
    const double vertical = -rho * g * (H - Y);
    worst_stress = std::max(worst_stress, std::fabs(P.stress[p * kVoigt + YY] - vertical));
  }
  // the start at the base: sigma_v = 40 kPa, K0 = 0.5, p_c = 1.5 (p + q^2 / (M^2 p)), v from N
  const double p_base = 2.0 / 3.0 * rho * g * H, q_base = 0.5 * rho * g * H;
  const double pc_base = 1.5 * (p_base + q_base * q_base / (kM * kM * p_base));
  const double v_bottom =
      kN - kLambda * std::log(pc_base / 1e3) + kKappa * std::log(pc_base / p_base);
  // elastic estimate: the settlement of the layer loaded by its own weight with the moduli of
  // its geostatic state, int sigma_v / M_oed dz, M_oed = K 3 (1 - nu) / (1 + nu), K = v p /
  // kappa, p = (1 + 2 K0) / 3 sigma_v: H kappa (1 + nu) / (v (1 + 2 K0)/3 3 (1 - nu))
  const double estimate = H * kKappa * (1 + kNu) / (v_bottom * 2.0 / 3.0 * 3.0 * (1 - kNu));
  std::printf(
      "layer: settlement %.3g mm (elastic estimate from zero %.3g mm), largest plastic "
      "volumetric strain %.3g, %d of %lld particles yielded, worst sigma_yy error %.3g "
      "kPa (of %.0f)\n",
      1e3 * settlement, 1e3 * estimate, plastic, yielded, static_cast<long long>(P.count),
      worst_stress / 1e3, rho * g * H / 1e3);
  EXPECT_LT(std::fabs(settlement), 2.0 * estimate);
  EXPECT_LT(plastic, 1e-4);
  EXPECT_EQ(yielded, 0);
  EXPECT_LT(worst_stress, 0.1 * rho * g * H);
}

}  // namespace
