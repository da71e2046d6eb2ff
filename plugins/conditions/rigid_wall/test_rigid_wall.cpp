// The rigid wall against mechanics with known answers (docs/validation.md, "Rigid walls"):
// a block sliding on a Coulomb floor, a block squeezed by a driven wall, a block under a top
// pressure and gravity in a frictionless box, impulse bookkeeping with several walls, the
// precedence of walls at shared nodes, and the measured limits (position of a wall off the
// grid lines, a wall crossing node columns).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

#include "support.hpp"
#include "tsuchi/output.hpp"

namespace {

using namespace tsuchi;

constexpr double kG = 9.81;

template <int Dim>
struct Totals {
  double mass = 0.0;
  Vec<Dim> momentum{}, centre{};
};
template <int Dim>
Totals<Dim> totals(const Particles<Dim>& P) {
  Totals<Dim> t;
  for (Index q = 0; q < P.count; ++q) {
    t.mass += P.mass[q];
    for (int d = 0; d < Dim; ++d) {
      t.momentum[d] += P.mass[q] * P.velocity[Dim * q + d];
      t.centre[d] += P.mass[q] * P.position[Dim * q + d];
    }
  }
  for (int d = 0; d < Dim; ++d) t.centre[d] /= t.mass;
  return t;
}

using Observer = std::function<void(const Solver<2>&)>;
Solver<2>& run(const YAML::Node& s, Registry& registry, std::unique_ptr<Simulation>& sim,
               const Observer& observer = nullptr) {
  sim = test::load(s, "verification/test.yaml", registry);
  test::as<2>(*sim).run(test::quiet_run(), observer);
  return test::as<2>(*sim).solver;
}

// Sum of the force_x, force_y reactions of every condition (walls, gravity, damping) [N/m].
Vec<2> applied_force(const Solver<2>& solver) {
  Vec<2> f{};
  for (const auto& c : solver.conditions)
    for (int d = 0; d < 2; ++d) f[d] += c->reactions()[d];
  return f;
}

// Each step, the particles' momentum change against the conditions' impulses: the worst
// difference and the largest impulse of a step [N s/m].
struct MomentumBalance {
  Vec<2> previous{};
  double last_time = 0.0, worst = 0.0, scale = 0.0;
  void observe(const Solver<2>& sv) {
    const Totals<2> t = totals(sv.particles);
    const Vec<2> f = applied_force(sv);
    const double dt = sv.time - last_time;
    if (sv.step > 1)
      for (int d = 0; d < 2; ++d) {
        worst = std::max(worst, std::fabs(t.momentum[d] - previous[d] - f[d] * dt));
        scale = std::max(scale, std::fabs(f[d] * dt));
      }
    previous = t.momentum;
    last_time = sv.time;
  }
};

// The opening of a test scenario: dimension, a grid from the origin with this extent and
// cell size [m], the shape function, and one linear elastic material `name` with `elastic`
// ({density, E, nu}).
std::string model_opening(int dimension, const std::string& extent, const std::string& cell,
                          const std::string& shape, const std::string& name,
                          const std::string& elastic) {
  return "tsuchi: 1\ndimension: " + std::to_string(dimension) + "\ngrid: {origin: [0, 0" +
         (dimension == 3 ? ", 0" : "") + "], extent: " + extent + ", cell_size: " + cell +
         "}\nshape_function: " + shape + "\nmaterials:\n  - {name: " + name +
         ", law: linear_elastic, " + elastic + "}\n";
}

// A 2-D model of one elastic body on a grid of 0.02 m cells with linear shape functions:
// the grid's extent, the material's {density, E, nu}, the body's box (and any further body
// keys), then the scenario's other blocks (conditions, time) as YAML text.
YAML::Node one_body(const std::string& extent, const std::string& material, const std::string& body,
                    const std::string& rest) {
  return YAML::Load(model_opening(2, extent, "0.02", "linear", "soil", material) +
                    "bodies:\n  - {name: block, material: soil, " + body + "}\n" + rest);
}

// A block launched at v0 on a floor with friction mu decelerates at mu g and stops after
// v0^2 / (2 mu g); on a frictionless floor it keeps its momentum.
TEST(RigidWall, BlockSlidingOnAFrictionalFloor) {
  const double mu = 0.3, v0 = 1.0;
  YAML::Node s = test::read_yaml("share/scenarios/verification/sliding_block.yaml");
  Registry registry;
  std::unique_ptr<Simulation> sim;
  Totals<2> start;
  double v_at_005 = 0, t_at_005 = 0, v_at_030 = 0, t_at_030 = 0;
  Solver<2>& solver = run(s, registry, sim, [&](const Solver<2>& sv) {
    const Totals<2> t = totals(sv.particles);
    if (sv.step == 1) start = t;
    if (t_at_005 == 0 && sv.time >= 0.05) t_at_005 = sv.time, v_at_005 = t.momentum[0] / t.mass;
    if (t_at_030 == 0 && sv.time >= 0.30) t_at_030 = sv.time, v_at_030 = t.momentum[0] / t.mass;
  });
  const Totals<2> end = totals(solver.particles);
  const double deceleration = (v_at_005 - v_at_030) / (t_at_030 - t_at_005);
  const double stop = v0 * v0 / (2 * mu * kG);
  const double x0 = 0.5 * (0.04 + 0.20);
  std::printf("deceleration %.5f m/s2 (mu g = %.5f); travel %.5f m (v0^2/(2 mu g) = %.5f)\n",
              deceleration, mu * kG, end.centre[0] - x0, stop);
  EXPECT_NEAR(deceleration, mu * kG, 0.01 * mu * kG);
  EXPECT_NEAR(end.centre[0] - x0, stop, 0.02 * stop);
  EXPECT_LT(std::fabs(end.momentum[0] / end.mass), 0.01 * v0);  // at rest: static friction holds

  s["conditions"][0]["contact"] = "frictionless";
  s["conditions"][0].remove("friction_coefficient");
  s["time"]["duration"] = 0.3;  // before it reaches the end of the grid
  Registry registry2;
  std::unique_ptr<Simulation> sim2;
  Solver<2>& free = run(s, registry2, sim2);
  const Totals<2> f = totals(free.particles);
  std::printf("frictionless: v_x at the end %.15f m/s\n", f.momentum[0] / f.mass);
  EXPECT_NEAR(f.momentum[0] / f.mass, v0, 1e-12);
  EXPECT_NEAR(f.centre[0] - x0, v0 * free.time, 1e-9);
}

// The same with Coulomb friction under USF (the wall also constrains USF's v^k). (USL stops
// at step 90 with a collapsed particle at the block's leading edge as it enters a new cell:
// the small-mass-node instability of USL recorded in docs/validation.md, not a wall matter.)
TEST(RigidWall, BlockSlidingUnderUSF) {
  const double mu = 0.3, v0 = 1.0;
  for (const char* scheme : {"usf"}) {
    YAML::Node s = test::read_yaml("share/scenarios/verification/sliding_block.yaml");
    s["scheme"] = scheme;
    Registry registry;
    std::unique_ptr<Simulation> sim;
    Solver<2>& solver = run(s, registry, sim);
    const Totals<2> end = totals(solver.particles);
    const double stop = v0 * v0 / (2 * mu * kG), travel = end.centre[0] - 0.12;
    std::printf("%s: travel %.5f m (v0^2/(2 mu g) = %.5f)\n", scheme, travel, stop);
    EXPECT_NEAR(travel, stop, 0.02 * stop);
    EXPECT_LT(std::fabs(end.momentum[0] / end.mass), 0.01 * v0);
  }
}

// A wall driven into a floating elastic block: the impulses of the walls are the block's
// momentum change, step by step, and the quasi-static reaction is E / (1 - nu^2) (delta/L) H.
TEST(RigidWall, DrivenWallSqueezesAnElasticBlock) {
  YAML::Node s = test::read_yaml("share/scenarios/verification/wall_compression.yaml");
  Registry registry;
  std::unique_ptr<Simulation> sim;
  Vec<2> previous{};
  double last_time = 0.0, worst = 0.0, scale = 0.0;
  Solver<2>& solver = run(s, registry, sim, [&](const Solver<2>& sv) {
    const Totals<2> t = totals(sv.particles);
    const Vec<2> f = applied_force(sv);
    const double dt = sv.time - last_time;
    for (int d = 0; d < 2; ++d) {
      worst = std::max(worst, std::fabs(t.momentum[d] - previous[d] - f[d] * dt));
      scale = std::max(scale, std::fabs(f[d] * dt));
    }
    previous = t.momentum;
    last_time = sv.time;
  });
  const double E = 1.0e6, nu = 0.3, L = 0.2, H = 0.1;
  const double* driven = solver.conditions[1]->reactions();  // fx, fy, normal, tangential, ux, uy
  const double delta = -driven[4];
  const double expected = E / (1 - nu * nu) * delta / L * H;
  std::printf(
      "momentum balance: worst %.3e of a step impulse %.3e; delta %.6f m, reaction %.4f "
      "N/m, theory %.4f N/m (%.3f %%)\n",
      worst, scale, delta, driven[2], expected, 100 * (driven[2] / expected - 1));
  EXPECT_NEAR(delta, 0.001, 1e-12);  // the table: 0.06 * 0.005 / 2 + 0.14 * 0.005
  EXPECT_LE(worst, 1e-12 * scale);
  EXPECT_NEAR(driven[2], expected, 0.01 * expected);
  EXPECT_NEAR(driven[3], 0.0, 1e-12 * expected);  // frictionless
}

// A block under a top pressure p and gravity in a box with frictionless walls, settled with
// damping: sigma_yy = -(p + rho g (H - y)), sigma_xx = nu / (1 - nu) sigma_yy, the base carries
// p w + weight and each side wall the integral of sigma_xx.
TEST(RigidWall, PressureAndGravityInAFrictionlessBox) {
  const double p = 10e3, rho = 2000, E = 1e7, nu = 0.3, w = 0.16, H = 0.16, h = 0.02;
  YAML::Node s =
      one_body("[0.24, 0.24]", "density: 2000, youngs_modulus: 1.0e7, poisson_ratio: 0.3",
               "particles_per_cell: 2, box: {min: [0.04, 0.04], max: [0.20, 0.20]}", R"(
conditions:
  - {name: floor, type: rigid_wall, corner: [0, 0.04], edge: [0.24, 0], normal: [0, 1]}
  - {name: left, type: rigid_wall, corner: [0.04, 0], edge: [0, 0.24], normal: [1, 0]}
  - {name: right, type: rigid_wall, corner: [0.20, 0], edge: [0, 0.24], normal: [-1, 0]}
  - {name: gravity, type: gravity, acceleration: [0, -9.81], amplitude: {half_cosine_ramp: 0.02}}
  - {name: pressure, type: traction, traction: [0, -10.0e3], surface: y_max,
     box_min: [0.04, 0.195], box_max: [0.20, 0.20], amplitude: {half_cosine_ramp: 0.02}}
  - {name: damping, type: local_damping, coefficient: 0.8, end_time: 0.2}
time: {duration: 0.22, courant: 0.5}
output: {series_interval: 0.01}
)");
  Registry registry;
  std::unique_ptr<Simulation> sim;
  Solver<2>& solver = run(s, registry, sim);
  const auto& P = solver.particles;
  double worst_yy = 0.0, worst_xx = 0.0;
  const double top = 0.04 + H;
  for (Index q = 0; q < P.count; ++q) {
    const double y = P.reference_position[2 * q + 1];
    if (y > top - h) continue;  // the loaded top cell
    const double syy = -(p + rho * kG * (top - y));
    worst_yy = std::max(worst_yy, std::fabs(P.stress[q * kVoigt + YY] - syy));
    worst_xx = std::max(worst_xx, std::fabs(P.stress[q * kVoigt + XX] - nu / (1 - nu) * syy));
  }
  const double base = solver.conditions[0]->reactions()[1];
  const double side = solver.conditions[1]->reactions()[0];
  double integral = 0.0, top_row = 0.0, top_count = 0;  // integral of -sigma_xx over y
  for (Index q = 0; q < P.count; ++q) {
    integral -= P.stress[q * kVoigt + XX] * P.volume[q] / w;
    if (P.reference_position[2 * q + 1] > top - 0.5 * h)
      top_row += P.stress[q * kVoigt + YY], ++top_count;
  }
  std::printf("side wall from the particle stresses %.3f N/m; top row sigma_yy %.1f Pa\n", integral,
              top_row / top_count);
  const double load = p * w + rho * kG * w * H;
  const double side_theory = nu / (1 - nu) * (p * H + 0.5 * rho * kG * H * H);
  std::printf(
      "max |sigma_yy error| %.4f %%, |sigma_xx error| %.4f %% of p + rho g H; base "
      "%.3f N/m (p w + weight %.3f), side %.3f N/m (theory %.3f)\n",
      100 * worst_yy / (p + rho * kG * H), 100 * worst_xx / (p + rho * kG * H), base, load, side,
      side_theory);
  (void)E;
  EXPECT_LE(worst_yy, 0.01 * (p + rho * kG * H));
  EXPECT_LE(worst_xx, 0.01 * (p + rho * kG * H));
  EXPECT_NEAR(base, load, 0.005 * load);
  // The wall carries what the stresses beside it carry, and that is the theory's value.
  EXPECT_NEAR(side, integral, 1e-3 * side);
  EXPECT_NEAR(side, side_theory, 0.01 * side_theory);
  EXPECT_NEAR(solver.conditions[2]->reactions()[0], -side, 1e-6 * side);  // symmetric
}

// Walls of every tangential kind, one of them moving, gravity and (for a while) damping: the
// sum of their impulses is the bodies' momentum change in every step.
// Under MUSL and USF: USF's walls act on v^k too, and that change must reach the particles
// (through the acceleration) and the walls' reactions, as the grid update's does.
TEST(RigidWall, ImpulsesSumToTheMomentumChange) {
  for (const std::string scheme : {"musl", "usf"}) {
    SCOPED_TRACE(scheme);
    YAML::Node s =
        YAML::Load(model_opening(2, "[0.4, 0.3]", "0.02", "{type: gimp, variant: uGIMP}", "soil",
                                 "density: 1800, youngs_modulus: 2.0e6, poisson_ratio: 0.3") +
                   R"(bodies:
  - {name: a, material: soil, particles_per_cell: 2, box: {min: [0.08, 0.06], max: [0.2, 0.16]},
     velocity: [-0.5, -0.3]}
  - {name: b, material: soil, particles_per_cell: 2, box: {min: [0.24, 0.1], max: [0.3, 0.2]},
     velocity: [0.2, 0.0]}
conditions:
  - {name: floor, type: rigid_wall, corner: [0, 0.04], edge: [0.4, 0], normal: [0, 1],
     contact: coulomb, friction_coefficient: 0.4}
  - {name: left, type: rigid_wall, corner: [0.04, 0], edge: [0, 0.3], normal: [1, 0],
     contact: no_slip}
  - {name: right, type: rigid_wall, corner: [0.34, 0], edge: [0, 0.3], normal: [-1, 0],
     velocity: [-0.1, 0]}
  - {name: gravity, type: gravity, acceleration: [0, -9.81]}
  - {name: damping, type: local_damping, coefficient: 0.5, start_time: 0.05, end_time: 0.1}
time: {duration: 0.2, courant: 0.5}
)");
    s["scheme"] = scheme;
    Registry registry;
    std::unique_ptr<Simulation> sim;
    MomentumBalance balance;
    double wall_impulse = 0.0;
    run(s, registry, sim, [&](const Solver<2>& sv) {
      const double dt = sv.time - balance.last_time;
      balance.observe(sv);
      for (int c = 0; c < 3; ++c) wall_impulse += std::fabs(sv.conditions[c]->reactions()[0]) * dt;
    });
    const double worst = balance.worst, scale = balance.scale;
    std::printf(
        "%s: worst momentum-balance error %.3e; largest step impulse %.3e; wall x impulse "
        "%.3f\n",
        scheme.c_str(), worst, scale, wall_impulse);
    EXPECT_GT(wall_impulse, 0.5);  // the walls did act
    EXPECT_LE(worst, 1e-12 * scale);
  }
}

// Two parallel walls claim the same nodes (the halves of a shear box at the shear plane): the
// lower one drives into the block, the upper one is fixed. The node is held by the wall it
// approaches fastest, so the result does not depend on the order the walls are listed in, no
// particle crosses either wall, and the fixed wall takes no force from the driven nodes.
TEST(RigidWall, SharedNodesFollowTheWallThatHolds) {
  const std::string rest = R"(
conditions:
  - {name: lower, type: rigid_wall, corner: [0.06, 0], edge: [0, 0.12], normal: [1, 0],
     velocity: [0.1, 0]}
  - {name: upper, type: rigid_wall, corner: [0.06, 0.12], edge: [0, 0.16], normal: [1, 0]}
time: {duration: 0.1, courant: 0.5}
)";
  auto run_order = [&](bool swapped, std::vector<double>& upper_force, double& worst_crossing) {
    YAML::Node s =
        one_body("[0.3, 0.28]", "density: 1800, youngs_modulus: 2.0e6, poisson_ratio: 0.3",
                 "particles_per_cell: 2, box: {min: [0.06, 0.04], max: [0.22, 0.2]}, "
                 "velocity: [-0.2, 0]",
                 rest);
    if (swapped) {
      YAML::Node first = YAML::Clone(s["conditions"][0]);
      s["conditions"][0] = YAML::Clone(s["conditions"][1]);
      s["conditions"][1] = first;
    }
    Registry registry;
    std::unique_ptr<Simulation> sim;
    const int upper = swapped ? 0 : 1, lower = 1 - upper;
    worst_crossing = -1.0;
    run(s, registry, sim, [&](const Solver<2>& sv) {
      upper_force.push_back(sv.conditions[upper]->reactions()[0]);
      upper_force.push_back(sv.conditions[lower]->reactions()[0]);
      const double wall = 0.06 + 0.1 * sv.time;
      for (Index q = 0; q < sv.particles.count; ++q) {
        const double x = sv.particles.position[2 * q] - sv.particles.current_half_width()[2 * q];
        const double y = sv.particles.position[2 * q + 1];
        const double crossing = (y < 0.12 ? wall : 0.06) - x;  // > 0: behind the wall
        worst_crossing = std::max(worst_crossing, crossing);
      }
    });
  };
  std::vector<double> a, b;
  double crossing_a = 0, crossing_b = 0;
  run_order(false, a, crossing_a);
  run_order(true, b, crossing_b);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], b[k]) << "row " << k / 2;
  std::printf("first step: upper wall %.4f N/m, lower wall %.4f N/m; deepest crossing %.2e m\n",
              a[0], a[1], crossing_a);
  // The block meets the walls at once: the fixed wall stops the upper half (|v| 0.2 m/s), the
  // driven wall reverses the lower half (0.3 m/s): per node m dv / dt, in that ratio.
  EXPECT_GT(a[1], 1.4 * a[0]);
  // no particle behind a wall by more than the approach of one step (0.3 m/s x 2.6e-4 s)
  EXPECT_LE(crossing_a, 1e-4);
}

