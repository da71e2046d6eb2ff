// The `mohr_coulomb` plugin, loaded from its .so: elastic paths exact; after every return the
// stress is on or inside the pyramid; returns to the main plane, both edges and the apex; no
// NaN at phi = 0, at hydrostatic states or at equal principal stresses; triaxial strength;
// Davis's ratio in plane-strain simple shear for any psi <= phi; bad parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support.hpp"
#include "tsuchi/element_test.hpp"
#include "tsuchi/stress.hpp"

namespace {

using namespace tsuchi;

constexpr double kE = 10e6, kNu = 0.3;

std::unique_ptr<ConstitutiveLaw> make(double phi, double psi, double c, double cutoff = -1.0) {
  static Registry registry;
  if (registry.all().empty()) registry.load_directories(Registry::default_search_path());
  const PluginEntry& e = registry.find(PluginKind::law, "mohr_coulomb", {});
  ParameterSet p;
  p.set("youngs_modulus", kE, {});
  p.set("poisson_ratio", kNu, {});
  p.set("friction_angle", phi, {});
  p.set("dilatancy_angle", psi, {});
  p.set("cohesion", c, {});
  if (cutoff >= 0.0) p.set("tension_cutoff", cutoff, {});
  return e.make_law(p);
}

// One update of one point from stress s with strain increment d; returns the yield state.
double step(const ConstitutiveLaw& law, std::array<double, 6>& s, const std::array<double, 6>& d,
            std::array<double, 3>& state) {
  std::vector<double> st(state.begin(), state.end());
  update_point(law, s, st, d);
  std::copy(st.begin(), st.end(), state.begin());
  return state[2];
}

double yield_value(const std::array<double, 6>& s, double phi, double c) {
  const auto sp = principal_stresses(s);  // ascending
  const double sf = std::sin(phi * M_PI / 180), cf = std::cos(phi * M_PI / 180);
  return (sp[2] - sp[0]) + (sp[2] + sp[0]) * sf - 2 * c * cf;
}

TEST(MohrCoulomb, ElasticPathIsExact) {
  auto law = make(30.0, 0.0, 10e3);
  std::array<double, 6> s{-100e3, -100e3, -100e3, 0, 0, 0}, d{-1e-4, 2e-5, 0, 0, 0, 3e-5};
  std::array<double, 3> state{};
  EXPECT_EQ(step(*law, s, d, state), 0.0);
  const double K = kE / (3 * (1 - 2 * kNu)), G = kE / (2 * (1 + kNu)), tr = -8e-5;
  EXPECT_NEAR(s[XX], -100e3 + K * tr + 2 * G * (-1e-4 - tr / 3), 1e-6);
  EXPECT_NEAR(s[XY], 2 * G * 3e-5, 1e-9);
}

TEST(MohrCoulomb, EveryReturnEndsOnTheSurfaceAndAllRegionsAreReached) {
  // Random trial states from random strain increments out of random admissible states.
  for (double phi : {0.0, 20.0, 35.0}) {
    for (double psi : {0.0, phi / 2, phi}) {
      auto law = make(phi, psi, 15e3);
      std::mt19937 rng(11);
      std::normal_distribution<double> g(0.0, 2e-3);
      int regions[5] = {};
      for (int n = 0; n < 3000; ++n) {
        std::array<double, 6> s{-50e3, -50e3, -50e3, 0, 0, 0}, d;
        for (double& x : d) x = g(rng);
        if (n % 7 == 0) d = {2e-3, 2e-3, 2e-3, 0, 0, 0};    // hydrostatic tension
        if (n % 11 == 0) d = {-1e-2, 4e-3, 4e-3, 0, 0, 0};  // s2 = s3: compression edge
        if (n % 13 == 0) d = {4e-3, 4e-3, -1e-2, 0, 0, 0};  // s1 = s2: extension edge
        std::array<double, 3> state{};
        const double region = step(*law, s, d, state);
        for (double x : s) ASSERT_TRUE(std::isfinite(x)) << "phi " << phi << " case " << n;
        EXPECT_LE(yield_value(s, phi, 15e3), 1e-8 * 200e3) << "phi " << phi << " case " << n;
        if (region >= 1.0 && region <= 3.0) {
          EXPECT_NEAR(yield_value(s, phi, 15e3), 0.0, 1e-8 * 200e3)
              << "phi " << phi << " case " << n;
        }
        ++regions[static_cast<int>(region)];
      }
      EXPECT_GT(regions[1], 0) << "main plane, phi " << phi;
      EXPECT_GT(regions[2], 0) << "extension edge, phi " << phi;
      EXPECT_GT(regions[3], 0) << "compression edge, phi " << phi;
      if (phi > 0.0) {
        EXPECT_GT(regions[4], 0) << "apex, phi " << phi;
      }
    }
  }
}

TEST(MohrCoulomb, ApexHydrostaticAndEqualPrincipalStresses) {
  auto law = make(30.0, 10.0, 10e3);
  // hydrostatic tension beyond the apex p = c cot(phi) = 17.32 kPa: returns to the apex
  std::array<double, 6> s{0, 0, 0, 0, 0, 0}, d{1e-2, 1e-2, 1e-2, 0, 0, 0};
  std::array<double, 3> state{};
  EXPECT_EQ(step(*law, s, d, state), 4.0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s[k], 10e3 / std::tan(M_PI / 6), 1e-6);
  // hydrostatic compression: elastic, no NaN
  s = {-1e5, -1e5, -1e5, 0, 0, 0};
  d = {-1e-3, -1e-3, -1e-3, 0, 0, 0};
  EXPECT_EQ(step(*law, s, d, state), 0.0);
  // Tresca (phi = 0) with all three principal stresses equal in the trial: no NaN
  auto tresca = make(0.0, 0.0, 10e3);
  s = {-1e5, -1e5, -1e5, 0, 0, 0};
  d = {-5e-3, -5e-3, -5e-3, 0, 0, 0};
  EXPECT_EQ(step(*tresca, s, d, state), 0.0);
  d = {-5e-3, 2.5e-3, 2.5e-3, 0, 0, 0};  // s2 = s3
  step(*tresca, s, d, state);
  for (double x : s) EXPECT_TRUE(std::isfinite(x));
  EXPECT_NEAR(yield_value(s, 0.0, 10e3), 0.0, 1e-6);
  // tension cut-off caps the largest principal stress
  auto cut = make(30.0, 0.0, 50e3, 5e3);
  s = {0, 0, 0, 0, 0, 0};
  d = {2e-3, 0, 0, 0, 0, 0};
  EXPECT_EQ(step(*cut, s, d, state), 5.0);
  EXPECT_LE(principal_stresses(s)[2], 5e3 + 1e-6);
}

TEST(MohrCoulomb, TriaxialStrengthAndDavisRatio) {
  for (double psi : {0.0, 15.0, 33.0}) {
    auto law = make(33.0, psi, 0.0);
    ElementTestSpec tx;
    tx.initial_stress = {-20e3, -20e3, -20e3, 0, 0, 0};
    tx.control.stress_controlled[XX] = tx.control.stress_controlled[ZZ] = true;
    tx.control.total_change[YY] = -0.1;
    tx.steps = 500;
    const auto r = run_element_test(*law, tx);
    const auto sp = principal_stresses(r.back().stress);
    const double sf = std::sin(33.0 * M_PI / 180);
    EXPECT_NEAR(0.5 * (sp[2] - sp[0]), 20e3 * sf / (1 - sf), 1e-6 * 20e3) << psi;
    // plane-strain simple shear at constant normal stress: Davis (1968)
    ElementTestSpec ss;
    ss.initial_stress = {-100e3, -100e3, -100e3, 0, 0, 0};
    ss.control.stress_controlled[YY] = true;
    ss.control.total_change[XY] = 1.0;
    ss.steps = 4000;
    const auto q = run_element_test(*law, ss);
    const double gp = std::sin(psi * M_PI / 180), cp = std::cos(psi * M_PI / 180);
    const double davis = sf * cp / (1 - sf * gp);
    const double ratio = std::fabs(q.back().stress[XY]) / 100e3;
    std::printf("mohr_coulomb psi = %.0f: tau / sigma_n = %.6f, Davis %.6f\n", psi, ratio, davis);
    EXPECT_NEAR(ratio, davis, 1e-3 * davis);
  }
}

TEST(MohrCoulomb, BadParametersAreRefused) {
  const std::string base =
      "tsuchi: 1\ngrid: {origin: [0, 0], extent: [1, 1], cell_size: 0.25}\n"
      "bodies: [{material: m, box: {min: [0.25, 0.25], max: [0.75, 0.75]}}]\n"
      "time: {duration: 0.001}\nmaterials:\n  - {name: m, law: mohr_coulomb, density: 1600, "
      "youngs_modulus: 1e7, poisson_ratio: 0.3, ";
  auto error = [&](const std::string& params) {
    Registry registry;
    try {
      load_scenario_text(base + params + "}\n", "mc.yaml", registry);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error("friction_angle: 30, dilatancy_angle: 10"), "(no error)");
  EXPECT_NE(error("friction_angle: 90").find("[0, 90)"), std::string::npos);
  EXPECT_NE(error("friction_angle: 20, dilatancy_angle: 25").find("must not exceed"),
            std::string::npos);
  EXPECT_NE(error("friction_angle: 20, cohesion: -1").find("[0, inf)"), std::string::npos);
}

TEST(MohrCoulomb, TensionCutOffIsAMultiSurfaceReturn) {
  const std::array<double, 6> zero{};
  std::array<double, 3> state{};
  // Tresca, c = 10 kPa, cut-off 0: a hydrostatic tension of 200 kPa returns to zero stress
  auto tresca = make(0.0, 0.0, 10e3, 0.0);
  std::array<double, 6> s{200e3, 200e3, 200e3, 0, 0, 0};
  step(*tresca, s, zero, state);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(s[k], 0.0, 1e-6) << k;
  // phi = 30, c = 50 kPa, cut-off 5 kPa: (40, -10, -60) kPa needs the Rankine return alone,
  // sigma1 -> 5 kPa and the others lowered by lambda / (lambda + 2G) of the same multiplier
  auto mc = make(30.0, 0.0, 50e3, 5e3);
  s = {40e3, -10e3, -60e3, 0, 0, 0};
  EXPECT_EQ(step(*mc, s, zero, state), 5.0);
  const double K = kE / (3 * (1 - 2 * kNu)), G = kE / (2 * (1 + kNu)), lambda = K - 2 * G / 3;
  const double shift = 35e3 * lambda / (lambda + 2 * G);
  EXPECT_NEAR(s[XX], 5e3, 1e-6);
  EXPECT_NEAR(s[YY], -10e3 - shift, 1e-6);
  EXPECT_NEAR(s[ZZ], -60e3 - shift, 1e-6);
  // random trials with a cut-off: every result inside both surfaces
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 60e3);
  for (int n = 0; n < 2000; ++n) {
    std::array<double, 6> t;
    for (double& x : t) x = g(rng);
    step(*mc, t, zero, state);
    EXPECT_LE(yield_value(t, 30.0, 50e3), 1e-8 * 300e3) << n;
    EXPECT_LE(principal_stresses(t)[2], 5e3 + 1e-8 * 300e3) << n;
  }
}

}  // namespace
