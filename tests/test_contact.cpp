// Contact and rigid bodies, the fast checks (docs/theory.md, "Contact between bodies" and
// "Rigid bodies"); the slow ones, which run each model for a few thousand steps, are in
// tests/test_contact_slow.cpp.
//  - Two disks colliding off-centre with friction (a closed system): total momentum kept to
//    round-off, and each disk's momentum changes by the impulse the contact records, with the
//    opposite sign for the other, to 1e-9 of the largest impulse.
//  - A free rigid disk colliding with an elastic one (no boundary, no gravity): total momentum
//    kept to round-off, and the rigid disk's momentum changes by the impulse it records.
//  - A rigid body spun at a held rate, in 2-D and 3-D: after 0.25 s its particles are where
//    the rotation by the rate times the time puts them (1e-9 m), and the body's recorded
//    rotation is that angle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "body_sums.hpp"
#include "support.hpp"

namespace {

using namespace tsuchi;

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
  auto momentum = [&](int d) {
    double p = 0.0;
    for (Index i = 0; i < solver.particles.count; ++i)
      p += solver.particles.mass[i] * solver.particles.velocity[i * 2 + d];
    return p;
  };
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

// A rigid square spun about its centre at a held rate, an elastic block far from it.
template <int Dim>
void spin(double rate) {
  std::string text = Dim == 2 ? R"(tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.05}
materials:
  - {name: soil, law: linear_elastic, density: 1000, youngs_modulus: 1.0e4, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 1000, youngs_modulus: 1.0e4, poisson_ratio: 0.3}
bodies:
  - {name: block, material: soil, box: {min: [0.8, 0.8], max: [0.9, 0.9]}}
  - name: square
    material: steel
    box: {min: [0.3, 0.3], max: [0.5, 0.5]}
    rigid: {hold: [x, y, rotation], angular_velocity: RATE}
time: {duration: 0.25}
)"
                              : R"(tsuchi: 1
dimension: 3
grid: {origin: [0, 0, 0], extent: [1, 1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1000, youngs_modulus: 1.0e4, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 1000, youngs_modulus: 1.0e4, poisson_ratio: 0.3}
bodies:
  - {name: block, material: soil, box: {min: [0.8, 0.8, 0.8], max: [0.9, 0.9, 0.9]}}
  - name: square
    material: steel
    box: {min: [0.3, 0.3, 0.3], max: [0.5, 0.5, 0.5]}
    rigid: {hold: [x, y, z, rotation_x, rotation_y, rotation_z], angular_velocity: [0, 0, RATE]}
time: {duration: 0.25}
)";
  text = test::replace(text, "RATE", std::to_string(rate));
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

}  // namespace
