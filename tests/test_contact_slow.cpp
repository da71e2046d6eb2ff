// The slow checks of contact and rigid bodies (label slow; tests/test_contact.cpp has the fast
// ones):
//  - a block on an incline (share/scenarios/verification/block_on_incline.yaml, theta = 30 deg,
//    the surface along the grid, gravity tilted): with mu = 0.3 it accelerates at
//    g (sin theta - mu cos theta) within 2 %, in 2-D and 3-D; with mu = 0.7 > tan theta,
//    gravity ramped over about 30 of the bodies' first periods, it moves less than 0.01 h in
//    0.5 s;
//  - a block dropped from a gap onto a slab never passes into it, and rests at most 2h - 2 l0
//    (linear) or 2h (GIMP) short of it: how far the two fields' supports reach;
//  - a rigid plate dragged over an elastic block under its own weight
//    (rigid_plate_drag.yaml, mu = 0.3, gravity and drag ramped over 23 periods), in 2-D and
//    3-D: while it slides the friction on it, over 0.35-0.6 s, is mu times the normal force
//    (1 %), the normal force its weight (2 %), and its height changes by less than 0.01 h;
//    pressed by an applied force onto Drucker-Prager sand (rigid_plate_drag_dp.yaml) with mu
//    below the sand's Davis ratio, the same over 0.2-0.5 s;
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
// (the rigid wall's node-row claims made it jump by up to 11.7 % and 2.3 %: issue 16); and in
// issue 18's set-up (strip_footing_rigid_study.yaml) at 8 and 16 cells across B, converging to
// Prandtl's pressure from above.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "body_sums.hpp"
#include "support.hpp"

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
  s["conditions"][1]["amplitude"]["half_cosine_ramp"] = ramp;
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
  r.friction_work = test::condition_named(solver, "contact_block_incline")->reactions()[Dim];
  return r;
}

TEST(ContactSlow, BlockSlidesDownAnInclineAlongTheGridWithinTwoPercent) {
  const double mu = 0.3;
  const InclineResult r = run_incline<2>(mu, 0.0, 0.3, 0.1);
  const double expected = kG * (std::sin(kTheta) - mu * std::cos(kTheta));
  std::printf("mu %.2f: acceleration %.5f m/s^2 against %.5f (%+.2f %%), friction work %.4f J/m\n",
              mu, r.acceleration, expected, 100.0 * (r.acceleration / expected - 1.0),
              r.friction_work);
  EXPECT_NEAR(r.acceleration, expected, 0.02 * expected);
  EXPECT_GT(r.friction_work, 0.0);
}

TEST(ContactSlow, BlockSticksOnAnInclineWhenFrictionExceedsTheSlope) {
  const double h = 0.01;
  const InclineResult r = run_incline<2>(0.7, 0.2, 0.5, 0.4);
  std::printf("mu 0.70: largest displacement %.3e m (0.01 h = %.1e m)\n", r.displacement, 0.01 * h);
  EXPECT_LT(r.displacement, 0.01 * h);
}

