// Contact between MPM bodies (docs/theory.md, "Contact between bodies"): the scenario's
// `contact` pairs slide by Coulomb's law; every other pair stays welded.
//  - A block on an incline (share/scenarios/verification/block_on_incline.yaml, theta = 30 deg,
//    the surface along the grid, gravity tilted): with mu = 0.3 it accelerates at
//    g (sin theta - mu cos theta) within 2 %; with mu = 0.7 > tan theta, gravity ramped over
//    about 30 of the bodies' first periods, it moves less than 0.01 h in 0.5 s.
//  - The same in 3-D.
//  - A block dropped from a gap onto a slab never passes into it, and rests at most 2h - 2 l0
//    (linear) or 2h (GIMP) short of it: how far the two fields' supports reach.
//  - Two disks colliding obliquely with friction (a closed system): total momentum kept to
//    round-off, and each disk's momentum changes by the impulse the contact records, with
//    the opposite sign for the other, to 1e-9 of the largest impulse.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "body_sums.hpp"
#include "support.hpp"
#include "tsuchi/output.hpp"

namespace {

using namespace tsuchi;

constexpr double kG = 9.81;
constexpr double kTheta = 30.0 * 3.14159265358979323846 / 180.0;

struct InclineResult {
  double acceleration = 0.0;   // least-squares slope of the block's v_x over the window [m/s^2]
  double displacement = 0.0;   // the block's largest |x - x0| over the run [m]
  double friction_work = 0.0;  // [J/m]
};

// The block on the incline (2-D: the verification scenario; 3-D: the same extruded along z),
// friction mu, gravity ramped over `ramp` s, run for `duration` s; the block's acceleration
// is fitted over [fit_from, duration].
template <int Dim>
InclineResult run_incline(double mu, double ramp, double duration, double fit_from) {
  YAML::Node s = test::read_yaml("share/scenarios/verification/block_on_incline.yaml");
  s["contact"][0]["friction"] = mu;
  s["conditions"][1]["ramp_time"] = ramp;
  s["time"]["duration"] = duration;
  s.remove("output");
  if (Dim == 3) {
    s["dimension"] = 3;
    s["grid"]["origin"].push_back(0.0);
    s["grid"]["extent"][1] = 0.26;
    s["grid"]["extent"].push_back(0.06);
    s["grid"]["cell_size"] = 0.02;
    s["bodies"][0]["box"]["min"].push_back(0.0);
    s["bodies"][0]["box"]["max"].push_back(0.06);
    s["bodies"][1]["box"]["min"].push_back(0.02);
    s["bodies"][1]["box"]["max"].push_back(0.04);
    s["conditions"][1]["acceleration"].push_back(0.0);
    s["conditions"][0]["velocity_z"] = 0.0;
    YAML::Node sides;
    sides["type"] = "velocity";
    sides["face"] = "z_min";
    sides["velocity_z"] = 0.0;
    s["conditions"].push_back(sides);
    sides["face"] = "z_max";
    s["conditions"].push_back(sides);
  }
  Registry registry;
  auto sim = test::load(s, "verification/block_on_incline.yaml", registry);
  auto& solver = test::as<Dim>(*sim).solver;
  const int block = test::field_of(solver.particles, "block");
  EXPECT_GE(block, 0);
  const double x_axis[Dim] = {1.0};
  const double x0 = test::field_mean(solver.particles, block, x_axis, false);
  test::LineFit fit;
  InclineResult r;
  test::as<Dim>(*sim).run(test::quiet_run(), [&](const Solver<Dim>& sv) {
    const double x = test::field_mean(sv.particles, block, x_axis, false);
    r.displacement = std::max(r.displacement, std::fabs(x - x0));
    if (sv.time >= fit_from) fit.add(sv.time, test::field_mean(sv.particles, block, x_axis, true));
  });
  r.acceleration = fit.slope();
  for (const auto& c : solver.conditions)
    if (c->kind() == ConditionKind::contact) r.friction_work = c->reactions()[Dim];
  return r;
}

TEST(Contact, BlockSlidesDownAnInclineAlongTheGridWithinTwoPercent) {
  const double mu = 0.3;
  const InclineResult r = run_incline<2>(mu, 0.0, 0.3, 0.1);
  const double expected = kG * (std::sin(kTheta) - mu * std::cos(kTheta));
  std::printf("mu %.2f: acceleration %.5f m/s^2 against %.5f (%+.2f %%), friction work %.4f J/m\n",
              mu, r.acceleration, expected, 100.0 * (r.acceleration / expected - 1.0),
              r.friction_work);
  EXPECT_NEAR(r.acceleration, expected, 0.02 * expected);
  EXPECT_GT(r.friction_work, 0.0);
}

TEST(Contact, BlockSticksOnAnInclineWhenFrictionExceedsTheSlope) {
  const double h = 0.01;
  const InclineResult r = run_incline<2>(0.7, 0.2, 0.5, 0.4);
  std::printf("mu 0.70: largest displacement %.3e m (0.01 h = %.1e m)\n", r.displacement, 0.01 * h);
  EXPECT_LT(r.displacement, 0.01 * h);
}

TEST(Contact, BlockSlidesDownAnInclineIn3D) {
  const double mu = 0.3;
  const InclineResult r = run_incline<3>(mu, 0.0, 0.3, 0.1);
  const double expected = kG * (std::sin(kTheta) - mu * std::cos(kTheta));
  std::printf("3-D, mu %.2f: acceleration %.5f m/s^2 against %.5f (%+.2f %%)\n", mu, r.acceleration,
              expected, 100.0 * (r.acceleration / expected - 1.0));
  EXPECT_NEAR(r.acceleration, expected, 0.02 * expected);
}

// A block (2 particles per cell, l0 = h/4) starting a cell above a fixed slab falls on it under
// gravity with damping: the contact meets it where both fields first share a node, before the
// surfaces touch. The gap it rests at is bounded by the shapes' reach; the bodies never overlap.
TEST(Contact, BodiesStartedApartNeverPassThrough) {
  const double h = 0.01, l0 = h / 4;
  for (const std::string shape : {"linear", "gimp"}) {
    const std::string text = R"(tsuchi: 1
grid: {origin: [0, 0], extent: [0.4, 0.3], cell_size: 0.01}
shape_function: )" + shape + R"(
materials:
  - {name: elastic, law: linear_elastic, density: 2000, youngs_modulus: 2.0e7, poisson_ratio: 0.3}
bodies:
  - {name: slab, material: elastic, box: {min: [0, 0], max: [0.4, 0.1]}}
  - {name: block, material: elastic, box: {min: [0.1, 0.11], max: [0.3, 0.21]}}
contact:
  - {bodies: [block, slab], friction: 0.3}
conditions:
  - {name: bottom, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: gravity, type: gravity, acceleration: [0, -9.81]}
  - {name: damping, type: local_damping, coefficient: 0.2}
time: {duration: 0.3}
)";
    Registry registry;
    auto sim = test::load(YAML::Load(text), "gap.yaml", registry);
    auto& solver = test::as<2>(*sim).solver;
    const int block = test::field_of(solver.particles, "block");
    auto gap = [&](const Particles<2>& P) {
      double block_bottom = 1e300, slab_top = -1e300;
      for (Index p = 0; p < P.count; ++p) {
        const double y = P.position[p * 2 + 1];
        if (P.velocity_field[p] == block)
          block_bottom = std::min(block_bottom, y - l0);
        else
          slab_top = std::max(slab_top, y + l0);
      }
      return block_bottom - slab_top;
    };
    double smallest = 1e300;
    test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
      smallest = std::min(smallest, gap(sv.particles));
    });
    const double rest = gap(solver.particles);
    const double reach = shape == "linear" ? 2 * h - 2 * l0 : 2 * h;
    std::printf("%s: from a gap of h, rests at %.3f h (smallest %.3f h; bound %.2f h)\n",
                shape.c_str(), rest / h, smallest / h, reach / h);
    EXPECT_GT(smallest, -0.01 * h) << shape;  // no overlap beyond 1 % of a cell
    EXPECT_LT(rest, reach) << shape;
  }
}

