// Time functions (issue 20, part 4): one type for everything that varies in time. Each kind's
// value and integral against its closed form; the integral of an expression independent of
// the order it is asked in (a restarted run integrates as an uninterrupted one); and a
// `velocity` condition driven by an expression moving material by the function's integral.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support.hpp"
#include "tsuchi/time_function.hpp"

using namespace tsuchi;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(TimeFunction, EachKindHasItsValueAndIntegral) {
  const TimeFunction c = TimeFunction::constant(0.2);
  EXPECT_EQ(c.value(5.0), 0.2);
  EXPECT_DOUBLE_EQ(c.integral(3.0), 0.6);
  EXPECT_EQ(c.mean(0.1, 0.1 + 1e-3), 0.2);  // to the bit: no (I(t1) - I(t0)) / dt rounding
  EXPECT_EQ(c.slope_after(1.0), 0.0);

  // a ramp up to 0.2 at 0.01 s, held: the direct shear box's drive
  const TimeFunction table = TimeFunction::table({0.0, 0.01, 1.0}, {0.0, 0.2, 0.2});
  EXPECT_DOUBLE_EQ(table.value(0.005), 0.1);
  EXPECT_DOUBLE_EQ(table.value(2.0), 0.2);  // held after its last time
  EXPECT_NEAR(table.integral(0.5), 0.5 * 0.01 * 0.2 + 0.49 * 0.2, 1e-15);
  EXPECT_NEAR(table.integral(2.0), 0.5 * 0.01 * 0.2 + 1.99 * 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(table.slope_after(0.0), 20.0);
  EXPECT_THROW(TimeFunction::table({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(TimeFunction::table({0.0, 1.0}, {1.0}), std::invalid_argument);

  // half-cosine ramp to 2 over 0.1 s: integral (t - T/pi sin(pi t/T)) for t < T, then T/2 + (t - T)
  const TimeFunction ramp = TimeFunction::half_cosine_ramp(0.1, 2.0);
  EXPECT_EQ(ramp.value(0.0), 0.0);
  EXPECT_NEAR(ramp.value(0.05), 1.0, 1e-15);
  EXPECT_EQ(ramp.value(0.3), 2.0);
  EXPECT_NEAR(ramp.integral(0.05), 0.05 - 0.1 / kPi, 1e-15);
  EXPECT_NEAR(ramp.integral(0.3), 2.0 * (0.05 + 0.2), 1e-15);
  EXPECT_NEAR(ramp.slope_after(0.05), 2.0 * 0.5 * kPi / 0.1, 1e-12);
  EXPECT_EQ(TimeFunction::half_cosine_ramp(0.0, 3.0).value(0.0), 3.0);  // at once

  // an expression: its integral by Gauss-Legendre against the closed form
  const TimeFunction e = TimeFunction::expression("0.002 * sin(2 * pi * 5 * t) + t^2");
  double worst = 0.0;
  for (const double t : {0.0, 1e-4, 0.0123, 0.25, 1.7, 3.14159}) {
    const double exact = 0.002 * (1.0 - std::cos(2 * kPi * 5 * t)) / (2 * kPi * 5) + t * t * t / 3;
    worst = std::max(worst, std::fabs(e.integral(t) - exact) / std::max(1.0, std::fabs(exact)));
  }
  std::printf("expression's integral off its closed form by %.2e (relative)\n", worst);
  EXPECT_LT(worst, 1e-14);
  EXPECT_NEAR(e.slope_after(0.0), 0.002 * 2 * kPi * 5, 1e-7);
  EXPECT_THROW(TimeFunction::expression("0.1 * x"), std::invalid_argument);
}

// The integral of an expression at t is the same to the bit whether it is first asked at t or
// after a later time, and whatever the steps between: a restarted run sees the same positions.
TEST(TimeFunction, ExpressionIntegralDoesNotDependOnTheOrderAsked) {
  const TimeFunction forward = TimeFunction::expression("cos(7 * t) * exp(-t)");
  const TimeFunction backward = forward;
  std::vector<double> times;  // past several of the sums kept every 1024 panels (1.024 s)
  for (int k = 0; k <= 400; ++k) times.push_back(k * 9.1e-3);
  std::vector<double> a, b(times.size());
  for (const double t : times) a.push_back(forward.integral(t));
  for (std::size_t k = times.size(); k-- > 0;) b[k] = backward.integral(times[k]);
  for (std::size_t k = 0; k < times.size(); ++k) ASSERT_EQ(a[k], b[k]) << "at t = " << times[k];
  // and in a step's order (its end, then its start), from a fresh copy
  const TimeFunction stepping = TimeFunction::expression("cos(7 * t) * exp(-t)");
  for (std::size_t k = times.size() - 1; k > 0; --k) {
    ASSERT_EQ(stepping.integral(times[k]), a[k]);
    ASSERT_EQ(stepping.integral(times[k - 1]), a[k - 1]);
  }
  // against the closed form of the integral of cos(7t) e^-t: (e^-t (7 sin 7t - cos 7t) + 1) / 50
  const double t = times.back();
  EXPECT_NEAR(a.back(), (std::exp(-t) * (7 * std::sin(7 * t) - std::cos(7 * t)) + 1) / 50, 1e-14);
  // an expression without t is the constant it is
  EXPECT_TRUE(TimeFunction::expression("2 * pi").is_constant());
  EXPECT_EQ(TimeFunction::expression("2 * pi").value(3.0), 2 * kPi);
}

// A `velocity` condition on every node prescribes x velocity 0.1 cos(5 t): the material moves
// with the nodes, by the function's mean over each step, so every particle is at
// x0 + 0.02 sin(5 t) after every step, to 1e-12 m (the value at each step's start instead of
// the mean would be off by dt (v(0) - v(t)) / 2, 4.6e-5 m at 0.3 s).
TEST(TimeFunction, VelocityConditionMovesTheMaterialByTheIntegral) {
  const std::string text = R"yaml(tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1000, youngs_modulus: 1.0e5, poisson_ratio: 0.3}
bodies:
  - {name: block, material: soil, box: {min: [0.3, 0.3], max: [0.6, 0.6]}}
conditions:
  - {name: shake, type: velocity, box_min: [0, 0], box_max: [1, 1],
     velocity_x: "0.1 * cos(5 * t)", velocity_y: 0}
time: {duration: 0.3, dt: 1.0e-3}
)yaml";
  Registry registry;
  auto sim = test::load(YAML::Load(text), "shake.yaml", registry);
  double worst = 0.0;
  int steps = 0;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    const auto& P = sv.particles;
    for (Index p = 0; p < P.count; ++p)
      worst = std::max({worst,
                        std::fabs(P.position[p * 2] -
                                  (P.reference_position[p * 2] + 0.02 * std::sin(5 * sv.time))),
                        std::fabs(P.position[p * 2 + 1] - P.reference_position[p * 2 + 1])});
    ++steps;
  });
  std::printf("shaken block: %d steps, particles off x0 + 0.02 sin(5 t) by %.2e m\n", steps, worst);
  EXPECT_GE(steps, 299);
  EXPECT_LT(worst, 1e-12);
}
