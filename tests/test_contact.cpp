// Contact and rigid bodies, the fast checks (docs/theory.md, "Contact between bodies" and
// "Rigid bodies"); the slow ones, which run each model for a few thousand steps, are in
// tests/test_contact_slow.cpp.
//  - Two disks colliding off-centre with friction (a closed system): total momentum kept to
//    round-off, and each disk's momentum changes by the impulse the contact records, with the
//    opposite sign for the other, to 1e-9 of the largest impulse.
//  - A free rigid disk colliding with an elastic one (no boundary, no gravity): total momentum
//    kept to round-off, and the rigid disk's momentum changes by the impulse it records; the
//    same with a free and a driven rigid disk striking an elastic one from both sides at once.
//  - A rigid body spun at a held rate, in 2-D and 3-D: after 0.25 s its particles are where
//    the rotation by the rate times the time puts them (1e-9 m), and the body's recorded
//    rotation is that angle.
//  - A rigid body driven by velocity, displacement and rotation tables (2-D, 3-D): where the
//    tables put it at every step, to 1e-12; a free one under a force and moment at its
//    centroid: the box's mass and inertia, and the exact symplectic-Euler motion; a 3-D box
//    with a held rotation keeps the free rotations' angular momentum and energy.
//  - A free rigid plate resting frictionlessly on an elastic layer under gravity (ramped):
//    it settles as the layer's one-dimensional compression says and then stays where it is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "body_sums.hpp"
#include "support.hpp"
#include "tsuchi/time_table.hpp"