TEST(ContactSlow, BlockSlidesDownAnInclineIn3D) {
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
TEST(ContactSlow, BodiesStartedApartNeverPassThrough) {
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

// The plate of `s` dragged with mu = 0.3: from `from` [s] on (loaded, settled and sliding),
// its mean friction / normal is mu (1 %), and the normal force its weight plus `pressed` [N/m]
// (2 %).
template <int Dim>
void drag_plate(YAML::Node s, double from = 0.1, double pressed = 0.0, bool keeps_height = false) {
  Registry registry;
  auto sim = test::load(s, "verification/rigid_plate_drag.yaml", registry);
  auto& solver = test::as<Dim>(*sim).solver;
  const auto* plate = test::condition_named(solver, "plate");
  ASSERT_NE(plate, nullptr);
  const double mu = 0.3,
               weight = static_cast<const RigidBody<Dim>*>(plate)->mass() * 9.81 + pressed;
  const auto* body = static_cast<const RigidBody<Dim>*>(plate);
  double worst_ratio = 0.0, friction_sum = 0.0, normal_sum = 0.0, steps = 0.0;
  double low = INFINITY, high = -INFINITY;
  test::as<Dim>(*sim).run(test::quiet_run(), [&](const Solver<Dim>& sv) {
    if (sv.time < from) return;
    low = std::min(low, body->centroid()[1]);
    high = std::max(high, body->centroid()[1]);
    const double* f = plate->reactions();
    worst_ratio = std::max(worst_ratio, std::fabs(-f[0] / f[1] / mu - 1.0));
    friction_sum -= f[0];
    normal_sum += f[1];
    steps += 1;
  });
  const double normal = normal_sum / steps, ratio = friction_sum / normal_sum;
  std::printf(
      "%d-D plate: mean friction / normal %.5f (mu %.2f, %+.2f %%; single steps within "
      "%.1f %%); normal force %.2f N%s against the weight %.2f (%+.3f %%); its height moved "
      "by %.2e h\n",
      Dim, ratio, mu, 100.0 * (ratio / mu - 1.0), 100.0 * worst_ratio, normal, Dim == 2 ? "/m" : "",
      weight, 100.0 * (normal / weight - 1.0), (high - low) / solver.grid.geometry.cell_size);
  EXPECT_NEAR(ratio, mu, 0.01 * mu);
  EXPECT_NEAR(normal, weight, 0.02 * weight);
  if (keeps_height) {
    EXPECT_LT(high - low, 0.01 * solver.grid.geometry.cell_size);
  }
}

TEST(ContactSlow, PlateDraggedOverABlockFeelsMuTimesItsWeight) {
  YAML::Node s = test::read_yaml("share/scenarios/verification/rigid_plate_drag.yaml");
  s.remove("output");
  drag_plate<2>(s, 0.35, 0.0, true);
}

// Issue 18: the plate pressed by 1000 N/m onto a Drucker-Prager sand layer (phi = 33 deg,
// psi = 0) and dragged with mu = 0.3, below the sand's Davis ratio 0.545: it slides on the
// sand, friction / normal mu over 0.2-0.5 s.
TEST(ContactSlow, PlateDraggedOverDruckerPragerSandFeelsMuBelowTheDavisRatio) {
  YAML::Node s = test::read_yaml("share/scenarios/verification/rigid_plate_drag_dp.yaml");
  s.remove("output");
  drag_plate<2>(s, 0.2, 1000.0);
}

TEST(ContactSlow, PlateDraggedOverABlockIn3D) {
  YAML::Node s = test::read_yaml("share/scenarios/verification/rigid_plate_drag.yaml");
  s.remove("output");
  s["dimension"] = 3;
  s["grid"]["origin"].push_back(0.0);
  s["grid"]["extent"].push_back(0.1);
  s["grid"]["cell_size"] = 0.02;
  s["bodies"][0]["box"]["min"].push_back(0.0);
  s["bodies"][0]["box"]["max"].push_back(0.1);
  s["bodies"][1]["box"]["min"].push_back(0.02);  // 3 cells wide, a block cell each side
  s["bodies"][1]["box"]["max"].push_back(0.08);
  s["bodies"][1]["box"]["max"][1] = 0.14;  // 2 cells thick
  YAML::Node hold;                         // x driven
  for (const char* h : {"z", "rotation_x", "rotation_y", "rotation_z"}) hold.push_back(h);
  s["bodies"][1]["rigid"]["hold"] = hold;
  s["conditions"][0]["velocity_z"] = 0.0;
  s["conditions"][1]["acceleration"].push_back(0.0);
  drag_plate<3>(s, 0.35, 0.0, true);
}

TEST(ContactSlow, BlockSlidesDownAnInclineCutAcrossTheGridWithinFivePercent) {
  const double g = kG, theta = kTheta, mu = 0.3;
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
  const double g = kG, theta = kTheta;
  YAML::Node s = test::read_yaml("share/scenarios/verification/rigid_disk_rolling.yaml");
  s["grid"]["cell_size"] = 0.005;
  s.remove("output");
  Registry registry;
  auto sim = test::load(s, "verification/rigid_disk_rolling.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const auto* disk = static_cast<const RigidBody<2>*>(test::condition_named(solver, "disk"));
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
    const Condition<2>* footing = test::condition_named(solver, "footing");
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

// Issue 18: the rigid footing of strip_footing_rigid_study.yaml (weightless Tresca soil,
// E / c_u = 300, uGIMP with the nodal average, 2.5 B x 3 B) at 8 and 16 cells across B,
// smooth: the pressure over s/B = 0.05-0.10 lies above Prandtl's (2 + pi) c_u and comes down
// towards it with the cell, the error at 16 cells below 0.7 of that at 8. (Measured 18.1 %
// and 10.8 %; 32 cells, too slow for a test, gives 6.4 %: docs/validation.md.)
TEST(ContactSlow, RigidFootingConvergesToPrandtlFromAbove) {
  const double qu = (2.0 + 3.14159265358979323846) * 10000.0, half_width = 0.5, B = 1.0;
  double error[2] = {};
  for (const int cells : {8, 16}) {
    const double h = B / cells;
    YAML::Node s = test::read_yaml("share/scenarios/verification/strip_footing_rigid_study.yaml");
    s["grid"]["cell_size"] = h;
    s["grid"]["extent"][1] = 3.0 + 2 * h;
    s["bodies"][1]["box"]["max"][1] = 3.0 + 2 * h;  // two cells thick
    s.remove("output");
    Registry registry;
    auto sim = test::load(s, "verification/strip_footing_rigid_study.yaml", registry);
    auto& solver = test::as<2>(*sim).solver;
    const auto* footing =
        static_cast<const RigidBody<2>*>(test::condition_named(solver, "footing"));
    ASSERT_NE(footing, nullptr);
    const double start = footing->centroid()[1];
    double sum = 0.0, count = 0.0;
    test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>&) {
      const double settlement = (start - footing->centroid()[1]) / B;
      if (settlement < 0.05 || settlement > 0.10) return;
      sum += footing->reactions()[1] / half_width;
      count += 1;
    });
    ASSERT_GT(count, 0.0);
    error[cells == 16] = sum / count / qu - 1.0;
    std::printf("rigid footing, %d cells across B: q / q_u over s/B = 0.05-0.10 = %.4f\n", cells,
                sum / count / qu);
  }
  EXPECT_GT(error[1], 0.0);
  EXPECT_LT(error[1], 0.7 * error[0]);
}

}  // namespace
