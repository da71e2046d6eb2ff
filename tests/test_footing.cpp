// A rigid strip footing pushed into weightless Tresca soil (share/scenarios/verification/
// strip_footing.yaml), the case a new user ran with the anti-locking option: with the old
// cell-averaged volumetric strain, linear shapes threw a particle out of the grid at 20 cells
// across the half-width (kinetic energy 4 J -> 6.7e3 J), and at 10 cells (linear) or 5
// (B-splines) the kinetic energy grew to 4 and 12 times that of the whole soil moving at the
// footing's speed. The nodally averaged volumetric strain must stay quasi-static with every
// shape function, and must relieve the locking of the plain run (Prandtl: q_u = (2 + pi) c_u).
// Without a share of each particle's own volume change the average let particle-level
// volumetric modes drift: at 20 cells with uGIMP a particle left the grid at s/B = 0.086.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support.hpp"
#include "tsuchi/output.hpp"

namespace {

using namespace tsuchi;

constexpr double kHalfWidth = 0.5, kCohesion = 10e3, kSpeed = 0.1;  // m, Pa, m/s
const double kPrandtl = 2.0 + 3.14159265358979323846;

struct FootingRun {
  double max_kinetic = 0.0;  // [J/m]
  double soil_mass = 0.0;    // [kg/m]
  double pressure = 0.0;     // mean q / c_u over settlements 0.08 B to 0.1 B
};

FootingRun run_footing(const std::string& shape, int cells, const std::string& volumetric) {
  YAML::Node s = test::read_yaml("share/scenarios/verification/strip_footing.yaml");
  const double h = kHalfWidth / cells;
  s["grid"]["cell_size"] = h;
  s["shape_function"] = YAML::Load(shape);
  s["volumetric_strain"] = volumetric;
  Registry registry;
  auto sim = test::load(s, "verification/strip_footing.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  std::size_t footing = 0;
  for (std::size_t c = 0; c < solver.conditions.size(); ++c)
    if (solver.conditions[c].name == "footing") footing = c;
  FootingRun r;
  for (Index p = 0; p < solver.particles.count; ++p) r.soil_mass += solver.particles.mass[p];
  double sum = 0.0;
  int rows = 0;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    r.max_kinetic = std::max(r.max_kinetic, global_quantities(sv.particles).kinetic_energy);
    const double* f = sv.conditions[footing]->reactions();  // fx, fy, normal, tangential, ux, uy
    const double settlement = -f[5] / (2 * kHalfWidth);
    if (settlement >= 0.08 && settlement < 0.1) {
      sum += -f[1] / kHalfWidth / kCohesion;
      ++rows;
    }
  });
  r.pressure = rows > 0 ? sum / rows : NAN;
  return r;
}

// Quasi-static: the footing drives the soil at 0.1 m/s (the wave speed is 86 m/s), and in the
// collapse mechanism no soil moves faster than the footing, so the kinetic energy stays below
// that of the whole soil moving at the footing's speed, M v^2 / 2.
TEST(Footing, NodallyAveragedVolumetricStrainStaysQuasiStaticWithEveryShape) {
  struct Case {
    const char* shape;
    int cells;
  };
  for (const Case& c :
       {Case{"linear", 10}, Case{"linear", 5}, Case{"{type: gimp, variant: uGIMP}", 5},
        Case{"{type: gimp, variant: cpGIMP}", 5}, Case{"bspline", 5},
        Case{"{type: gimp, variant: uGIMP}", 20}}) {
    const FootingRun r = run_footing(c.shape, c.cells, "nodal_average");
    const double bound = 0.5 * r.soil_mass * kSpeed * kSpeed;
    std::printf("%s, %d cells: max kinetic energy %.2f J/m (M v^2 / 2 = %.2f), q / c_u %.3f\n",
                c.shape, c.cells, r.max_kinetic, bound, r.pressure);
    EXPECT_LT(r.max_kinetic, bound) << c.shape << ", " << c.cells << " cells";
    EXPECT_TRUE(std::isfinite(r.pressure));
  }
}

// Locking: plastic flow at phi = 0 is isochoric, and the plain run is too strong (q / c_u
// 6.7 at 5 cells, 31 % above Prandtl); the averaged run must come closer to (2 + pi).
TEST(Footing, NodallyAveragedVolumetricStrainRelievesLocking) {
  const FootingRun plain = run_footing("linear", 5, "particle");
  const FootingRun averaged = run_footing("linear", 5, "nodal_average");
  std::printf("q / c_u at s/B 0.08-0.1, 5 cells: plain %.3f, averaged %.3f (Prandtl %.3f)\n",
              plain.pressure, averaged.pressure, kPrandtl);
  EXPECT_GT(plain.pressure, kPrandtl);
  EXPECT_LT(std::fabs(averaged.pressure - kPrandtl), std::fabs(plain.pressure - kPrandtl));
}

TEST(Footing, TheOldCellAverageIsRefusedWithWhatToUse) {
  const std::string e = test::error_of(
      "tsuchi: 1\ndimension: 2\nvolumetric_strain: cell_average\n"
      "grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.25}\n"
      "shape_function: linear\n" +
      std::string(test::kBlockOnFloor));
  EXPECT_NE(e.find("case.yaml:3:20"), std::string::npos) << e;
  EXPECT_NE(e.find("replaced by nodal_average"), std::string::npos) << e;
}

}  // namespace
