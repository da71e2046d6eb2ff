// Elastic column under self-weight (share/scenarios/verification/elastic_column.yaml):
// sigma_yy against -rho0 g (H0 - Y), Y the reference height. Linear shapes: at
// rho0 g H0 / E = 0.001 the L2 error must be <= 3 % of rho0 g H0 at 32 cells with an observed
// order >= 0.8 over 16/32/64 cells; the larger loads 0.01 and 0.2 are recorded (cell crossing).
// GIMP and B-splines (floors fixed in advance): at 0.01 an observed order >= 0.9 over
// 16/32/64 cells; at 0.2 within 5 % at 32 cells and below a fifth of linear's error there.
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
  int cells_y = 0;       // the grid's cells over its height
};

// shape: "linear", "uGIMP", "cpGIMP" or "bspline".
// refine > 0: the cells between Y = 3/8 and 5/8 of the height are h / refine (graded).
ColumnResult run_column(int cells, double load_ratio, const std::string& shape = "linear",
                        const std::string& volumetric_strain = "particle", int refine = 0) {
  YAML::Node s = test::read_yaml("share/scenarios/verification/elastic_column.yaml");
  s["volumetric_strain"] = volumetric_strain;
  const double h = kHeight / cells;
  const double youngs = kDensity * kGravity * kHeight / load_ratio;
  s["grid"]["cell_size"] = h;
  s["grid"]["extent"][0] = 2 * h;  // two cells wide
  s["grid"]["extent"][1] = kHeight + 4 * h;
  s["bodies"][0]["box"]["max"][0] = 2 * h;
  if (refine > 0) {
    YAML::Node band;
    band["axis"] = "y";
    band["from"] = 0.375 * kHeight;
    band["to"] = 0.625 * kHeight;
    band["cell_size"] = h / refine;
    s["grid"]["refine"].push_back(band);
  }
  if (shape == "uGIMP" || shape == "cpGIMP") {
    s["shape_function"] = YAML::Node(YAML::NodeType::Map);
    s["shape_function"]["type"] = "gimp";
    s["shape_function"]["variant"] = shape;
  } else {
    s["shape_function"] = shape;
  }
  s["materials"][0]["youngs_modulus"] = youngs;
  // Ramp over thirty first-mode periods, 4 H0 / c, then hold one more: the residual
  // oscillation is then about 1.5e-4 rho0 g H0 (after ten periods it was 1.4e-3).
  const double period = 4.0 * kHeight / std::sqrt(youngs / kDensity);
  s["conditions"][3]["amplitude"]["half_cosine_ramp"] = 30.0 * period;
  s["time"]["duration"] = 31.0 * period;
  s["output"]["directory"] = test::temporary_directory("column_" + shape + std::to_string(cells) +
                                                       "_" + std::to_string(refine));
  s["output"]["field_interval"] = 0;
  Registry registry;
  auto sim = test::load(s, "verification/elastic_column.yaml", registry);
  const RunOptions options = test::quiet_run();
  auto& solver = test::as<2>(*sim).solver;
  test::as<2>(*sim).run(options);
  EXPECT_EQ(solver.stencils.width, shape == "linear" ? 2 : 3);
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
  return {std::sqrt(sum / weight) / scale, worst / scale, base / total_weight,
          solver.grid.geometry.cells[1]};
}

// Least-squares slope of log(error) against log(h) over 16, 32 and 64 cells.
double observed_order(const ColumnResult& r16, const ColumnResult& r32, const ColumnResult& r64) {
  const double x[3] = {std::log(1.0 / 16), std::log(1.0 / 32), std::log(1.0 / 64)};
  const double y[3] = {std::log(r16.l2_error), std::log(r32.l2_error), std::log(r64.l2_error)};
  const double xm = (x[0] + x[1] + x[2]) / 3, ym = (y[0] + y[1] + y[2]) / 3;
  double sxy = 0, sxx = 0;
  for (int i = 0; i < 3; ++i) {
    sxy += (x[i] - xm) * (y[i] - ym);
    sxx += (x[i] - xm) * (x[i] - xm);
  }
  return sxy / sxx;
}

