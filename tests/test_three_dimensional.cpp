// 3-D from the same code: the elastic column under self-weight as a 3-D prism on rollers at
// all four sides, rho0 g H0 / E = 0.001, 16 cells over the height: sigma_yy against
// -rho0 g (H0 - Y) with an L2 error <= 3 % of rho0 g H0, and sigma_xx = sigma_zz (symmetry).
#include <gtest/gtest.h>

#include <cmath>

#include "support.hpp"

namespace {

using namespace tsuchi;

TEST(ThreeDimensional, ElasticColumnUnderSelfWeight) {
  const double H = 1.0, rho = 1000.0, g = 9.81, h = H / 16, E = rho * g * H / 0.001;
  const double period = 4.0 * H / std::sqrt(E / rho);
  std::ostringstream text;
  text << "tsuchi: 1\ndimension: 3\n"
       << "grid: {origin: [0, 0, 0], extent: [" << h << ", " << H + 4 * h << ", " << h
       << "], cell_size: " << h << "}\n"
       << "materials: [{name: soil, law: linear_elastic, density: " << rho
       << ", youngs_modulus: " << E << ", poisson_ratio: 0.25}]\n"
       << "bodies: [{material: soil, box: {min: [0, 0, 0], max: [" << h << ", " << H << ", " << h
       << "]}}]\n"
       << "conditions:\n"
       << "  - {type: velocity, face: y_min, velocity_x: 0, velocity_y: 0, velocity_z: 0}\n"
       << "  - {type: velocity, face: x_min, velocity_x: 0}\n"
       << "  - {type: velocity, face: x_max, velocity_x: 0}\n"
       << "  - {type: velocity, face: z_min, velocity_z: 0}\n"
       << "  - {type: velocity, face: z_max, velocity_z: 0}\n"
       << "  - {type: gravity, acceleration: [0, " << -g
       << ", 0], amplitude: {half_cosine_ramp: " << 10 * period << "}}\n"
       << "time: {duration: " << 11 * period << ", courant: 0.5}\n";
  Registry registry;
  auto sim = load_scenario_text(text.str(), test::source_path("tests/column3d.yaml"), registry);
  ASSERT_EQ(sim->dimension(), 3);
  const RunOptions options = test::quiet_run();
  test::as<3>(*sim).run(options);
  const auto& P = test::as<3>(*sim).solver.particles;
  double sum = 0.0, weight = 0.0, asymmetry = 0.0;
  for (Index p = 0; p < P.count; ++p) {
    const double Y = P.reference_position[p * 3 + 1];
    const double e = P.stress[p * kVoigt + YY] + rho * g * (H - Y);
    sum += P.mass[p] * e * e;
    weight += P.mass[p];
    asymmetry =
        std::max(asymmetry, std::fabs(P.stress[p * kVoigt + XX] - P.stress[p * kVoigt + ZZ]));
  }
  const double l2 = std::sqrt(sum / weight) / (rho * g * H);
  std::printf("3-D column, 16 cells: L2 error / rho0gH0 = %.4e\n", l2);
  EXPECT_LE(l2, 0.03);
  EXPECT_LT(asymmetry, 1e-9 * rho * g * H);
}

}  // namespace