// Two disks colliding off-centre with friction, no boundary touched.
TEST(Contact, CollidingDisksKeepMomentumAndTheContactImpulseIsWhatEachDiskReceives) {
  YAML::Node s = test::read_yaml("share/scenarios/verification/colliding_disks.yaml");
  s["bodies"][1]["velocity"][1] = 0.0;  // oblique: the lower disk also slides past
  s["contact"].push_back(test::contact_entry("lower_left", "upper_right", 0.3));
  s["time"]["duration"] = 2.0;
  s.remove("output");
  Registry registry;
  auto sim = test::load(s, "verification/colliding_disks.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const int a = test::field_of(solver.particles, "lower_left");
  const int b = test::field_of(solver.particles, "upper_right");
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  const Condition<2>* record = nullptr;
  for (const auto& c : solver.conditions)
    if (c->kind() == ConditionKind::contact) record = c.condition.get();
  ASSERT_NE(record, nullptr);
  auto momentum = [&](int f, int d) {
    double p = 0.0;
    for (Index i = 0; i < solver.particles.count; ++i)
      if (f < 0 || solver.particles.velocity_field[i] == f)
        p += solver.particles.mass[i] * solver.particles.velocity[i * 2 + d];
    return p;
  };
  double start[2], before_a[2], before_b[2], time_before = 0.0;
  for (int d = 0; d < 2; ++d) {
    start[d] = momentum(-1, d);
    before_a[d] = momentum(a, d);
    before_b[d] = momentum(b, d);
  }
  double drift = 0.0, largest_impulse = 0.0, misfit = 0.0;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    const double dt = sv.time - time_before;
    time_before = sv.time;
    for (int d = 0; d < 2; ++d) {
      const double impulse = record->reactions()[d] * dt;  // on disk a
      const double pa = momentum(a, d), pb = momentum(b, d);
      largest_impulse = std::max(largest_impulse, std::fabs(impulse));
      misfit = std::max(
          {misfit, std::fabs(pa - before_a[d] - impulse), std::fabs(pb - before_b[d] + impulse)});
      drift = std::max(drift, std::fabs(momentum(-1, d) - start[d]));
      before_a[d] = pa;
      before_b[d] = pb;
    }
  });
  const double friction_work = record->reactions()[2];
  std::printf(
      "disks: momentum drift %.2e kg m/s, largest step impulse %.3e, impulse misfit %.2e (%.1e "
      "of it), friction work %.4e J/m\n",
      drift, largest_impulse, misfit, misfit / largest_impulse, friction_work);
  EXPECT_GT(largest_impulse, 0.0);  // they met
  EXPECT_LT(drift, 1e-12);
  EXPECT_LT(misfit, 1e-9 * largest_impulse);
  EXPECT_GT(friction_work, 0.0);  // they slid on each other
}

}  // namespace
