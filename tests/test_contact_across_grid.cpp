// Contact between MPM bodies on a surface cut across the grid
// (share/scenarios/verification/block_on_incline_across.yaml, docs/theory.md, "Contact between
// bodies"): an elastic block slides down an elastic 30 deg incline, both polygons, gravity
// vertical, mu = 0.3. Its acceleration down the slope, fitted over 0.1-0.3 s, is within 5 % of
// g (sin theta - mu cos theta) at h = 5 mm (normals smoothed over 3 cells each way, the
// default). Label slow: about 80 s on one thread.
#include <gtest/gtest.h>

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

}  // namespace