namespace {

using namespace tsuchi;

// The particles' total momentum along axis d (2-D) [kg m/s per m].
double total_momentum(const Particles<2>& P, int d) {
  double p = 0.0;
  for (Index i = 0; i < P.count; ++i) p += P.mass[i] * P.velocity[i * 2 + d];
  return p;
}

// Two disks colliding off-centre with friction, no boundary touched.
TEST(Contact, CollidingDisksKeepMomentumAndTheContactImpulseIsWhatEachDiskReceives) {
  const YAML::Node s = test::disks_in_contact();
  Registry registry;
  auto sim = test::load(s, "verification/colliding_disks.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const int a = test::field_of(solver.particles, "lower_left");
  const int b = test::field_of(solver.particles, "upper_right");
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  const Condition<2>* record = test::condition_named(solver, "contact_lower_left_upper_right");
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

TEST(RigidBody, FreeRigidDiskCollidingWithAnElasticOneKeepsMomentum) {
  YAML::Node s = test::disks_in_contact();  // off-centre: the rigid disk turns
  YAML::Node steel;
  steel["name"] = "steel";
  steel["law"] = "linear_elastic";
  steel["density"] = 3000;
  steel["youngs_modulus"] = 1000;
  steel["poisson_ratio"] = 0.3;
  s["materials"].push_back(steel);
  s["bodies"][0]["material"] = "steel";
  s["bodies"][0]["rigid"] = YAML::Node(YAML::NodeType::Map);
  Registry registry;
  auto sim = test::load(s, "verification/colliding_disks.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const auto* disk = static_cast<const RigidBody<2>*>(test::condition_named(solver, "lower_left"));
  ASSERT_NE(disk, nullptr);
  auto momentum = [&](int d) { return total_momentum(solver.particles, d); };
  const double start[2] = {momentum(0), momentum(1)};
  double drift = 0.0, misfit = 0.0, largest = 0.0, time_before = 0.0;
  double before[2] = {disk->mass() * disk->velocity()[0], disk->mass() * disk->velocity()[1]};
  double spin = 0.0;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    const double dt = sv.time - time_before;
    time_before = sv.time;
    for (int d = 0; d < 2; ++d) {
      const double impulse = disk->reactions()[d] * dt;
      const double p = disk->mass() * disk->velocity()[d];
      largest = std::max(largest, std::fabs(impulse));
      misfit = std::max(misfit, std::fabs(p - before[d] - impulse));
      drift = std::max(drift, std::fabs(momentum(d) - start[d]));
      before[d] = p;
    }
    spin = std::max(spin, std::fabs(disk->angular_velocity()[0]));
  });
  std::printf(
      "rigid disk: momentum drift %.2e kg m/s, impulse misfit %.2e of the largest "
      "step impulse %.3e, largest spin %.3f rad/s\n",
      drift, misfit / largest, largest, spin);
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(drift, 1e-12);
  EXPECT_LT(misfit, 1e-9 * largest);
  EXPECT_GT(spin, 0.0);  // friction turned it
}

// A free rigid disk and a driven one (held at its velocity) striking an elastic disk from both
// sides at once, off-centre, with friction (no boundary, no gravity): the contacts settle the
// free disk's velocity while the driven one's is fixed. In every step the free disk's momentum
// changes by the impulse it records, and the momentum of all the rest (the elastic disk and
// the free one; the driven disk's is constant) by minus the impulse the driven disk records,
// to 1e-9 of the largest. (A body that had settled, as a held one always has, kept booking its
// impulses on the other's further passes before: the driven disk recorded a multiple of what
// it gave the material.)
TEST(RigidBody, AFreeAndADrivenRigidDiskStrikingAnElasticOneTogetherKeepTheirImpulses) {
  const YAML::Node s = YAML::Load(R"(tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.05}
materials:
  - {name: soft, law: linear_elastic, density: 1000, youngs_modulus: 1000, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 3000, youngs_modulus: 1000, poisson_ratio: 0.3}
bodies:
  - {name: target, material: soft, circle: {centre: [0.5, 0.5], radius: 0.2}}
  - {name: free, material: steel, circle: {centre: [0.15, 0.56], radius: 0.1},
     velocity: [0.1, 0], rigid: {}}
  - {name: driven, material: steel, circle: {centre: [0.8, 0.42], radius: 0.08},
     velocity: [-0.1, 0.01], rigid: {hold: [x, y, rotation]}}
contact:
  - {bodies: [free, target], friction: 0.3}
  - {bodies: [driven, target], friction: 0.3}
time: {duration: 0.8}
)");
  Registry registry;
  auto sim = test::load(s, "rigid_disks.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const auto* free = static_cast<const RigidBody<2>*>(test::condition_named(solver, "free"));
  const auto* driven = static_cast<const RigidBody<2>*>(test::condition_named(solver, "driven"));
  ASSERT_NE(free, nullptr);
  ASSERT_NE(driven, nullptr);
  auto momentum = [&](int d) { return total_momentum(solver.particles, d); };
  double total[2] = {momentum(0), momentum(1)};
  double own[2] = {free->mass() * free->velocity()[0], free->mass() * free->velocity()[1]};
  double misfit = 0.0, largest = 0.0, time_before = 0.0;
  int both = 0;  // steps in which both disks took an impulse
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    const double dt = sv.time - time_before;
    time_before = sv.time;
    bool touching[2] = {false, false};
    for (int d = 0; d < 2; ++d) {
      const double on_free = free->reactions()[d] * dt, on_driven = driven->reactions()[d] * dt;
      touching[0] = touching[0] || on_free != 0.0;
      touching[1] = touching[1] || on_driven != 0.0;
      const double p = free->mass() * free->velocity()[d], all = momentum(d);
      largest = std::max({largest, std::fabs(on_free), std::fabs(on_driven)});
      misfit = std::max(
          {misfit, std::fabs(p - own[d] - on_free), std::fabs(all - total[d] + on_driven)});
      own[d] = p;
      total[d] = all;
    }
    both += touching[0] && touching[1];
  });
  std::printf(
      "free and driven rigid disks: %d steps with both in contact, impulse misfit %.2e of the "
      "largest step impulse %.3e; contact passes per step %.3f\n",
      both, misfit / largest, largest,
      static_cast<double>(solver.rigid_contact_passes()) / static_cast<double>(solver.step));
  EXPECT_GT(both, 10);
  EXPECT_LT(misfit, 1e-9 * largest);
}

// A rigid square (cube) with an elastic block far from it, no gravity, a fixed step: the
// scenario text with the square's `rigid:` block given.
template <int Dim>
std::string lone_square(const std::string& rigid, double duration) {
  const std::string text = Dim == 2 ? R"(tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.05}
materials:
  - {name: soil, law: linear_elastic, density: 1000, youngs_modulus: 1.0e4, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 1000, youngs_modulus: 1.0e4, poisson_ratio: 0.3}
bodies:
  - {name: block, material: soil, box: {min: [0.85, 0.85], max: [0.95, 0.95]}}
  - {name: square, material: steel, box: {min: [0.3, 0.3], max: [0.5, 0.5]}, rigid: RIGID}
time: {duration: DURATION, dt: 1.0e-3}
)"
                                    : R"(tsuchi: 1
dimension: 3
grid: {origin: [0, 0, 0], extent: [1, 1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1000, youngs_modulus: 1.0e4, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 1000, youngs_modulus: 1.0e4, poisson_ratio: 0.3}
bodies:
  - {name: block, material: soil, box: {min: [0.8, 0.8, 0.8], max: [0.9, 0.9, 0.9]}}
  - {name: square, material: steel, box: {min: [0.3, 0.3, 0.3], max: [0.5, 0.5, 0.5]}, rigid: RIGID}
time: {duration: DURATION, dt: 1.0e-3}
)";
  return test::replace(test::replace(text, "RIGID", rigid), "DURATION", std::to_string(duration));
}