// Measured limits. A block laid flush on a floor that is not on a grid line stays where it
// is; a block dropped onto it comes to rest short of it, within the claimed zone (two cells).
TEST(RigidWall, WallBetweenGridLines) {
  for (const double f : {0.0, 0.25, 0.5, 0.75}) {
    for (const bool dropped : {false, true}) {
      const double h = 0.02, wall = 0.04 + f * h, bottom = dropped ? wall + 0.03 : wall;
      YAML::Node s =
          one_body("[0.3, 0.3]", "density: 2000, youngs_modulus: 5.0e6, poisson_ratio: 0.25",
                   "particles_per_cell: 4, box: {min: [0.06, 0], max: [0.22, 0]}", R"(
conditions:
  - {name: floor, type: rigid_wall, corner: [0, 0], edge: [0.3, 0], normal: [0, 1]}
  - {name: gravity, type: gravity, acceleration: [0, -9.81]}
  - {name: damping, type: local_damping, coefficient: 0.8}
time: {duration: 0.6, courant: 0.5}
)");
      s["bodies"][0]["box"]["min"][1] = bottom;
      s["bodies"][0]["box"]["max"][1] = bottom + 0.08;
      s["conditions"][0]["corner"][1] = wall;
      Registry registry;
      std::unique_ptr<Simulation> sim;
      Solver<2>& solver = run(s, registry, sim);
      double lowest = 1e9;
      for (Index q = 0; q < solver.particles.count; ++q)
        lowest = std::min(lowest, solver.particles.position[2 * q + 1] -
                                      solver.particles.current_half_width()[2 * q + 1]);
      const double gap = (lowest - wall) / h;
      std::printf("wall at %.2f of a cell, block %s: comes to rest %.3f cells above it\n", f,
                  dropped ? "dropped from 1.5 cells" : "laid flush", gap);
      EXPECT_GE(gap, -1e-3);  // never behind the wall
      if (dropped)
        EXPECT_LE(gap, 2.0);
      else
        EXPECT_LE(gap, 0.01);  // stays (its elastic settlement is 1e-4 of a cell)
    }
  }
}