TEST(ElasticColumn, SmallStrainL2ErrorAndOrder) {
  const ColumnResult r16 = run_column(16, 0.001), r32 = run_column(32, 0.001),
                     r64 = run_column(64, 0.001);
  const double order = observed_order(r16, r32, r64);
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

// The nodally averaged volumetric strain (against locking) keeps the column's accuracy: with
// uGIMP and with linear shapes it must change the result (or it did nothing) and stay within
// the plain run's 3 % bound, converging.
TEST(ElasticColumn, NodallyAveragedVolumetricStrain) {
  for (const char* shape : {"uGIMP", "linear"}) {
    const ColumnResult plain = run_column(32, 0.001, shape);
    const ColumnResult r16 = run_column(16, 0.001, shape, "nodal_average");
    const ColumnResult r32 = run_column(32, 0.001, shape, "nodal_average");
    std::printf(
        "%s column with nodally averaged volumetric strain: L2 error / rho0gH0 = %.4e (16), "
        "%.4e (32; %.4e without); base / weight %.6f\n",
        shape, r16.l2_error, r32.l2_error, plain.l2_error, r32.base_reaction);
    EXPECT_NE(r32.l2_error, plain.l2_error);
    EXPECT_LE(r32.l2_error, 0.03);
    EXPECT_LT(r32.l2_error, 0.75 * r16.l2_error);  // converging
    EXPECT_NEAR(r32.base_reaction, 1.0, 0.01);     // at rest, as every column here
  }
}

TEST(ElasticColumn, LargerLoadsRecorded) {
  // Not a pass/fail case for linear shape functions: the shape-function study uses these.
  for (double ratio : {0.01, 0.2}) {
    const ColumnResult r = run_column(32, ratio);
    std::printf(
        "column rho0gH0/E = %.3g, 32 cells: L2 error / rho0gH0 = %.4e, max = %.4e, "
        "base reaction / weight = %.6f\n",
        ratio, r.l2_error, r.max_error, r.base_reaction);
    // At 0.01 the column is at rest on its base: global equilibrium within 1 %. At 0.2 the
    // cell-crossing noise keeps it moving and the instantaneous reaction is only recorded.
    if (ratio < 0.1) {
      EXPECT_NEAR(r.base_reaction, 1.0, 0.01) << "rho0 g H0 / E = " << ratio;
    }
  }
}

// On a graded grid (16 coarse cells, those over the middle quarter of the height split in
// four, graded by one halving per coarse cell outside it) the column is as exact as on the
// uniform coarse grid at least, and at rest on its base, for linear shapes and uGIMP.
TEST(ElasticColumn, GradedGrid) {
  for (const char* shape : {"linear", "uGIMP"}) {
    const double load = std::string(shape) == "linear" ? 0.001 : 0.01;
    const ColumnResult uniform = run_column(16, load, shape);
    const ColumnResult graded = run_column(16, load, shape, "particle", 4);
    std::printf(
        "column %s on a graded grid, rho0gH0/E = %g: L2 error / rho0gH0 = %.4e (%.4e uniform), "
        "base / weight %.6f\n",
        shape, load, graded.l2_error, uniform.l2_error, graded.base_reaction);
    EXPECT_EQ(uniform.cells_y, 20);  // 16 + 4 of head room
    EXPECT_EQ(graded.cells_y,
              20 + 4 * 3 + 2 * 1);  // the band's 4 coarse cells in 4, the 2 beside it in 2
    EXPECT_LT(graded.l2_error, uniform.l2_error) << shape;
    EXPECT_NEAR(graded.base_reaction, 1.0, 0.01) << shape;
  }
}

class SmoothShapes : public ::testing::TestWithParam<const char*> {};

TEST_P(SmoothShapes, ConvergeAtModerateLoad) {
  const std::string shape = GetParam();
  const ColumnResult r16 = run_column(16, 0.01, shape), r32 = run_column(32, 0.01, shape),
                     r64 = run_column(64, 0.01, shape);
  const double order = observed_order(r16, r32, r64);
  std::printf(
      "column %s, rho0gH0/E = 0.01: L2 error / rho0gH0 = %.4e (16), %.4e (32), %.4e (64); "
      "order %.3f\n",
      shape.c_str(), r16.l2_error, r32.l2_error, r64.l2_error, order);
  EXPECT_GE(order, 0.9);
  for (const ColumnResult& r : {r16, r32, r64}) EXPECT_NEAR(r.base_reaction, 1.0, 0.01);
}

TEST_P(SmoothShapes, NoCellCrossingNoiseAtLargeLoad) {
  const std::string shape = GetParam();
  const ColumnResult smooth = run_column(32, 0.2, shape), linear = run_column(32, 0.2, "linear");
  std::printf("column rho0gH0/E = 0.2, 32 cells: L2 error / rho0gH0 = %.4e (%s), %.4e (linear)\n",
              smooth.l2_error, shape.c_str(), linear.l2_error);
  EXPECT_LE(smooth.l2_error, 0.05);
  EXPECT_LT(smooth.l2_error, linear.l2_error / 5.0);
}

INSTANTIATE_TEST_SUITE_P(ShapeFunctions, SmoothShapes,
                         ::testing::Values("uGIMP", "cpGIMP", "bspline"));

// Local damping (the `local_damping` condition): gravity applied at once, the column is
// brought to rest by damping within ten periods, while without damping it still oscillates
// about the static state with an amplitude of the order of the static stress itself; and the
// same to the bit when the damping is listed before gravity.
TEST(ElasticColumn, LocalDampingBringsTheColumnToRest) {
  // damped: 0 none, 1 listed after gravity, 2 listed before every other condition
  auto run = [](int damped) {
    YAML::Node s = test::read_yaml("share/scenarios/verification/elastic_column.yaml");
    const double h = kHeight / 16, youngs = kDensity * kGravity * kHeight / 0.001;
    const double period = 4.0 * kHeight / std::sqrt(youngs / kDensity);
    s["grid"]["cell_size"] = h;
    s["grid"]["extent"][0] = 2 * h;
    s["grid"]["extent"][1] = kHeight + 4 * h;
    s["bodies"][0]["box"]["max"][0] = 2 * h;
    s["materials"][0]["youngs_modulus"] = youngs;
    s["conditions"][3]["amplitude"]["half_cosine_ramp"] = 0.0;  // gravity at once
    if (damped) {
      YAML::Node d(YAML::NodeType::Map);
      d["type"] = "local_damping";
      d["coefficient"] = 0.8;
      YAML::Node list(YAML::NodeType::Sequence);
      if (damped == 2) list.push_back(d);
      for (const auto& c : s["conditions"]) list.push_back(c);
      if (damped == 1) list.push_back(d);
      s["conditions"] = list;
    }
    // For a load applied at once, u(t) = u_static (1 - cos(w t)): at 10.5 periods the first
    // mode is at its largest deviation from the static state (2 u_static).
    s["time"]["duration"] = 10.5 * period;
    Registry registry;
    auto sim = test::load(s, "verification/elastic_column.yaml", registry);
    test::as<2>(*sim).run(test::quiet_run());
    const auto& P = test::as<2>(*sim).solver.particles;
    double sum = 0.0, weight = 0.0;
    for (Index p = 0; p < P.count; ++p) {
      const double e = P.stress[p * kVoigt + YY] +
                       kDensity * kGravity * (kHeight - P.reference_position[p * 2 + 1]);
      sum += P.mass[p] * e * e;
      weight += P.mass[p];
    }
    return std::make_pair(std::sqrt(sum / weight) / (kDensity * kGravity * kHeight), P.stress);
  };
  const auto [damped, stress] = run(1);
  const auto [first, stress_first] = run(2);
  const double undamped = run(0).first;
  std::printf(
      "gravity at once, 16 cells, after 10.5 periods: L2 error %.4e damped, %.4e undamped\n",
      damped, undamped);
  EXPECT_LE(damped, 0.03);   // at rest: the static error of the discretisation
  EXPECT_GT(undamped, 0.1);  // still vibrating without damping
  // The damping acts on the whole unbalanced force wherever it is listed: listed before
  // gravity it gives the same column to the bit (it once saw only the forces listed before it,
  // and then held the column up by friction against its own weight).
  EXPECT_EQ(stress_first, stress);
  EXPECT_EQ(first, damped);
}

}  // namespace
