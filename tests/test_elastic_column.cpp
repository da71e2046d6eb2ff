// Elastic column under self-weight (share/scenarios/verification/elastic_column.yaml):
// sigma_yy against -rho0 g (H0 - Y), Y the reference height. At rho0 g H0 / E = 0.001 the L2
// error must be <= 3 % of rho0 g H0 at 32 cells with an observed order >= 0.8 over 16/32/64
// cells. The larger loads 0.01 and 0.2 are run and their errors printed (cell crossing).
#include <gtest/gtest.h>

#include <cmath>

#include "support.hpp"

namespace {

using namespace tsuchi;

constexpr double kHeight = 1.0, kDensity = 1000.0, kGravity = 9.81;

struct ColumnResult {
  double l2_error;  // relative to rho0 g H0
  double max_error;
  double base_reaction;  // vertical force of the base's velocity condition / weight
};

ColumnResult run_column(int cells, double load_ratio) {
  YAML::Node s = test::read_yaml("share/scenarios/verification/elastic_column.yaml");
  const double h = kHeight / cells;
  const double youngs = kDensity * kGravity * kHeight / load_ratio;
  s["grid"]["cell_size"] = h;
  s["grid"]["extent"][0] = h;
  s["grid"]["extent"][1] = kHeight + 4 * h;
  s["bodies"][0]["box"]["max"][0] = h;
  s["materials"][0]["youngs_modulus"] = youngs;
  // Ramp over ten first-mode periods, 4 H0 / c, then hold one more.
  const double period = 4.0 * kHeight / std::sqrt(youngs / kDensity);
  s["conditions"][3]["ramp_time"] = 10.0 * period;
  s["time"]["duration"] = 11.0 * period;
  s["output"]["directory"] = test::temporary_directory("column_" + std::to_string(cells));
  s["output"]["field_interval"] = 0;
  Registry registry;
  auto sim = test::load(s, "verification/elastic_column.yaml", registry);
  const RunOptions options = test::quiet_run();
  auto& solver = test::as<2>(*sim).solver;
  test::as<2>(*sim).run(options);
  const auto& P = solver.particles;
  const double scale = kDensity * kGravity * kHeight;
  double sum = 0.0, weight = 0.0, worst = 0.0;
  for (Index p = 0; p < P.count; ++p) {
    const double Y = P.reference_position[p * 2 + 1];
    const double exact = -kDensity * kGravity * (kHeight - Y);
    const double e = P.stress[p * kVoigt + YY] - exact;
    const double V0 = P.mass[p] / kDensity;  // reference volume
    sum += V0 * e * e;
    weight += V0;
    worst = std::max(worst, std::fabs(e));
  }
  double total_weight = 0.0;
  for (Index p = 0; p < P.count; ++p) total_weight += P.mass[p] * kGravity;
  const double base = solver.conditions[0]->reactions()[1];  // conditions[0] is the base
  return {std::sqrt(sum / weight) / scale, worst / scale, base / total_weight};
}

TEST(ElasticColumn, SmallStrainL2ErrorAndOrder) {
  const ColumnResult r16 = run_column(16, 0.001), r32 = run_column(32, 0.001),
                     r64 = run_column(64, 0.001);
  // least-squares slope of log(error) against log(h) over the three grids
  const double x[3] = {std::log(1.0 / 16), std::log(1.0 / 32), std::log(1.0 / 64)};
  const double y[3] = {std::log(r16.l2_error), std::log(r32.l2_error), std::log(r64.l2_error)};
  const double xm = (x[0] + x[1] + x[2]) / 3, ym = (y[0] + y[1] + y[2]) / 3;
  double sxy = 0, sxx = 0;
  for (int i = 0; i < 3; ++i) {
    sxy += (x[i] - xm) * (y[i] - ym);
    sxx += (x[i] - xm) * (x[i] - xm);
  }
  const double order = sxy / sxx;
  std::printf(
      "column rho0gH0/E = 0.001: L2 error / rho0gH0 = %.4e (16), %.4e (32), %.4e (64); order "
      "%.3f\n",
      r16.l2_error, r32.l2_error, r64.l2_error, order);
  EXPECT_LE(r32.l2_error, 0.03);
  EXPECT_GE(order, 0.8);
  // At rest the base carries the column's weight: its reaction equals the weight within 1 %.
  std::printf("base reaction / weight = %.6f (16), %.6f (32), %.6f (64)\n", r16.base_reaction,
              r32.base_reaction, r64.base_reaction);
  for (const ColumnResult& r : {r16, r32, r64}) EXPECT_NEAR(r.base_reaction, 1.0, 0.01);
}

TEST(ElasticColumn, LargerLoadsRecorded) {
  // Not a pass/fail case for linear shape functions: the shape-function study uses these.
  for (double ratio : {0.01, 0.2}) {
    const ColumnResult r = run_column(32, ratio);
    std::printf("column rho0gH0/E = %.3g, 32 cells: L2 error / rho0gH0 = %.4e, max = %.4e, "
                "base reaction / weight = %.6f\n",
                ratio, r.l2_error, r.max_error, r.base_reaction);
    // At 0.01 the column is at rest on its base: global equilibrium within 1 %. At 0.2 the
    // cell-crossing noise keeps it moving and the instantaneous reaction is only recorded.
    if (ratio < 0.1) {
      EXPECT_NEAR(r.base_reaction, 1.0, 0.01) << "rho0 g H0 / E = " << ratio;
    }
  }
}

}  // namespace