// A wall accelerating a block (a = 1 m/s^2, frictionless floor) across four node columns:
// the reaction is m a. Per step it chatters (the contact is a velocity projection); averaged
// over two periods of the block's first mode (4 ms) it stays within a stated bound of m a:
// 15 % with the default reach_ahead = 0.5 (the excursion comes when the wall passes the middle
// of a cell and claims the node ahead), 5 % with reach_ahead = 1.
TEST(RigidWall, WallCrossingNodeColumns) {
  for (const double reach_ahead : {0.5, 1.0}) {
    YAML::Node s =
        one_body("[0.6, 0.24]", "density: 2000, youngs_modulus: 5.0e7, poisson_ratio: 0.25",
                 "particles_per_cell: 2, box: {min: [0.04, 0.04], max: [0.20, 0.12]}", R"(
conditions:
  - {name: floor, type: rigid_wall, corner: [0, 0.04], edge: [0.6, 0], normal: [0, 1]}
  - {name: pusher, type: rigid_wall, corner: [0.04, 0.0], edge: [0, 0.24], normal: [1, 0]}
time: {duration: 0.45, courant: 0.5}
)");
    // v = a t^2 / (2T) for t < T = 0.05 s (a smooth start), then a (t - T/2).
    const double a = 1.0, T = 0.05;
    YAML::Node times(YAML::NodeType::Sequence), speeds(YAML::NodeType::Sequence);
    for (int k = 0; k <= 20; ++k) {
      const double t = k * T / 20;
      times.push_back(t);
      speeds.push_back(a * t * t / (2 * T));
    }
    times.push_back(1.0);
    speeds.push_back(a * (1.0 - T / 2));
    YAML::Node table;
    table["time"] = times;
    table["value"] = speeds;
    YAML::Node velocity(YAML::NodeType::Sequence);
    velocity.push_back(table);
    velocity.push_back(0.0);
    s["conditions"][1]["velocity"] = velocity;
    s["conditions"][1]["reach_ahead"] = reach_ahead;
    Registry registry;
    std::unique_ptr<Simulation> sim;
    std::vector<double> time, impulse{0.0}, displacement;
    double last = 0.0, peak = 0.0;
    const double ma = 2000 * 0.16 * 0.08 * a;
    run(s, registry, sim, [&](const Solver<2>& sv) {
      const double* r = sv.conditions[1]->reactions();
      time.push_back(sv.time);
      impulse.push_back(impulse.back() + r[0] * (sv.time - last));
      displacement.push_back(r[4]);
      if (sv.time > 2 * T) peak = std::max(peak, r[0] / ma);
      last = sv.time;
    });
    const double window = 0.004;
    double worst = 0.0, worst_at = 0.0;
    for (std::size_t i = 0, k = 0; i < time.size(); ++i) {
      if (time[i] < 2 * T + window) continue;
      while (time[k] < time[i] - window) ++k;
      const double average = (impulse[i + 1] - impulse[k + 1]) / (time[i] - time[k]) / ma;
      if (std::fabs(average - 1) > std::fabs(worst))
        worst = average - 1, worst_at = displacement[i];
    }
    std::printf(
        "reach_ahead %.1f: travel %.4f m; 4 ms averages of the reaction within %.2f %% "
        "of m a (worst at a wall displacement of %.4f m); largest single step %.2f m a\n",
        reach_ahead, displacement.back(), 100 * worst, worst_at, peak);
    EXPECT_GT(displacement.back(), 0.08);  // four node columns
    EXPECT_LE(std::fabs(worst), reach_ahead < 1.0 ? 0.15 : 0.05);
  }
}

}  // namespace