// A rigid square spun about its centre at a held rate, an elastic block far from it.
template <int Dim>
void spin(double rate) {
  const std::string text = lone_square<Dim>(
      Dim == 2 ? "{hold: [x, y, rotation], angular_velocity: " + std::to_string(rate) + "}"
               : "{hold: [x, y, z, rotation_x, rotation_y, rotation_z], angular_velocity: [0, 0, " +
                     std::to_string(rate) + "]}",
      0.25);
  Registry registry;
  auto sim = test::load(YAML::Load(text), "spin.yaml", registry);
  auto& solver = test::as<Dim>(*sim).solver;
  test::as<Dim>(*sim).run(test::quiet_run());
  const auto* square = test::condition_named(solver, "square");
  const double angle = rate * solver.time;
  const double recorded = square->reactions()[Dim == 2 ? 2 * Dim + 1 : 2 * Dim + 3 + 2];
  const double c = std::cos(angle), sn = std::sin(angle);
  double worst = 0.0;
  const auto& P = solver.particles;
  for (Index p = 0; p < P.count; ++p) {
    if (P.reference_position[p * Dim] > 0.6) continue;  // the block
    const double rx = P.reference_position[p * Dim] - 0.4;
    const double ry = P.reference_position[p * Dim + 1] - 0.4;
    worst = std::max({worst, std::fabs(P.position[p * Dim] - (0.4 + c * rx - sn * ry)),
                      std::fabs(P.position[p * Dim + 1] - (0.4 + sn * rx + c * ry))});
  }
  std::printf("%d-D spin: rotation %.12f against %.12f rad; particles off by %.2e m\n", Dim,
              recorded, angle, worst);
  EXPECT_NEAR(recorded, angle, 1e-9);
  EXPECT_LT(worst, 1e-9);
}

TEST(RigidBody, SpunBodyStaysRigidAndTurnsByRateTimesTime) {
  spin<2>(2.0);
  spin<3>(2.0);
}

