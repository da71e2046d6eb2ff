// Rigid bodies (docs/theory.md, "Rigid bodies"):
//  - a rigid plate dragged over an elastic block under its own weight
//    (share/scenarios/verification/rigid_plate_drag.yaml, mu = 0.3), in 2-D and 3-D: while it
//    slides the friction on it, over 0.1-0.2 s, is mu times the normal force (1 %; single
//    steps scatter by up to 10 % in 3-D, as nodes start and stop touching), and the normal
//    force its weight (2 %);
//  - a free rigid disk colliding with an elastic one (no boundary, no gravity): total momentum
//    kept to round-off, and the rigid disk's momentum changes by the impulse it records;
//  - a rigid body spun at a held rate, in 2-D and 3-D: after 0.25 s its particles are where
//    the rotation by the rate times the time puts them (1e-9 m), and the body's recorded
//    rotation is that angle.
#include <gtest/gtest.h>

#include <cmath>

#include "body_sums.hpp"
#include "support.hpp"

namespace {

using namespace tsuchi;

template <int Dim>
const Condition<Dim>* condition_named(const Solver<Dim>& solver, const std::string& name) {
  for (const auto& c : solver.conditions)
    if (c.name == name) return c.condition.get();
  return nullptr;
}

template <int Dim>
void drag_plate(YAML::Node s) {
  Registry registry;
  auto sim = test::load(s, "verification/rigid_plate_drag.yaml", registry);
  auto& solver = test::as<Dim>(*sim).solver;
  const auto* plate = condition_named(solver, "plate");
  ASSERT_NE(plate, nullptr);
  const double mu = 0.3, weight = static_cast<const RigidBody<Dim>*>(plate)->mass() * 9.81;
  double worst_ratio = 0.0, friction_sum = 0.0, normal_sum = 0.0, steps = 0.0;
  test::as<Dim>(*sim).run(test::quiet_run(), [&](const Solver<Dim>& sv) {
    if (sv.time < 0.1) return;  // gravity ramped over 0.05 s, then settling
    const double* f = plate->reactions();
    worst_ratio = std::max(worst_ratio, std::fabs(-f[0] / f[1] / mu - 1.0));
    friction_sum -= f[0];
    normal_sum += f[1];
    steps += 1;
  });
  const double normal = normal_sum / steps, ratio = friction_sum / normal_sum;
  std::printf(
      "%d-D plate: mean friction / normal %.5f (mu %.2f, %+.2f %%; single steps within "
      "%.1f %%); normal force %.2f N%s against the weight %.2f (%+.3f %%)\n",
      Dim, ratio, mu, 100.0 * (ratio / mu - 1.0), 100.0 * worst_ratio, normal, Dim == 2 ? "/m" : "",
      weight, 100.0 * (normal / weight - 1.0));
  EXPECT_NEAR(ratio, mu, 0.01 * mu);
  EXPECT_NEAR(normal, weight, 0.02 * weight);
}

TEST(RigidBody, PlateDraggedOverABlockFeelsMuTimesItsWeight) {
  YAML::Node s = test::read_yaml("share/scenarios/verification/rigid_plate_drag.yaml");
  s.remove("output");
  drag_plate<2>(s);
}

TEST(RigidBody, PlateDraggedOverABlockIn3D) {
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
  s["bodies"][1]["velocity"].push_back(0.0);
  YAML::Node hold;
  for (const char* h : {"x", "z", "rotation_x", "rotation_y", "rotation_z"}) hold.push_back(h);
  s["bodies"][1]["rigid"]["hold"] = hold;
  s["conditions"][0]["velocity_z"] = 0.0;
  s["conditions"][1]["acceleration"].push_back(0.0);
  drag_plate<3>(s);
}

TEST(RigidBody, FreeRigidDiskCollidingWithAnElasticOneKeepsMomentum) {
  YAML::Node s = test::read_yaml("share/scenarios/verification/colliding_disks.yaml");
  YAML::Node steel;
  steel["name"] = "steel";
  steel["law"] = "linear_elastic";
  steel["density"] = 3000;
  steel["youngs_modulus"] = 1000;
  steel["poisson_ratio"] = 0.3;
  s["materials"].push_back(steel);
  s["bodies"][0]["material"] = "steel";
  s["bodies"][0]["rigid"] = YAML::Node(YAML::NodeType::Map);
  s["bodies"][1]["velocity"][1] = 0.0;  // off-centre: the rigid disk turns
  s["contact"].push_back(test::contact_entry("lower_left", "upper_right", 0.3));
  s["time"]["duration"] = 2.0;
  s.remove("output");
  Registry registry;
  auto sim = test::load(s, "verification/colliding_disks.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const auto* disk = static_cast<const RigidBody<2>*>(condition_named(solver, "lower_left"));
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
  const auto* square = condition_named(solver, "square");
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