namespace {

// A 3-D model on 0.04 m cells with linear shapes: one elastic cube (density 2000, nu 0.25) of
// Young's modulus E [Pa] in the box `cube` ("min: [..], max: [..]") launched at `velocity`,
// then the conditions and the time as YAML text.
// On a graded grid a wall's lead and reach are in the local cells (along its normal): a block
// dropped onto a floor that lies in a band of cells a quarter of the coarse size comes to
// rest where it does on a uniform grid of those fine cells (its lowest faces 0.9 fine cells
// above the wall), within a tenth of a fine cell; on the coarse grid alone the wall holds it
// half a coarse cell (two fine cells) above.
TEST(RigidWall, OnAGradedGridTheWallActsInTheLocalCells) {
  auto rest_height = [](const std::string& cell) {
    YAML::Node s = YAML::Load(
        model_opening(2, "[0.6, 0.8]", cell, "{type: gimp, variant: uGIMP}", "block",
                      "density: 2000, youngs_modulus: 5.0e6, poisson_ratio: 0.3") +
        "bodies:\n  - {name: block, material: block, particles_per_cell: 2, box: {min: [0.2, "
        "0.25], max: [0.4, 0.45]}}\n"
        "conditions:\n"
        "  - {name: floor, type: rigid_wall, corner: [0, 0.2], edge: [0.6, 0], normal: [0, 1]}\n"
        "  - {name: gravity, type: gravity, acceleration: [0, -9.81]}\n"
        "  - {name: damping, type: local_damping, coefficient: 0.7}\n"
        "time: {duration: 0.4}\n");
    Registry registry;
    auto sim = test::load(s, "graded_floor.yaml", registry);
    test::as<2>(*sim).run(test::quiet_run());
    const auto& P = test::as<2>(*sim).solver.particles;
    double bottom = 1e9;
    for (Index q = 0; q < P.count; ++q)
      bottom = std::min(bottom, P.position[2 * q + 1] - P.current_half_width()[2 * q + 1]);
    return bottom - 0.2;  // above the wall [m]
  };
  const double fine = rest_height("0.025"), coarse = rest_height("0.1");
  const double graded =
      rest_height("0.1, refine: [{axis: y, from: 0.1, to: 0.3, cell_size: 0.025}]");
  std::printf(
      "block at rest on a floor: lowest faces %.5f m above it (graded), %.5f (uniform "
      "fine), %.5f (coarse)\n",
      graded, fine, coarse);
  EXPECT_NEAR(graded, fine, 0.1 * 0.025);
  EXPECT_GT(coarse, fine + 0.5 * 0.025);  // the control: the coarse cells hold it higher
}

YAML::Node cube_model(const std::string& extent, const std::string& youngs_modulus,
                      const std::string& cube, const std::string& velocity,
                      const std::string& rest) {
  return YAML::Load(
      model_opening(3, extent, "0.04", "linear", "block",
                    "density: 2000, youngs_modulus: " + youngs_modulus + ", poisson_ratio: 0.25") +
      "bodies:\n  - {name: cube, material: block, particles_per_cell: 2, box: {" + cube +
      "}, velocity: " + velocity + "}\n" + rest);
}

// In 3-D the wall is a rectangle: a cube launched diagonally on a Coulomb floor decelerates
// at mu g along its direction of travel, and the floor carries its weight.
TEST(RigidWall, CubeSlidingOnARectangularFloor) {
  YAML::Node s = cube_model("[0.4, 0.16, 0.4]", "5.0e7",
                            "min: [0.04, 0.04, 0.04], max: [0.12, 0.12, 0.12]", "[0.6, 0, 0.8]",
                            R"(conditions:
  - {name: floor, type: rigid_wall, corner: [0, 0.04, 0], edge: [0.4, 0, 0], edge_2: [0, 0, 0.4],
     normal: [0, 1, 0], contact: coulomb, friction_coefficient: 0.3}
  - {name: gravity, type: gravity, acceleration: [0, -9.81, 0]}
time: {duration: 0.2, courant: 0.5}
)");
  Registry registry;
  auto sim = test::load(s, "verification/test.yaml", registry);
  auto& solver = test::as<3>(*sim).solver;
  double speed_at_005 = 0, t_at_005 = 0, weight = 0, floor_y = 0, samples = 0;
  test::as<3>(*sim).run(test::quiet_run(), [&](const Solver<3>& sv) {
    if (t_at_005 > 0 && sv.time < 0.05) return;
    const Totals<3> t = totals(sv.particles);
    if (t_at_005 == 0 && sv.time >= 0.05) {
      t_at_005 = sv.time;
      speed_at_005 = std::hypot(t.momentum[0], t.momentum[2]) / t.mass;
    }
    if (sv.time >= 0.05) floor_y += sv.conditions[0]->reactions()[1] * 1.0, ++samples;
    weight = t.mass * kG;
  });
  const Totals<3> end = totals(solver.particles);
  const double m = end.mass;
  const Vec<3>& p = end.momentum;
  const double deceleration =
      (speed_at_005 - std::hypot(p[0], p[2]) / m) / (solver.time - t_at_005);
  std::printf(
      "3-D: deceleration %.4f m/s2 (mu g %.4f), direction x:z = %.4f (0.75), mean floor "
      "force / weight %.4f\n",
      deceleration, 0.3 * kG, p[0] / p[2], floor_y / samples / weight);
  EXPECT_NEAR(deceleration, 0.3 * kG, 0.02 * 0.3 * kG);
  // Friction opposes the sliding direction. Not to round-off: friction acts node by node
  // with the normal force each node carries, and the cube crosses node columns at different
  // rates along x and z (measured 0.25 %).
  EXPECT_NEAR(p[0] / p[2], 0.75, 0.01 * 0.75);
  EXPECT_NEAR(floor_y / samples, weight, 0.02 * weight);  // on average it carries the weight
}

}  // namespace