// Issue 18: a rigid body driven by tables. Over 0.3 s (past the tables' end) the centroid is
// where the tables' displacement puts it at every step, x by a displacement table, y by the
// integral of a velocity table, the rotation by its angle table (2-D) or the integral of an
// angular-velocity table about z (3-D), to 1e-12; its particles turn with it (1e-12 m).
template <int Dim>
void driven_by_tables() {
  const std::string rotation = Dim == 2
                                   ? "rotation: {time: [0, 0.1, 0.2], value: [0, 0.3, 0.2]}"
                                   : "angular_velocity_z: {time: [0, 0.1, 0.2], value: [1, 4, -2]}";
  const std::string rigid =
      "{drive: {displacement_x: {time: [0, 0.1, 0.2], value: [0, 0.02, -0.01]}, "
      "velocity_y: {time: [0, 0.1, 0.2], value: [0.1, -0.2, 0.3]}, " +
      rotation + "}}";
  Registry registry;
  auto sim = test::load(YAML::Load(lone_square<Dim>(rigid, 0.3)), "driven.yaml", registry);
  auto& solver = test::as<Dim>(*sim).solver;
  const auto* square = test::condition_named(solver, "square");
  ASSERT_NE(square, nullptr);
  const TimeTable ux({0, 0.1, 0.2}, {0, 0.02, -0.01}), vy({0, 0.1, 0.2}, {0.1, -0.2, 0.3});
  const TimeTable turn =
      Dim == 2 ? TimeTable({0, 0.1, 0.2}, {0, 0.3, 0.2}) : TimeTable({0, 0.1, 0.2}, {1, 4, -2});
  double worst = 0.0, worst_particle = 0.0;
  int steps = 0;
  test::as<Dim>(*sim).run(test::quiet_run(), [&](const Solver<Dim>& sv) {
    const double t = sv.time;
    const double* v = square->reactions();
    const double angle = Dim == 2 ? turn.value(t) : turn.integral(t);
    const double* at = v + Dim + (Dim == 2 ? 1 : 3);  // position, then rotation
    worst = std::max({worst, std::fabs(at[0] - (0.4 + ux.value(t))),
                      std::fabs(at[1] - (0.4 + vy.integral(t))),
                      std::fabs(at[Dim + (Dim == 2 ? 0 : 2)] - angle)});
    const double c = std::cos(angle), sn = std::sin(angle);
    const auto& P = sv.particles;
    for (Index p = 0; p < P.count; ++p) {
      if (P.reference_position[p * Dim] > 0.6) continue;  // the block
      const double rx = P.reference_position[p * Dim] - 0.4;
      const double ry = P.reference_position[p * Dim + 1] - 0.4;
      worst_particle =
          std::max({worst_particle, std::fabs(P.position[p * Dim] - (at[0] + c * rx - sn * ry)),
                    std::fabs(P.position[p * Dim + 1] - (at[1] + sn * rx + c * ry))});
    }
    ++steps;
  });
  std::printf("%d-D driven: %d steps; centroid and rotation off by %.2e, particles by %.2e m\n",
              Dim, steps, worst, worst_particle);
  EXPECT_GE(steps, 299);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_particle, 1e-12);
}

TEST(RigidBody, DrivenBodyIsWhereItsTablesPutIt) {
  driven_by_tables<2>();
  driven_by_tables<3>();
}

// Issue 20 (time functions): the same body driven by expressions in t, x by its displacement
// 0.02 sin(10 t), y by its velocity 0.1 cos(5 t) (whose integral, by 8-point Gauss-Legendre on
// 1 ms panels, is 0.02 sin(5 t)): the centroid is where the closed forms put it at every step,
// to 1e-12 m over 300 steps.
template <int Dim>
void driven_by_expressions() {
  const std::string rigid =
      "{hold: [" + std::string(Dim == 2 ? "rotation" : "rotation_x, rotation_y, rotation_z") +
      "], drive: {displacement_x: \"0.02 * sin(10 * t)\", velocity_y: \"0.1 * cos(5 * t)\"}}";
  Registry registry;
  auto sim = test::load(YAML::Load(lone_square<Dim>(rigid, 0.3)), "driven.yaml", registry);
  auto& solver = test::as<Dim>(*sim).solver;
  const auto* square = test::condition_named(solver, "square");
  ASSERT_NE(square, nullptr);
  double worst = 0.0;
  int steps = 0;
  test::as<Dim>(*sim).run(test::quiet_run(), [&](const Solver<Dim>& sv) {
    const double t = sv.time;
    const double* at = square->reactions() + Dim + (Dim == 2 ? 1 : 3);  // the position
    worst = std::max({worst, std::fabs(at[0] - (0.4 + 0.02 * std::sin(10.0 * t))),
                      std::fabs(at[1] - (0.4 + 0.02 * std::sin(5.0 * t)))});
    ++steps;
  });
  std::printf("%d-D driven by expressions: %d steps; centroid off by %.2e m\n", Dim, steps, worst);
  EXPECT_GE(steps, 299);
  EXPECT_LT(worst, 1e-12);
}

TEST(RigidBody, DrivenBodyIsWhereItsExpressionsPutIt) {
  driven_by_expressions<2>();
  driven_by_expressions<3>();
}

