// The `drucker_prager` plugin, loaded from its .so, one material point at a time: elastic
// paths exact, stress on the cone after every return, the cone matches (triaxial compression
// and plane-strain strength), apex return, tension cut-off, softening, bad parameters.
#include <gtest/gtest.h>

#include <cmath>

#include "support.hpp"
#include "tsuchi/stress.hpp"

namespace {

using namespace tsuchi;

constexpr double kE = 1.0e7, kNu = 0.3;

struct Point {
  std::unique_ptr<ConstitutiveLaw> law;
  double stress[6] = {};
  double state[3] = {};
  // Apply a strain increment in `steps` equal parts.
  void strain(const double (&d)[6], int steps = 1) {
    double part[6];
    for (int k = 0; k < 6; ++k) part[k] = d[k] / steps;
    const double spin[3] = {};
    for (int n = 0; n < steps; ++n) {
      MaterialPointBatch b;
      b.count = 1;
      b.stress = stress;
      b.strain_increment = part;
      b.rotation_increment = spin;
      b.state = state;
      b.dt = 1e-3;
      law->update(b);
      ASSERT_EQ(b.failed, -1) << b.failure;
    }
  }
};

Point make(std::map<std::string, ParamValue> extra) {
  static Registry registry;
  if (registry.all().empty()) registry.load_directories(Registry::default_search_path());
  const PluginEntry& e = registry.find(PluginKind::law, "drucker_prager", {});
  std::map<std::string, ParamValue> values{
      {"youngs_modulus", kE},   {"poisson_ratio", kNu}, {"friction_angle", 33.0},
      {"dilatancy_angle", 0.0}, {"cohesion", 0.0},      {"cone", std::string("compression")},
      {"softening_start", 0.0}, {"softening_end", 0.0}, {"band_width", 0.0}};
  for (auto& [k, v] : extra) values[k] = v;
  ParameterSet p;
  for (auto& [k, v] : values) p.set(k, v, {});
  return Point{e.make_law(p)};
}

double yield_value(double phi_deg, const double* s) {  // compression cone, c = 0
  const double phi = phi_deg * M_PI / 180.0;
  const double eta = 6.0 * std::sin(phi) / (std::sqrt(3.0) * (3.0 - std::sin(phi)));
  return std::sqrt(second_invariant(s)) + eta * mean_stress(s);
}

TEST(DruckerPrager, ElasticPathIsExact) {
  Point pt = make({});
  for (double& s : pt.stress) s = 0.0;
  pt.stress[XX] = pt.stress[YY] = pt.stress[ZZ] = -100e3;   // isotropic compression
  const double d[6] = {-1e-4, -2e-4, -1.5e-4, 0, 0, 1e-5};  // stays inside the cone
  pt.strain(d, 7);
  const double K = kE / (3 * (1 - 2 * kNu)), G = kE / (2 * (1 + kNu));
  const double tr = -4.5e-4;
  EXPECT_NEAR(pt.stress[XX], -100e3 + K * tr + 2 * G * (-1e-4 - tr / 3), 1e-6);
  EXPECT_NEAR(pt.stress[YY], -100e3 + K * tr + 2 * G * (-2e-4 - tr / 3), 1e-6);
  EXPECT_NEAR(pt.stress[XY], 2 * G * 1e-5, 1e-9);
  EXPECT_EQ(pt.state[0], 0.0);
  EXPECT_EQ(pt.state[2], 0.0);
}

TEST(DruckerPrager, StressStaysOnTheConeAfterEveryReturn) {
  Point pt = make({});
  pt.stress[XX] = pt.stress[YY] = pt.stress[ZZ] = -50e3;
  for (int n = 0; n < 400; ++n) {  // shear and compress: plastic most of the way
    const double d[6] = {-2e-5, 1e-5, 0.0, 0.0, 3e-6, 4e-5};
    pt.strain(d);
    const double f = yield_value(33.0, pt.stress);
    EXPECT_LE(f, 1e-9 * 50e3) << "step " << n;
    if (pt.state[2] == 1.0) {
      EXPECT_NEAR(f, 0.0, 1e-9 * 50e3) << "step " << n;
    }
  }
  EXPECT_GT(pt.state[0], 0.0);
}

TEST(DruckerPrager, ApexReturnAndTensionCutOff) {
  // Cohesionless: a tensile trial returns to the apex, sigma = 0.
  Point pt = make({});
  const double pull[6] = {1e-3, 1e-3, 1e-3, 0, 0, 2e-4};
  pt.strain(pull);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(pt.stress[k], 0.0, 1e-9);
  EXPECT_EQ(pt.state[2], 2.0);
  // With cohesion the apex is at p = xi c / eta; a cut-off below it caps the mean stress.
  Point c = make({{"cohesion", 20e3}, {"tension_cutoff", 5e3}});
  c.strain(pull);
  EXPECT_NEAR(mean_stress(c.stress), 5e3, 1e-6);
  EXPECT_EQ(c.state[2], 3.0);
}

TEST(DruckerPrager, PlaneStrainMatchFailsAtPhiInPlaneStrain) {
  // Drive plane-strain compression (eps_zz = 0) at constant lateral stress far into failure
  // (the out-of-plane stress approaches its steady value only as plastic strain accumulates)
  // and read the in-plane Mohr circle: sin(phi_ps) = (s1 - s3) / (s1 + s3) (c = 0).
  for (const char* cone : {"plane_strain", "compression"}) {
    for (double psi : {0.0, 20.0, 33.0}) {
      Point pt = make({{"cone", std::string(cone)}, {"dilatancy_angle", psi}});
      pt.stress[XX] = pt.stress[YY] = pt.stress[ZZ] = -100e3;
      // lateral x held at -100 kPa by an elastic correction; axial y compressed
      for (int n = 0; n < 4000; ++n) {  // to 400 % axial strain: the steady plastic state
        const double G = kE / (2 * (1 + kNu)), K = kE / (3 * (1 - 2 * kNu));
        const double lambda = K - 2 * G / 3;
        const double dy = -1e-3;
        const double dx = -(pt.stress[XX] + 100e3 + lambda * dy) / (lambda + 2 * G);
        const double d[6] = {dx, dy, 0, 0, 0, 0};
        pt.strain(d);
      }
      const double s1 = -pt.stress[YY], s3 = -pt.stress[XX];
      const double phi_ps = std::asin((s1 - s3) / (s1 + s3)) * 180.0 / M_PI;
      // expected: phi_ps = phi for the plane-strain match; for the compression cone
      // sin(phi_ps) = eta sqrt(1 - eta_bar^2/3) / (1 - eta eta_bar / 3)
      double expected = 33.0;
      if (std::string(cone) == "compression") {
        auto cone_slope = [](double a) {
          return 6 * std::sin(a * M_PI / 180) / (std::sqrt(3.0) * (3 - std::sin(a * M_PI / 180)));
        };
        const double eta = cone_slope(33.0), eta_bar = cone_slope(psi);
        expected = std::asin(eta * std::sqrt(1 - eta_bar * eta_bar / 3) / (1 - eta * eta_bar / 3)) *
                   180.0 / M_PI;
      }
      std::printf("cone %s, psi = %g: phi_ps = %.4f deg (expected %.4f)\n", cone, psi, phi_ps,
                  expected);
      EXPECT_NEAR(phi_ps, expected, 0.01) << cone << " psi " << psi;
    }
  }
}

TEST(DruckerPrager, SofteningFromPeakToResidual) {
  Point pt = make({{"residual_friction_angle", 25.0}, {"softening_end", 0.05}});
  pt.stress[XX] = pt.stress[YY] = pt.stress[ZZ] = -100e3;
  double peak = 0.0;
  for (int n = 0; n < 3000; ++n) {
    const double d[6] = {0, 0, 0, 0, 0, 5e-5};  // simple shear at constant volume
    pt.strain(d);
    peak = std::max(peak, std::fabs(pt.stress[XY]));
  }
  EXPECT_GT(pt.state[0], 0.05);                                  // past the softening range
  EXPECT_LT(std::fabs(pt.stress[XY]), 0.9 * peak);               // softened
  EXPECT_NEAR(yield_value(25.0, pt.stress), 0.0, 1e-6 * 100e3);  // on the residual cone
}

TEST(DruckerPrager, BadParametersAreRefused) {
  const std::string base =
      "tsuchi: 1\ngrid: {origin: [0, 0], extent: [1, 1], cell_size: 0.25}\n"
      "bodies: [{material: m, box: {min: [0.25, 0.25], max: [0.75, 0.75]}}]\n"
      "time: {duration: 0.001}\nmaterials:\n  - {name: m, law: drucker_prager, density: 1600, ";
  auto error = [&](const std::string& params) {
    Registry registry;
    try {
      load_scenario_text(base + params + "}\n", "dp.yaml", registry);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string ok = "youngs_modulus: 1e7, poisson_ratio: 0.3, ";
  EXPECT_EQ(error(ok + "friction_angle: 33"), "(no error)");
  EXPECT_NE(error(ok + "friction_angle: 90").find("must be in [0, 90)"), std::string::npos);
  EXPECT_NE(error(ok + "friction_angle: -1").find("must be in [0, 90)"), std::string::npos);
  EXPECT_NE(
      error(ok + "friction_angle: 30, dilatancy_angle: 35").find("must not exceed friction_angle"),
      std::string::npos);
  EXPECT_NE(error("youngs_modulus: 1e7, poisson_ratio: 0.5, friction_angle: 30").find("(-1, 0.5)"),
            std::string::npos);
  EXPECT_NE(error("youngs_modulus: 0, poisson_ratio: 0.3, friction_angle: 30").find("(0, inf)"),
            std::string::npos);
  EXPECT_NE(error(ok + "friction_angle: 30, cone: outer")
                .find("one of: compression, extension, plane_strain, inscribed"),
            std::string::npos);
  EXPECT_NE(error("friction_angle: 30").find("give youngs_modulus and poisson_ratio"),
            std::string::npos);
  EXPECT_NE(error(ok + "friction_angle: 30, residual_friction_angle: 20").find("softening_end"),
            std::string::npos);
}

}  // namespace

namespace {

// Set the stress to a trial state and update with a zero strain increment.
void trial(Point& pt, const std::array<double, 6>& s) {
  for (int k = 0; k < 6; ++k) pt.stress[k] = s[k];
  const double zero[6] = {};
  pt.strain(zero);
}

// A stress with mean p and sqrt(J2) = q (pure shear deviator xy).
std::array<double, 6> pq(double p, double q) {
  return {p, p, p, 0, 0, q};
}

TEST(DruckerPrager, TensionCutOffBranches) {
  // phi = 33, c = 20 kPa, cut-off 5 kPa (compression cone): xi c / eta = 30.8 kPa apex.
  const double phi = 33.0 * M_PI / 180.0;
  const double eta = 6 * std::sin(phi) / (std::sqrt(3.0) * (3 - std::sin(phi)));
  const double xi = 6 * std::cos(phi) / (std::sqrt(3.0) * (3 - std::sin(phi)));
  const double at_cutoff = xi * 20e3 - eta * 5e3;  // sqrt(J2) of the corner
  // only the cut-off violated: p -> 5 kPa, the deviator kept
  Point a = make({{"cohesion", 20e3}, {"tension_cutoff", 5e3}});
  trial(a, pq(25e3, 1e3));
  EXPECT_NEAR(mean_stress(a.stress), 5e3, 1e-6);
  EXPECT_NEAR(std::sqrt(second_invariant(a.stress)), 1e3, 1e-6);
  EXPECT_EQ(a.state[0], 0.0);  // no deviatoric plastic strain
  // beyond the apex with a little shear: the same
  Point b = make({{"cohesion", 20e3}, {"tension_cutoff", 5e3}});
  trial(b, pq(40e3, 1e3));
  EXPECT_NEAR(mean_stress(b.stress), 5e3, 1e-6);
  EXPECT_NEAR(std::sqrt(second_invariant(b.stress)), 1e3, 1e-6);
  // cone return landing above the cut-off: the corner (p_t, xi c - eta p_t)
  Point c = make({{"cohesion", 20e3}, {"tension_cutoff", 5e3}});
  trial(c, pq(20e3, 30e3));
  EXPECT_NEAR(mean_stress(c.stress), 5e3, 1e-6);
  EXPECT_NEAR(std::sqrt(second_invariant(c.stress)), at_cutoff, 1e-6);
  EXPECT_EQ(c.state[2], 3.0);
}

TEST(DruckerPrager, SofteningIsRegularisedByTheBandWidth) {
  // With band_width w the softening strain range scales as w / h: on a cell of w the residual
  // is reached at the given strain, on a cell of w / 2 at twice it (the band is one cell
  // wide, so the same displacement jump needs twice the strain). Through the batch's cell size.
  auto residual_strain = [](double cell) {
    Point pt =
        make({{"residual_friction_angle", 25.0}, {"softening_end", 0.01}, {"band_width", 0.02}});
    pt.stress[XX] = pt.stress[YY] = pt.stress[ZZ] = -100e3;
    const double d[6] = {0, 0, 0, 0, 0, 2e-5}, spin[3] = {};
    for (int n = 0; n < 20000; ++n) {
      MaterialPointBatch b;
      b.count = 1;
      b.stress = pt.stress;
      b.strain_increment = d;
      b.rotation_increment = spin;
      b.state = pt.state;
      b.cell_size = cell;
      pt.law->update(b);
      if (std::fabs(yield_value(25.0, pt.stress)) < 1e-6 * 100e3) return pt.state[0];
    }
    return -1.0;
  };
  const double on_coarse = residual_strain(0.02), on_fine = residual_strain(0.01);
  EXPECT_NEAR(on_coarse, 0.01, 2e-4);  // w / h = 1: as given
  EXPECT_NEAR(on_fine, 0.02, 4e-4);    // w / h = 2: twice the strain in a band of one cell
}

TEST(DruckerPrager, ExtensionAndInscribedCones) {
  // The extension cone reproduces Mohr-Coulomb in triaxial extension; the inscribed cone is
  // the associated plane-strain match.
  const double phi = 30.0 * M_PI / 180.0, s = std::sin(phi);
  Point ext = make({{"friction_angle", 30.0}, {"cone", std::string("extension")}});
  // triaxial extension at p: s1 = s2 > s3 (tension positive), on the cone
  ext.stress[XX] = ext.stress[YY] = ext.stress[ZZ] = -100e3;
  for (int n = 0; n < 4000; ++n) {  // lateral x and z compressed, y held at -100 kPa
    const double G = kE / (2 * (1 + kNu)), K = kE / (3 * (1 - 2 * kNu)), lambda = K - 2 * G / 3;
    const double dx = -1e-4;
    const double dy = -(ext.stress[YY] + 100e3 + 2 * lambda * dx) / (lambda + 2 * G);
    const double d[6] = {dx, dy, dx, 0, 0, 0};
    ext.strain(d);
  }
  // at failure in extension: (s1 - s3) / (s1 + s3) in compression = sin(phi)
  const double s1 = -ext.stress[XX], s3 = -ext.stress[YY];
  EXPECT_NEAR((s1 - s3) / (s1 + s3), s, 1e-6);
  Point ins = make(
      {{"friction_angle", 30.0}, {"dilatancy_angle", 30.0}, {"cone", std::string("inscribed")}});
  Point ps = make(
      {{"friction_angle", 30.0}, {"dilatancy_angle", 30.0}, {"cone", std::string("plane_strain")}});
  trial(ins, pq(-100e3, 90e3));
  trial(ps, pq(-100e3, 90e3));
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(ins.stress[k], ps.stress[k], 1e-6);
}

}  // namespace