namespace {

// A body held between two walls facing each other (a floor and a fixed top, no gap), launched
// at 0.1 m/s against the top: the contacts are inelastic at the nodes, so the total energy
// (kinetic + strain) may only fall. (When the MUSL re-mapped velocities were projected
// afresh, approach only, this energy grew 7500-fold in 0.3 s; now each node held in the grid
// update is held through the re-map: docs/theory.md.) (USF, which has no re-map, gains 7.6 %
// here, its known energy drift: +2.3 % on the colliding disks, docs/validation.md.)
TEST(RigidWall, BodyBetweenTwoWallsGainsNoEnergy) {
  for (const char* scheme : {"musl"}) {
    YAML::Node s = one_body(
        "[0.3, 0.3]", "density: 1600, youngs_modulus: 1.0e7, poisson_ratio: 0.3",
        "particles_per_cell: 2, box: {min: [0.04, 0.04], max: [0.24, 0.24]}, velocity: [0, 0.1]",
        R"(
conditions:
  - {name: floor, type: rigid_wall, corner: [0, 0.04], edge: [0.3, 0], normal: [0, 1]}
  - {name: top, type: rigid_wall, corner: [0.04, 0.24], edge: [0.2, 0], normal: [0, -1]}
time: {duration: 0.3, courant: 0.5}
)");
    s["scheme"] = scheme;
    Registry registry;
    std::unique_ptr<Simulation> sim;
    double initial = -1.0, highest = 0.0, last = 0.0;
    run(s, registry, sim, [&](const Solver<2>& sv) {
      const auto q = global_quantities(sv.particles);
      last = q.kinetic_energy + q.internal_energy;
      if (initial < 0) initial = 0.5 * 1600 * 0.2 * 0.2 * 0.1 * 0.1;
      highest = std::max(highest, last);
    });
    std::printf("%s: total energy %.5f J/m at the start, at most %.5f, %.5f at the end\n", scheme,
                initial, highest, last);
    EXPECT_LE(highest, 1.001 * initial);
    EXPECT_GT(last, 0.5 * initial);  // and it did not just stop
  }
}

}  // namespace

namespace {

// behind: front_material. A block launched away from the back of a wall (it starts behind
// the wall, so it is not the wall's material): the wall's claim reaches the block's nodes
// behind it and, holding every node, stops them; holding only its own material it leaves
// the block alone (momentum kept to round-off, no force), under MUSL and USF. A GIMP block pressed
// onto a floor and between two walls by gravity and a pressure, all its material the walls' own:
// the option changes nothing, to the last bit (the domains that straddle the walls are held).
TEST(RigidWall, BehindFrontMaterialHoldsOnlyTheWallsOwnMaterial) {
  for (const std::string scheme : {"musl", "usf"}) {
    std::map<std::string, double> kept;
    for (const std::string behind : {"every_node", "front_material"}) {
      YAML::Node s =
          one_body("[0.8, 0.2]", "density: 1000, youngs_modulus: 1.0e6, poisson_ratio: 0.3",
                   "box: {min: [0.312, 0.04], max: [0.512, 0.14]}, velocity: [1, 0]",
                   "conditions:\n  - {name: wall, type: rigid_wall, corner: [0.31, 0], "
                   "edge: [0, 0.2], normal: [-1, 0], behind: " +
                       behind + "}\ntime: {duration: 0.05, courant: 0.5}\n");
      s["scheme"] = scheme;
      Registry registry;
      std::unique_ptr<Simulation> sim;
      double impulse = 0.0;
      Solver<2>& solver = run(s, registry, sim, [&](const Solver<2>& sv) {
        impulse += std::fabs(sv.conditions[0]->reactions()[0]) * sv.time_step();
      });
      const Totals<2> t = totals(solver.particles);
      kept[behind] = t.momentum[0] / t.mass;
      std::printf("%s, behind: %s: block velocity %.15f m/s (launched at 1), wall impulse %.3e\n",
                  scheme.c_str(), behind.c_str(), kept[behind], impulse);
      if (behind == "front_material") {
        EXPECT_EQ(impulse, 0.0);
      }
    }
    EXPECT_LT(kept["every_node"], 0.99);  // held from behind: the option matters here
    EXPECT_NEAR(kept["front_material"], 1.0, 1e-12);
  }

  std::vector<double> stresses[2];
  int k = 0;
  for (const std::string behind : {"every_node", "front_material"}) {
    YAML::Node s = one_body(
        "[0.24, 0.24]", "density: 2000, youngs_modulus: 1.0e7, poisson_ratio: 0.3",
        "particles_per_cell: 2, box: {min: [0.04, 0.04], max: [0.20, 0.20]}",
        "conditions:\n"
        "  - {name: floor, type: rigid_wall, corner: [0, 0.04], edge: [0.24, 0], "
        "normal: [0, 1], behind: " +
            behind +
            "}\n"
            "  - {name: left, type: rigid_wall, corner: [0.04, 0], edge: [0, 0.24], "
            "normal: [1, 0], behind: " +
            behind +
            "}\n"
            "  - {name: right, type: rigid_wall, corner: [0.20, 0], edge: [0, 0.24], "
            "normal: [-1, 0], behind: " +
            behind +
            "}\n"
            "  - {name: gravity, type: gravity, acceleration: [0, -9.81], amplitude: "
            "{half_cosine_ramp: 0.02}}\n"
            "  - {name: pressure, type: traction, traction: [0, -10.0e3], surface: y_max,\n"
            "     box_min: [0.04, 0.195], box_max: [0.20, 0.20], amplitude: {half_cosine_ramp: "
            "0.02}}\n"
            "time: {duration: 0.1, courant: 0.5}\n");
    s["shape_function"] = "gimp";
    Registry registry;
    std::unique_ptr<Simulation> sim;
    stresses[k++] = run(s, registry, sim).particles.stress;
  }
  EXPECT_EQ(stresses[0], stresses[1]);
}

// Restart's hook: a wall saves where place: on_contact put it and which particles are its own
// material (behind: front_material); a fresh wall of the same scenario restored from that
// state saves the same state, and refuses a state saved by a wall of another dimension.
TEST(RigidWall, SavesAndRestoresItsPlacementAndOwnMaterial) {
  const auto scenario = [] {
    return one_body("[0.4, 0.4]", "density: 1000, youngs_modulus: 1.0e6, poisson_ratio: 0.3",
                    "box: {min: [0.1, 0.04], max: [0.3, 0.14]}",
                    "conditions:\n"
                    "  - {name: top, type: rigid_wall, corner: [0.05, 0.3], edge: [0.3, 0], "
                    "normal: [0, -1], place: on_contact, behind: front_material}\n"
                    "  - {name: floor, type: rigid_wall, corner: [0, 0.04], edge: [0.4, 0], "
                    "normal: [0, 1]}\n"
                    "time: {duration: 0.01, courant: 0.5}\n");
  };
  Registry registry;
  std::unique_ptr<Simulation> sim;
  Solver<2>& ran = run(scenario(), registry, sim);
  ConditionState saved;
  ran.conditions[0]->save_state(saved);
  ASSERT_NE(saved.get("placement"), nullptr);
  EXPECT_NEAR((*saved.get("placement"))[1], 0.14 - 0.3, 1e-12);  // moved down onto the block
  EXPECT_EQ((*saved.get("placement"))[2], 1.0);                  // placed
  ASSERT_NE(saved.get("own_material"), nullptr);
  EXPECT_EQ(saved.get("own_material")->size(), static_cast<std::size_t>(ran.particles.count));

  auto fresh_sim = test::load(scenario(), "verification/test.yaml", registry);
  Solver<2>& fresh = test::as<2>(*fresh_sim).solver;
  ConditionState before;
  fresh.conditions[0]->save_state(before);
  EXPECT_EQ((*before.get("placement"))[2], 0.0);  // not placed yet
  fresh.conditions[0]->restore_state(saved);
  ConditionState again;
  fresh.conditions[0]->save_state(again);
  EXPECT_EQ(again.names, saved.names);
  EXPECT_EQ(again.values, saved.values);

  ConditionState wrong;
  wrong.put("placement", {0.0, 0.0, 0.0, 1.0});
  EXPECT_THROW(fresh.conditions[0]->restore_state(wrong), InputError);
}

}  // namespace