// Issue 18: a free rigid square (cube) under a force and a moment at its centroid, nothing
// else on it. Its inertia from its particles is the box's, m (a^2 + b^2) / 12 (m a^2 / 6 for
// the cube); symplectic Euler at a fixed step gives x_n = x_0 + (F / m) dt^2 n (n + 1) / 2 and
// the angle (M / I) dt^2 n (n + 1) / 2 exactly, checked to 1e-12 of the travel. Ramped over
// 0.1 s (half-cosine, midpoint in each step), the velocity at 0.2 s is (F / m)(t - T / 2) to
// 1e-6 of it.
template <int Dim>
void pushed_and_turned() {
  const std::string force = Dim == 2 ? "[4, -2]" : "[4, -2, 1]";
  const std::string moment = Dim == 2 ? "0.5" : "[0, 0, 0.5]";
  const double side = 0.2, m = 1000.0 * std::pow(side, Dim);
  const double I = Dim == 2 ? m * 2.0 * side * side / 12.0 : m * side * side / 6.0;
  const double F[3] = {4.0, -2.0, 1.0}, M = 0.5, dt = 1e-3;
  for (const double ramp : {0.0, 0.1}) {
    const std::string rigid = "{force: " + force + ", moment: " + moment +
                              ", amplitude: {half_cosine_ramp: " + std::to_string(ramp) + "}}";
    Registry registry;
    auto sim = test::load(YAML::Load(lone_square<Dim>(rigid, 0.2)), "pushed.yaml", registry);
    auto& solver = test::as<Dim>(*sim).solver;
    const auto* square =
        static_cast<const RigidBody<Dim>*>(test::condition_named(solver, "square"));
    ASSERT_NE(square, nullptr);
    test::as<Dim>(*sim).run(test::quiet_run());
    EXPECT_NEAR(square->mass(), m, 1e-12 * m);
    const double n = std::round(solver.time / dt), t = solver.time;
    const double* at = square->reactions() + Dim + (Dim == 2 ? 1 : 3);
    if (ramp == 0.0) {
      const double travel = dt * dt * n * (n + 1.0) / 2.0;
      for (int d = 0; d < Dim; ++d)
        EXPECT_NEAR(at[d], 0.4 + F[d] / m * travel, 1e-12 * std::fabs(F[d] / m * travel)) << d;
      EXPECT_NEAR(at[Dim + (Dim == 2 ? 0 : 2)], M / I * travel, 1e-12 * (M / I * travel));
      std::printf("%d-D pushed: %g steps, x %.15f (%.15f), angle %.15f (%.15f)\n", Dim, n, at[0],
                  0.4 + F[0] / m * travel, at[Dim + (Dim == 2 ? 0 : 2)], M / I * travel);
    } else {
      for (int d = 0; d < Dim; ++d) {
        const double v = F[d] / m * (t - ramp / 2.0);
        EXPECT_NEAR(square->velocity()[d], v, 1e-6 * std::fabs(v)) << d;
      }
      const double w = M / I * (t - ramp / 2.0);
      EXPECT_NEAR(square->angular_velocity()[Dim == 2 ? 0 : 2], w, 1e-6 * w);
    }
  }
}

TEST(RigidBody, FreeBodyAcceleratesByTheForceAndMomentAppliedToIt) {
  pushed_and_turned<2>();
  pushed_and_turned<3>();
}

