// The slow checks of contact (label slow):
//  - contact between MPM bodies on a surface cut across the grid
// (share/scenarios/verification/block_on_incline_across.yaml, docs/theory.md, "Contact between
// bodies"): an elastic block slides down an elastic 30 deg incline, both polygons, gravity
// vertical, mu = 0.3. Its acceleration down the slope, fitted over 0.1-0.3 s, is within 5 % of
// g (sin theta - mu cos theta) at h = 5 mm (normals smoothed over 3 cells each way, the
// default); about 80 s on one thread;
//  - a free rigid disk rolling down an elastic incline
// (share/scenarios/verification/rigid_disk_rolling.yaml, mu = 0.5 >= tan(theta) / 3): its
// acceleration, fitted to its centre's position over 0.05-0.3 s, within 5 % of
// (2/3) g sin(theta) at h = 5 mm (20 cells across the radius); about 60 s;
//  - the strip footing as a rigid body (share/scenarios/verification/strip_footing_rigid.yaml):
// the bearing pressure averaged over windows of 0.02 B of settlement moves by less than 2 % of
// (2 + pi) c_u between windows over s/B = 0.02-0.10, at 5 and 10 cells across the half-width
// (the rigid wall's node-row claims made it jump by up to 11.7 % and 2.3 %: issue 16).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "body_sums.hpp"
#include "support.hpp"

namespace {

using namespace tsuchi;

TEST(ContactAcrossGrid, BlockSlidesDownAnInclineCutAcrossTheGridWithinFivePercent) {
  const double g = 9.81, theta = 30.0 * 3.14159265358979323846 / 180.0, mu = 0.3;
  YAML::Node s = test::read_yaml("share/scenarios/verification/block_on_incline_across.yaml");
  s["grid"]["cell_size"] = 0.005;
  s.remove("output");
  Registry registry;
  auto sim = test::load(s, "verification/block_on_incline_across.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const int block = test::field_of(solver.particles, "block");
  ASSERT_GE(block, 0);
  const double down_slope[2] = {std::cos(theta), -std::sin(theta)};
  test::LineFit fit;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    if (sv.time >= 0.1) fit.add(sv.time, test::field_mean(sv.particles, block, down_slope, true));
  });
  const double expected = g * (std::sin(theta) - mu * std::cos(theta));
  std::printf("across the grid, h = 5 mm: acceleration %.4f m/s^2 against %.4f (%+.2f %%)\n",
              fit.slope(), expected, 100.0 * (fit.slope() / expected - 1.0));
  EXPECT_NEAR(fit.slope(), expected, 0.05 * expected);
}

TEST(ContactSlow, RigidDiskRollsDownAnInclineWithinFivePercent) {
  const double g = 9.81, theta = 30.0 * 3.14159265358979323846 / 180.0;
  YAML::Node s = test::read_yaml("share/scenarios/verification/rigid_disk_rolling.yaml");
  s["grid"]["cell_size"] = 0.005;
  s.remove("output");
  Registry registry;
  auto sim = test::load(s, "verification/rigid_disk_rolling.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const RigidBody<2>* disk = nullptr;
  for (const auto& c : solver.conditions)
    if (c.name == "disk") disk = static_cast<const RigidBody<2>*>(c.condition.get());
  ASSERT_NE(disk, nullptr);
  // x(t) = x0 + v0 t + a t^2 / 2 by least squares over the window: the sums of t^k x
  double S[5] = {}, T[3] = {};
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    if (sv.time < 0.05) return;
    double tk = 1.0;
    for (int k = 0; k < 5; ++k, tk *= sv.time) {
      S[k] += tk;
      if (k < 3) T[k] += tk * disk->centroid()[0];
    }
  });
  // the normal equations [S0 S1 S2; S1 S2 S3; S2 S3 S4] c = T, Cramer's rule for c2
  auto det = [](double a, double b, double c, double d, double e, double f, double gg, double h,
                double i) {
    return a * (e * i - f * h) - b * (d * i - f * gg) + c * (d * h - e * gg);
  };
  const double D = det(S[0], S[1], S[2], S[1], S[2], S[3], S[2], S[3], S[4]);
  const double c2 = det(S[0], S[1], T[0], S[1], S[2], T[1], S[2], S[3], T[2]) / D;
  const double a = 2.0 * c2, expected = 2.0 / 3.0 * g * std::sin(theta);
  std::printf("rigid disk, h = 5 mm: acceleration %.4f m/s^2 against %.4f (%+.2f %%)\n", a,
              expected, 100.0 * (a / expected - 1.0));
  EXPECT_NEAR(a, expected, 0.05 * expected);
}

TEST(ContactSlow, RigidFootingPressureHasNoJumpsAtNodeRows) {
  const double qu = (2.0 + 3.14159265358979323846) * 10000.0, half_width = 0.5, B = 1.0;
  for (const double h : {0.1, 0.05}) {
    YAML::Node s = test::read_yaml("share/scenarios/verification/strip_footing_rigid.yaml");
    s["grid"]["cell_size"] = h;
    s["bodies"][1]["box"]["max"][1] = 1.5 + 2 * h;  // two cells thick
    s["grid"]["extent"][1] = 1.5 + 2 * h;
    s.remove("output");
    Registry registry;
    auto sim = test::load(s, "verification/strip_footing_rigid.yaml", registry);
    auto& solver = test::as<2>(*sim).solver;
    const Condition<2>* footing = nullptr;
    for (const auto& c : solver.conditions)
      if (c.name == "footing") footing = c.condition.get();
    ASSERT_NE(footing, nullptr);
    double sum[4] = {}, count[4] = {};  // windows of 0.02 B from s/B = 0.02
    test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
      const double settlement = 0.1 * sv.time / B;
      const int w = static_cast<int>(std::floor((settlement - 0.02) / 0.02));
      if (w < 0 || w > 3) return;
      sum[w] += footing->reactions()[1] / half_width;
      count[w] += 1;
    });
    double worst = 0.0;
    std::printf("rigid footing, %g cells across b: q/c_u by window", half_width / h);
    for (int w = 0; w < 4; ++w) {
      std::printf(" %.3f", sum[w] / count[w] / 10000.0);
      if (w > 0) worst = std::max(worst, std::fabs(sum[w] / count[w] - sum[w - 1] / count[w - 1]));
    }
    std::printf("; largest jump %.2f %% of q_u\n", 100.0 * worst / qu);
    EXPECT_LT(worst, 0.02 * qu) << h;
  }
}

}  // namespace