namespace {

// The same in 3-D, the wall a rectangle: a cube launched away from the back of a wall keeps
// its momentum with behind: front_material, and is held back by every_node.
TEST(RigidWall, BehindFrontMaterialIn3D) {
  std::map<std::string, double> kept;
  for (const std::string behind : {"every_node", "front_material"}) {
    YAML::Node s = cube_model("[0.4, 0.16, 0.16]", "5.0e6",
                              "min: [0.102, 0.04, 0.04], max: [0.182, 0.12, 0.12]", "[1, 0, 0]",
                              R"(conditions:
  - {name: wall, type: rigid_wall, corner: [0.1, 0, 0], edge: [0, 0.16, 0], edge_2: [0, 0, 0.16],
     normal: [-1, 0, 0]}
time: {duration: 0.03, courant: 0.5}
)");
    s["conditions"][0]["behind"] = behind;
    Registry registry;
    auto sim = test::load(s, "verification/test.yaml", registry);
    test::as<3>(*sim).run(test::quiet_run());
    const Totals<3> t = totals(test::as<3>(*sim).solver.particles);
    kept[behind] = t.momentum[0] / t.mass;
    std::printf("3-D, behind: %s: cube velocity %.15f m/s (launched at 1)\n", behind.c_str(),
                kept[behind]);
  }
  EXPECT_LT(kept["every_node"], 0.99);
  EXPECT_NEAR(kept["front_material"], 1.0, 1e-12);
}

}  // namespace

namespace {

// A wall of a later stage tags its material when the stage starts: a block moving away from
// the wall's back, behind it when the wall starts acting, is left alone with
// behind: front_material (and held back with every_node).
TEST(RigidWall, BehindFrontMaterialTagsWhenTheStageStarts) {
  std::map<std::string, double> kept;
  for (const std::string behind : {"every_node", "front_material"}) {
    YAML::Node s =
        one_body("[0.8, 0.2]", "density: 1000, youngs_modulus: 1.0e6, poisson_ratio: 0.3",
                 "box: {min: [0.302, 0.04], max: [0.502, 0.14]}, velocity: [1, 0]",
                 "stages:\n"
                 "  - {name: free, duration: 0.005}\n"
                 "  - name: walled\n"
                 "    duration: 0.03\n"
                 "    conditions:\n"
                 "      - {name: wall, type: rigid_wall, corner: [0.3, 0], "
                 "edge: [0, 0.2], normal: [-1, 0], behind: " +
                     behind + "}\ntime: {courant: 0.5}\n");
    Registry registry;
    std::unique_ptr<Simulation> sim;
    Solver<2>& solver = run(s, registry, sim);
    const Totals<2> t = totals(solver.particles);
    kept[behind] = t.momentum[0] / t.mass;
    std::printf("stage wall, behind: %s: block velocity %.15f m/s (launched at 1)\n",
                behind.c_str(), kept[behind]);
  }
  EXPECT_LT(kept["every_node"], 0.99);
  EXPECT_NEAR(kept["front_material"], 1.0, 1e-12);
}

}  // namespace

// Velocity fields (docs/theory.md, "Velocity fields").
// A column of two bodies, each on a velocity field of its own, with a wall at their interface
// that acts on the upper field only. The upper body rests on the wall; the lower one falls
// freely through the node row they share, as if the wall were not there: with symplectic
// Euler and no stress, its centre drops by sum_k v_k dt_k, v_k = v_{k-1} + g dt_k. The upper
// body's momentum changes by the wall's impulse less its weight's. A wall on every field (the
// same wall without velocity_field) holds the lower body's top too: the control.
// A 2-D model with 0.02 m cells and one elastic soil: the grid's extent, then the rest of the
// scenario (bodies, conditions, time) as YAML text, and the shape function.
std::string elastic_soil_model(const std::string& extent, const std::string& rest,
                               const std::string& shape = "linear") {
  return model_opening(2, extent, "0.02", shape, "soil",
                       "density: 1800, youngs_modulus: 2.0e6, poisson_ratio: 0.3") +
         rest;
}