// A 3-D box of three different sides turning freely about x and y with its rotation about z
// held (at rate 0), nothing else on it: the held rotation's constraint moment acts about z
// alone and does no work, so the world angular momentum's x and y components and the kinetic
// energy of rotation are kept. The body turns about an axis that is not principal, so its
// world inertia R I0 R^T couples the held rotation to the free ones: the free rotations must
// solve the free block of I (I_ff dw_f = b_f), not the whole of I with the held part dropped.
// Over 0.5 s (1.1 rad) at a fixed step of 1e-4 s, L_x, L_y and the energy are kept to 1e-4
// (measured 2e-5 and 5e-6: the step's first-order error); dropping the held part of the whole
// solve instead (the error this test was written for) breaks them by 3.6e-2 and 4.8e-2.
TEST(RigidBody, AHeldRotationLeavesTheFreeOnesTheirMomentumAndEnergy) {
  const std::string text = test::replace(
      lone_square<3>("{hold: [x, y, z, rotation_z], angular_velocity: [2, 1, 0]}", 0.5),
      "box: {min: [0.3, 0.3, 0.3], max: [0.5, 0.5, 0.5]}",
      "box: {min: [0.25, 0.3, 0.35], max: [0.55, 0.5, 0.45]}");
  Registry registry;
  auto sim = test::load(YAML::Load(test::replace(text, "dt: 1.0e-3", "dt: 1.0e-4")), "held.yaml",
                        registry);
  auto& solver = test::as<3>(*sim).solver;
  const auto* box = static_cast<const RigidBody<3>*>(test::condition_named(solver, "square"));
  ASSERT_NE(box, nullptr);
  const double m = box->mass(), a = 0.3, b = 0.2, c = 0.1;
  const double I0[3] = {m * (b * b + c * c) / 12.0, m * (a * a + c * c) / 12.0,
                        m * (a * a + b * b) / 12.0};
  // L = R I0 R^T w and 2 E = w . L, R from the recorded rotation vector (Rodrigues)
  auto momentum_and_energy = [&](double(&L)[3], double& energy) {
    const double* rv = box->reactions() + 3 + 3 + 3;  // force, moment, position, rotation
    const double angle = std::sqrt(rv[0] * rv[0] + rv[1] * rv[1] + rv[2] * rv[2]);
    double k[3] = {0.0, 0.0, 0.0}, R[3][3];
    if (angle > 0.0)
      for (int i = 0; i < 3; ++i) k[i] = rv[i] / angle;
    const double cs = std::cos(angle), sn = std::sin(angle);
    const double K[3][3] = {{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        R[i][j] = (i == j ? cs : 0.0) + sn * K[i][j] + (1.0 - cs) * k[i] * k[j];
    const auto& w = box->angular_velocity();
    double body[3];  // R^T w, then I0 R^T w
    for (int i = 0; i < 3; ++i)
      body[i] = I0[i] * (R[0][i] * w[0] + R[1][i] * w[1] + R[2][i] * w[2]);
    energy = 0.0;
    for (int i = 0; i < 3; ++i) {
      L[i] = R[i][0] * body[0] + R[i][1] * body[1] + R[i][2] * body[2];
      energy += 0.5 * w[i] * L[i];
    }
  };
  const double L0[3] = {I0[0] * 2.0, I0[1] * 1.0, 0.0};
  const double E0 = 0.5 * (I0[0] * 4.0 + I0[1] * 1.0), scale = std::hypot(L0[0], L0[1]);
  double worst_L = 0.0, worst_E = 0.0, largest_rz = 0.0;
  test::as<3>(*sim).run(test::quiet_run(), [&](const Solver<3>&) {
    double L[3], E;
    momentum_and_energy(L, E);
    worst_L = std::max({worst_L, std::fabs(L[0] - L0[0]), std::fabs(L[1] - L0[1])});
    worst_E = std::max(worst_E, std::fabs(E - E0));
    largest_rz = std::max(largest_rz, std::fabs(box->angular_velocity()[2]));
  });
  std::printf("held rotation_z: L_x, L_y kept to %.2e, energy to %.2e (relative); w_z %.1e\n",
              worst_L / scale, worst_E / E0, largest_rz);
  EXPECT_EQ(largest_rz, 0.0);
  EXPECT_LT(worst_L, 1e-4 * scale);
  EXPECT_LT(worst_E, 1e-4 * E0);
}

// A free rigid plate resting on an elastic layer: rigid_plate_drag.yaml's plate (0.02 m thick)
// lying frictionless on the layer, x and rotation held, y free, gravity ramped over 0.15 s.
// `width` is the plate's; the layer is 0.6 m wide under the 0.2 m plate, or as wide as the
// plate between rollers (one-dimensional compression). Returns the plate's mean settlement
// over 0.2-0.45 s and writes the largest change of its height over that window (drift) and
// its mean contact force against its weight (force_error, relative).
double rested_plate(double width, double plate_density, const char* transfer, double& drift,
                    double& force_error) {
  YAML::Node s = test::read_yaml("share/scenarios/verification/rigid_plate_drag.yaml");
  s.remove("output");
  s["time"]["duration"] = 0.45;
  s["velocity_transfer"] = YAML::Load(transfer);
  s["contact"][0]["friction"] = 0.0;
  s["materials"][1]["density"] = plate_density;
  YAML::Node rigid;
  rigid["hold"].push_back("x");
  rigid["hold"].push_back("rotation");
  s["bodies"][1]["rigid"] = rigid;
  const bool layer = width > 0.0;
  if (layer) {  // the layer as wide as the plate, rollers at both ends
    s["grid"]["extent"][0] = width;
    s["bodies"][0]["box"]["max"][0] = width;
    s["bodies"][1]["box"]["min"][0] = 0.0;
    s["bodies"][1]["box"]["max"][0] = width;
    for (const char* face : {"x_min", "x_max"}) {
      YAML::Node roller;
      roller["type"] = "velocity";
      roller["face"] = face;
      roller["velocity_x"] = 0.0;
      s["conditions"].push_back(roller);
    }
  } else {  // the block wider than the grid's edge cells
    s["grid"]["origin"][0] = -0.05;
    s["grid"]["extent"][0] = 0.7;
  }
  Registry registry;
  auto sim = test::load(s, "verification/rigid_plate_drag.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const auto* plate = static_cast<const RigidBody<2>*>(test::condition_named(solver, "plate"));
  EXPECT_NE(plate, nullptr);
  if (!plate) return 0.0;
  const double y0 = plate->centroid()[1], weight = plate->mass() * 9.81;
  double low = INFINITY, high = -INFINITY, sum = 0.0, force = 0.0, steps = 0.0;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    if (sv.time < 0.2) return;
    const double y = plate->centroid()[1];
    low = std::min(low, y);
    high = std::max(high, y);
    sum += y0 - y;
    force += plate->reactions()[1];
    steps += 1.0;
  });
  drift = high - low;
  force_error = force / steps / weight - 1.0;
  std::printf(
      "  contact passes per step %.3f\n",
      static_cast<double>(solver.rigid_contact_passes()) / static_cast<double>(solver.step));
  return sum / steps;
}

// The plate takes the impulses of the material it stops, and the material the plate's
// velocity at the step's end (RigidBody::settled, retry). With the plate's velocity before the
// impulses, V* = V - g dt, the soil under it sank away from it by g dt every step: under PIC
// the 0.2 m plate on the 0.2 m layer rose 0.057 mm over 0.2-0.6 s (0.0057 h), and under FLIP
// the plate on the wider block rose 0.30 mm in 0.5 s. Now, after the ramp:
//  - on the layer between rollers (PIC), the settlement is the layer's one-dimensional
//    compression, q H / M + rho g H^2 / (2 M), M = E (1 - nu) / ((1 + nu)(1 - 2 nu)), within
//    1 % (measured -0.15 %), and the plate's height changes by less than 1e-4 h over 0.25 s
//    (measured 1.4e-7 m);
//  - a light plate (the soil's density: 8 kg/m on 2 kg/m of soil at its nodes, the
//    iteration's hard case) stays put too, its contact force its weight within 0.1 %;
//  - on the wider block under FLIP, the plate stays put to 1e-4 h.
TEST(RigidBody, PlateRestingOnAnElasticLayerSettlesAsTheLayerSaysAndStays) {
  const double h = 0.01, H = 0.1, E = 2.0e7, nu = 0.3, rho = 2000.0, g = 9.81;
  const double M = E * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu));
  const double q = 50000.0 * 0.02 * g;  // the plate's weight per unit width [Pa]
  const double expected = q * H / M + rho * g * H * H / (2.0 * M);
  double drift = 0.0, force_error = 0.0;
  const double settlement = rested_plate(0.2, 50000.0, "{scheme: pic}", drift, force_error);
  std::printf(
      "plate on a layer (PIC): settlement %.5e m against %.5e (%+.2f %%), drift %.1e m, force "
      "%+.3f %% of the weight\n",
      settlement, expected, 100.0 * (settlement / expected - 1.0), drift, 100.0 * force_error);
  EXPECT_NEAR(settlement, expected, 0.01 * expected);
  EXPECT_LT(drift, 1e-4 * h);
  EXPECT_NEAR(force_error, 0.0, 1e-3);

  rested_plate(0.2, rho, "{scheme: pic}", drift, force_error);
  std::printf("light plate on a layer (PIC): drift %.1e m, force %+.3f %% of the weight\n", drift,
              100.0 * force_error);
  EXPECT_LT(drift, 1e-4 * h);
  EXPECT_NEAR(force_error, 0.0, 1e-3);

  rested_plate(0.0, 50000.0, "{scheme: flip}", drift, force_error);
  std::printf("plate on a wider block (FLIP): drift %.1e m, force %+.3f %% of the weight\n", drift,
              100.0 * force_error);
  EXPECT_LT(drift, 1e-4 * h);
  EXPECT_NEAR(force_error, 0.0, 1e-3);
}

}  // namespace