YAML::Node two_field_column(const std::string& wall_field) {
  return YAML::Load(elastic_soil_model("[0.2, 0.4]", R"(bodies:
  - {name: lower, material: soil, velocity_field: lower, box: {min: [0.06, 0.14], max: [0.14, 0.2]}}
  - {name: upper, material: soil, velocity_field: upper, box: {min: [0.06, 0.2], max: [0.14, 0.26]}}
conditions:
  - {name: ledge, type: rigid_wall, corner: [0.02, 0.2], edge: [0.16, 0], normal: [0, 1])" +
                                                         wall_field + R"(}
  - {name: gravity, type: gravity, acceleration: [0, -9.81]}
time: {duration: 0.05, dt: 1.0e-4}
)"));
}

TEST(RigidWall, WallOnOneVelocityFieldLetsTheOtherPass) {
  Registry registry;
  for (const bool one_field : {true, false}) {
    std::unique_ptr<Simulation> sim;
    double upper_m = 0.0, impulse = 0.0, worst_balance = 0.0, t_prev = 0.0, upper_drop = 0.0;
    double fall_v = 0.0, free_fall = 0.0;  // symplectic Euler under g alone
    Solver<2>& solver =
        run(two_field_column(one_field ? ", velocity_field: upper" : ""), registry, sim,
            [&](const Solver<2>& sv) {
              const auto& P = sv.particles;
              double p_upper = 0.0, m_upper = 0.0;
              for (Index q = 0; q < P.count; ++q)
                if (P.reference_position[2 * q + 1] > 0.2) {
                  p_upper += P.mass[q] * P.velocity[2 * q + 1];
                  m_upper += P.mass[q];
                }
              upper_m = m_upper;
              double drop = 0.0;
              for (Index q = 0; q < P.count; ++q)
                if (P.reference_position[2 * q + 1] > 0.2)
                  drop += P.mass[q] * (P.reference_position[2 * q + 1] - P.position[2 * q + 1]);
              upper_drop = drop / m_upper;
              const double dt = sv.time - t_prev;
              t_prev = sv.time;
              fall_v += kG * dt;
              free_fall += fall_v * dt;
              impulse += sv.conditions[0]->reactions()[1] * dt;
              const double balance = p_upper - (impulse - upper_m * kG * sv.time);
              worst_balance = std::max(worst_balance, std::fabs(balance));
            });
    const auto& P = solver.particles;
    double lower_y0 = 0.0, y = 0.0, lower_m = 0.0;
    for (Index q = 0; q < P.count; ++q)
      if (P.reference_position[2 * q + 1] < 0.2) {
        lower_y0 += P.mass[q] * P.reference_position[2 * q + 1];
        y += P.mass[q] * P.position[2 * q + 1];
        lower_m += P.mass[q];
      }
    lower_y0 /= lower_m;
    y /= lower_m;
    const double drop = lower_y0 - y;
    std::printf(
        "%s: lower body dropped %.6f mm (free fall %.6f mm); upper body momentum balance "
        "%.3g N s/m of its weight's impulse %.3g\n",
        one_field ? "wall on the upper field" : "wall on every field", 1e3 * drop, 1e3 * free_fall,
        worst_balance, upper_m * kG * solver.time);
    std::printf("  upper body dropped %.6f mm; the wall's impulse %.4f N s/m\n", 1e3 * upper_drop,
                impulse);
    if (one_field) {
      EXPECT_NEAR(drop, free_fall, 1e-9 * free_fall);
      EXPECT_LE(worst_balance, 1e-9 * upper_m * kG * solver.time);
      // and the upper body rests on the wall, which carries its weight (its elastic start
      // rings: the impulse is m g t within a few per cent)
      EXPECT_LT(upper_drop, 1e-2 * free_fall);
      EXPECT_NEAR(impulse, upper_m * kG * solver.time, 0.03 * upper_m * kG * solver.time);
      EXPECT_EQ(solver.particles.velocity_field_names.size(), 2u);
    } else {
      EXPECT_LT(drop, 0.9 * free_fall);  // held at its top: it only stretches
    }
  }
}

// Two bodies on two velocity fields that no wall holds apart move exactly as one body: the
// same model with one field gives the same particles to the bit.
TEST(RigidWall, VelocityFieldsNotHeldApartMoveAsOne) {
  auto model = [](const std::string& lower_field, const std::string& upper_field) {
    return YAML::Load(R"(
tsuchi: 1
dimension: 2
grid: {origin: [0, 0], extent: [0.3, 0.3], cell_size: 0.02}
shape_function: {type: gimp, variant: uGIMP}
materials:
  - {name: soil, law: drucker_prager, density: 1600, youngs_modulus: 1.0e6, poisson_ratio: 0.3,
     friction_angle: 30, dilatancy_angle: 0, cohesion: 100}
bodies:
  - {name: lower, material: soil, particles_per_cell: 2, )" +
                      lower_field + R"(box: {min: [0.06, 0.04], max: [0.2, 0.1]}}
  - {name: upper, material: soil, particles_per_cell: 2, )" +
                      upper_field +
                      R"(box: {min: [0.06, 0.1], max: [0.2, 0.16]}, velocity: [0.3, 0]}
conditions:
  - {name: floor, type: rigid_wall, corner: [0, 0.04], edge: [0.3, 0], normal: [0, 1], contact: no_slip}
  - {name: gravity, type: gravity, acceleration: [0, -9.81]}
time: {duration: 0.03, courant: 0.5}
)");
  };
  Registry registry;
  std::unique_ptr<Simulation> one, two;
  const Solver<2>& a = run(model("", ""), registry, one);
  const Solver<2>& b =
      run(model("velocity_field: bottom, ", "velocity_field: top, "), registry, two);
  ASSERT_EQ(a.particles.count, b.particles.count);
  ASSERT_EQ(b.particles.velocity_field_names.size(), 2u);
  EXPECT_GT(a.step, 50);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.particles.position, b.particles.position);
  EXPECT_EQ(a.particles.velocity, b.particles.velocity);
  EXPECT_EQ(a.particles.stress, b.particles.stress);
}

TEST(RigidWall, VelocityFieldErrorsSayWhatToDo) {
  Registry registry;
  auto load = [&](const std::string& wall) -> std::string {
    try {
      test::load(YAML::Load(elastic_soil_model("[0.2, 0.2]", R"(bodies:
  - {name: a, material: soil, velocity_field: left, box: {min: [0.04, 0.04], max: [0.1, 0.1]}}
  - {name: b, material: soil, box: {min: [0.1, 0.04], max: [0.16, 0.1]}}
conditions:
  - {name: floor, type: rigid_wall, corner: [0, 0.04], edge: [0.2, 0], normal: [0, 1], )" +
                                                                 wall + R"(}
time: {duration: 0.01}
)")),
                 "fields.yaml", registry);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string unknown = load("velocity_field: right");
  EXPECT_NE(unknown.find("velocity_field 'right': no body names this velocity field (bodies "
                         "name: left)"),
            std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("fields.yaml:"), std::string::npos) << unknown;
  const std::string both = load("velocity_field: left, behind: front_material");
  EXPECT_NE(both.find("remove one of the two"), std::string::npos) << both;
  EXPECT_EQ(load("velocity_field: left"), "");
}

// A block on field a, held by side walls on field a (so that field a is held apart at their
// nodes), stands on a floor that acts on every field: a rigid wall, or a `velocity` condition.
// A second body, on field b, slides into the block's right wall column. Where a field is held
// apart, the floor acts on each field there: every step the particles' momentum changes by
// the conditions' impulses, and nothing blows up. (Before, a floor on every field acted on the
// node's centre of mass only, which went to the fields not held: its impulse was lost where
// field a was alone, 4 % of the momentum, and a small mass of field b there was thrown at
// several m/s.) The balance is asserted to 1e-6 of a step's impulse: the lost impulse was
// 1e5 times that. Measured: 7e-10 (one field, the same model: 2e-12 with the rigid floor,
// 2e-11 with the velocity floor); what puts the two-field balance above round-off is not
// traced (contact with slivers of field b, 1e-4 of a node's mass, is involved: without it the
// balance is 1e-12).
TEST(RigidWall, ConstraintsOnEveryFieldHoldEachFieldWhereOneIsHeldApart) {
  const std::string floors[2] = {
      "  - {name: floor, type: rigid_wall, corner: [0, 0.04], edge: [0.4, 0], normal: [0, 1]}\n",
      "  - {name: floor, type: velocity, box_min: [0, 0], box_max: [0.4, 0.041], velocity_y: 0}\n"};
  for (const std::string& floor : floors) {
    YAML::Node s = YAML::Load(elastic_soil_model(
        "[0.4, 0.24]",
        R"(bodies:
  - {name: a, material: soil, particles_per_cell: 2, velocity_field: a, box: {min: [0.04, 0.04], max: [0.2, 0.12]}}
  - {name: b, material: soil, particles_per_cell: 2, velocity_field: b, box: {min: [0.22, 0.04], max: [0.3, 0.08]},
     velocity: [-0.05, 0]}
conditions:
)" + floor +
            R"(  - {name: left, type: rigid_wall, corner: [0.04, 0], edge: [0, 0.24], normal: [1, 0], velocity_field: a}
  - {name: right, type: rigid_wall, corner: [0.2, 0], edge: [0, 0.24], normal: [-1, 0], velocity_field: a}
  - {name: gravity, type: gravity, acceleration: [0, -9.81]}
time: {duration: 0.2, courant: 0.5}
)",
        "{type: gimp, variant: uGIMP}"));
    Registry registry;
    std::unique_ptr<Simulation> sim;
    MomentumBalance balance;
    double fastest = 0.0;
    run(s, registry, sim, [&](const Solver<2>& sv) {
      balance.observe(sv);
      for (Index q = 0; q < sv.particles.count; ++q)
        fastest = std::max(
            fastest, std::hypot(sv.particles.velocity[2 * q], sv.particles.velocity[2 * q + 1]));
    });
    const double worst = balance.worst, scale = balance.scale;
    std::printf(
        "floor %s: worst momentum balance %.3g of the step's largest impulse %.3g; "
        "fastest particle %.3f m/s\n",
        floor.find("velocity") != std::string::npos ? "velocity" : "rigid_wall", worst, scale,
        fastest);
    EXPECT_LE(worst, 1e-6 * scale);
    EXPECT_LT(fastest, 0.5);  // b slides in at 0.05 m/s; blow-ups reached 3 m/s
  }
}

// Bodies that all name one velocity field share one field: a wall on it acts on every body.
TEST(RigidWall, OneNamedVelocityFieldIsTheOnlyField) {
  Registry registry;
  std::unique_ptr<Simulation> sim;
  YAML::Node s = two_field_column(", velocity_field: upper");
  s["bodies"][0]["velocity_field"] = "upper";
  const Solver<2>& solver = run(s, registry, sim);
  EXPECT_EQ(solver.particles.field_count(), 1);
  EXPECT_TRUE(solver.particles.velocity_field.empty());
  double drop = 0.0, mass = 0.0;  // the lower body hangs from the wall: it barely moves
  for (Index q = 0; q < solver.particles.count; ++q)
    if (solver.particles.reference_position[2 * q + 1] < 0.2) {
      drop += solver.particles.mass[q] * (solver.particles.reference_position[2 * q + 1] -
                                          solver.particles.position[2 * q + 1]);
      mass += solver.particles.mass[q];
    }
  EXPECT_LT(drop / mass, 0.1 * 0.5 * kG * 0.05 * 0.05);
}

// The frictionless box under a top pressure and gravity (above), its soil in two halves on two
// velocity fields, each held by walls of its own that reach a cell past the interface: at the
// walls' nodes the halves are held apart and meet in frictionless contact, elsewhere they
// move as one. More than two cells from the side walls the stresses meet the one-dimensional
// theory to the one-field test's tolerance (1 % of p + rho g H). At the walls' nodes on the
// interface the halves may slip past each other (the contact is frictionless), which the one
// field cannot: there the error is 1.9 % against the one field's 0.8 %, bounded here by 2 %.
// The floor carries the load. (With the contact normal pointing the wrong way the upper
// half's corners sank into the lower half: particle volumes fell by 30 %.)
TEST(RigidWall, HalvesOnTwoFieldsInAFrictionlessBox) {
  const double p = 10e3, rho = 2000, H = 0.16, w = 0.16;
  auto model = [](bool two) {
    const std::string upper = two ? ", velocity_field: upper" : "";
    const std::string lower = two ? ", velocity_field: lower" : "";
    return YAML::Load(model_opening(2, "[0.24, 0.24]", "0.02", "{type: gimp, variant: uGIMP}",
                                    "soil",
                                    "density: 2000, youngs_modulus: 1.0e7, poisson_ratio: 0.3") +
                      R"(bodies:
  - {name: lower, material: soil, particles_per_cell: 2, box: {min: [0.04, 0.04], max: [0.2, 0.12]})" +
                      lower + R"(}
  - {name: upper, material: soil, particles_per_cell: 2, box: {min: [0.04, 0.12], max: [0.2, 0.2]})" +
                      upper + R"(}
conditions:
  - {name: floor, type: rigid_wall, corner: [0, 0.04], edge: [0.24, 0], normal: [0, 1])" +
                      lower + R"(}
  - {name: lower_left, type: rigid_wall, corner: [0.04, 0], edge: [0, 0.14], normal: [1, 0])" +
                      lower + R"(}
  - {name: lower_right, type: rigid_wall, corner: [0.2, 0], edge: [0, 0.14], normal: [-1, 0])" +
                      lower + R"(}
  - {name: upper_left, type: rigid_wall, corner: [0.04, 0.1], edge: [0, 0.14], normal: [1, 0])" +
                      upper + R"(}
  - {name: upper_right, type: rigid_wall, corner: [0.2, 0.1], edge: [0, 0.14], normal: [-1, 0])" +
                      upper + R"(}
  - {name: gravity, type: gravity, acceleration: [0, -9.81], amplitude: {half_cosine_ramp: 0.02}}
  - {name: pressure, type: traction, traction: [0, -10.0e3], surface: y_max,
     box_min: [0.04, 0.195], box_max: [0.20, 0.20], amplitude: {half_cosine_ramp: 0.02}}
  - {name: damping, type: local_damping, coefficient: 0.8, end_time: 0.2}
time: {duration: 0.22, courant: 0.5}
)");
  };
  Registry registry;
  std::unique_ptr<Simulation> one, two;
  const Solver<2>& a = run(model(false), registry, one);
  const Solver<2>& b = run(model(true), registry, two);
  ASSERT_EQ(b.particles.velocity_field_names.size(), 2u);
  const double nu = 0.3, top = 0.2, h = 0.02, scale = p + rho * kG * H;
  auto worst_error = [&](const Solver<2>& solver, double& smallest_volume_ratio, double margin) {
    const auto& P = solver.particles;
    double worst = 0.0;
    smallest_volume_ratio = 1.0;
    for (Index q = 0; q < P.count; ++q) {
      smallest_volume_ratio = std::min(smallest_volume_ratio, P.volume[q] / (P.mass[q] / rho));
      const double x = P.reference_position[2 * q], y = P.reference_position[2 * q + 1];
      if (y > top - h) continue;  // the loaded top cell
      if (x < 0.04 + margin || x > 0.2 - margin) continue;
      const double syy = -(p + rho * kG * (top - y));
      worst = std::max(worst, std::fabs(P.stress[q * kVoigt + YY] - syy));
      worst = std::max(worst, std::fabs(P.stress[q * kVoigt + XX] - nu / (1 - nu) * syy));
    }
    return worst;
  };
  double ratio_one = 0.0, ratio_two = 0.0;
  const double error_one = worst_error(a, ratio_one, 0.0),
               error_two = worst_error(b, ratio_two, 0.0);
  const double interior_two = worst_error(b, ratio_two, 2 * h);
  double floor = 0.0;
  for (std::size_t c = 0; c < b.conditions.size(); ++c)
    if (b.conditions[c].name == "floor") floor = b.conditions[c]->reactions()[1];
  const double load = p * w + rho * kG * w * H;
  std::printf(
      "max stress error against theory: one field %.3f %%, two fields %.3f %% (%.3f %% "
      "beyond two cells from the walls) of p + rho g H; smallest volume ratio %.5f / "
      "%.5f; floor %.2f N/m (load %.2f)\n",
      100 * error_one / scale, 100 * error_two / scale, 100 * interior_two / scale, ratio_one,
      ratio_two, floor, load);
  EXPECT_LE(interior_two, 0.01 * scale);
  EXPECT_LE(error_two, 0.02 * scale);
  EXPECT_GT(ratio_two, 0.99);  // elastic: |eps_v| ~ 2e-3 at the floor
  EXPECT_NEAR(floor, load, 0.005 * load);
}
