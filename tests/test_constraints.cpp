// Constraints applied by the core (docs/theory.md, "Constraints"): a prescribed component
// against a contact whose normal is not aligned with it, contradicting prescriptions,
// several contact rows on one node in any order, the reaction booked once, the two-sided hold
// after the MUSL re-map; and the plugin guide's constraint plugin (a Coulomb floor, built from
// tests/plugins/coulomb_floor.cpp) under a block sliding on it, against the Coulomb law.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "support.hpp"
#include "tsuchi/constraints.hpp"
#include "tsuchi/error.hpp"

namespace {

using namespace tsuchi;

// A 2 x 2 cell grid with one node of mass m moving at v after the grid update (eq. 63), having
// had v0 after P2G.
struct OneNode {
  Grid<2> grid;
  NodeId node = 4;  // the centre node
  double m = 2.0, dt = 0.01;
  OneNode(Vec<2> v0, Vec<2> v) {
    GridGeometry<2> g;
    g.cells = {2, 2};
    g.nodes = {3, 3};
    grid.allocate(g);
    grid.mass[node] = m;
    for (int d = 0; d < 2; ++d) {
      grid.velocity[node * 2 + d] = v0[d];  // after P2G, when the rows are prepared
    }
    v_after_update = v;
  }
  Vec<2> v_after_update;
  void grid_update() {  // eqs. 62-63 for the node: a = (v - v0) / dt, v^L = v
    for (int d = 0; d < 2; ++d) {
      grid.acceleration[node * 2 + d] = (v_after_update[d] - grid.velocity[node * 2 + d]) / dt;
      grid.velocity[node * 2 + d] = v_after_update[d];
    }
  }
  Vec<2> velocity() const { return {grid.velocity[node * 2], grid.velocity[node * 2 + 1]}; }
};

std::string kNames(int owner) {  // the constraints' names in messages
  const char* names[] = {"first", "second", "third"};
  return names[owner];
}

TEST(Constraints, PrescribedComponentAgainstAnInclinedContact) {
  // v_x prescribed to 0.1; a frictionless body at rest with normal (1, 1)/sqrt 2 that the
  // node approaches. The contact may change v_y only: v = (0.1, -0.1), (v - V) . n = 0.
  const double s = 1.0 / std::sqrt(2.0);
  for (const int fixed_owner : {0, 1}) {  // the order the two are listed in does not matter
    OneNode c({0.3, -0.5}, {0.3, -1.0});
    ConstraintSolver<2> solver;
    solver.begin(3);
    solver.rows_of(fixed_owner).fix(c.node, 0, 0.1);
    solver.rows_of(1 - fixed_owner)
        .contact(c.node, -1, {s, s}, {0.0, 0.0}, ContactRule::frictionless);
    solver.prepare(c.grid, kNames);
    c.grid_update();
    solver.constrain_grid_velocity(c.grid, c.dt);
    const Vec<2> v = c.velocity();
    EXPECT_EQ(v[0], 0.1);
    EXPECT_NEAR(v[1], -0.1, 1e-15);
    // The frictionless body pushes along n only, with m N n, N = -u / (n_y n_y) its impulse
    // per unit mass, u = (0.1 - 1.0) / sqrt 2 the approach; the prescription holds the x part;
    // it books its own m (0.1 - 0.3) / dt less that. The two sum to the node's change of
    // momentum.
    const double N = 0.9 * s / (s * s);
    EXPECT_NEAR(solver.force(1 - fixed_owner)[0], c.m * N * s / c.dt, 1e-9);
    EXPECT_NEAR(solver.force(1 - fixed_owner)[1], c.m * N * s / c.dt, 1e-9);
    EXPECT_NEAR(solver.force(fixed_owner)[0], c.m * (0.1 - 0.3 - N * s) / c.dt, 1e-9);
    EXPECT_EQ(solver.force(fixed_owner)[1], 0.0);
    // the acceleration is consistent with the velocity mapped from the particles
    EXPECT_NEAR(c.grid.acceleration[c.node * 2], (0.1 - 0.3) / c.dt, 1e-12);
    EXPECT_NEAR(c.grid.acceleration[c.node * 2 + 1], (-0.1 + 0.5) / c.dt, 1e-12);
  }
}

TEST(Constraints, APrescriptionIntoABodyWins) {
  // v_y prescribed to -0.5 into a floor (normal +y): the contact cannot act on a prescribed
  // component; the prescription holds and the contact books nothing.
  OneNode c({0.2, 0.0}, {0.2, -0.3});
  ConstraintSolver<2> solver;
  solver.begin(3);
  solver.rows_of(0).contact(c.node, -1, {0.0, 1.0}, {0.0, 0.0}, ContactRule::no_slip);
  solver.rows_of(1).fix(c.node, 1, -0.5);
  solver.prepare(c.grid, kNames);
  c.grid_update();
  solver.constrain_grid_velocity(c.grid, c.dt);
  EXPECT_EQ(c.velocity()[0], 0.2);  // no-slip would have removed it: the contact did not act
  EXPECT_EQ(c.velocity()[1], -0.5);
  EXPECT_EQ(solver.force(0)[0], 0.0);
  EXPECT_EQ(solver.force(0)[1], 0.0);
}

TEST(Constraints, ABodyThatCannotActLeavesTheOthersToAct) {
  // v_y prescribed to -0.5 into a floor (normal +y), and a side wall (normal +x) that the node
  // approaches at 0.1 m/s: the floor cannot act, the wall still does.
  OneNode c({-0.1, 0.0}, {-0.1, -0.3});
  ConstraintSolver<2> solver;
  solver.begin(3);
  solver.rows_of(0).contact(c.node, -1, {0.0, 1.0}, {0.0, 0.0}, ContactRule::frictionless);
  solver.rows_of(1).contact(c.node, -1, {1.0, 0.0}, {0.0, 0.0}, ContactRule::frictionless);
  solver.rows_of(2).fix(c.node, 1, -0.5);
  solver.prepare(c.grid, kNames);
  c.grid_update();
  solver.constrain_grid_velocity(c.grid, c.dt);
  EXPECT_EQ(c.velocity()[0], 0.0);
  EXPECT_EQ(c.velocity()[1], -0.5);
  EXPECT_EQ(solver.force(0)[1], 0.0);
  EXPECT_NEAR(solver.force(1)[0], c.m * 0.1 / c.dt, 1e-12);
}

TEST(Constraints, CoulombAgainstAPrescribedComponentIn3D) {
  // 3-D: v_z prescribed; a Coulomb body (mu = 0.2) with normal (0, 1, 1)/sqrt 2 moving along x.
  // After the grid update (v - V) . n = 0, the prescribed component is kept, the body's force
  // has a tangential part of at most mu times its normal part, and the two constraints'
  // forces sum to the node's change of momentum.
  GridGeometry<3> g;
  g.cells = {2, 2, 2};
  g.nodes = {3, 3, 3};
  Grid<3> grid;
  grid.allocate(g);
  const NodeId node = 13;
  const double m = 3.0, dt = 0.01, s = 1.0 / std::sqrt(2.0), mu = 0.2;
  grid.mass[node] = m;
  const double v0[3] = {0.4, -0.2, 0.1}, vL[3] = {0.5, -0.6, -0.3};
  for (int d = 0; d < 3; ++d) grid.velocity[node * 3 + d] = v0[d];
  ConstraintSolver<3> solver;
  solver.begin(3);
  solver.rows_of(0).contact(node, -1, {0.0, s, s}, {0.05, 0.0, 0.0}, ContactRule::coulomb, mu);
  solver.rows_of(1).fix(node, 2, 0.02);
  solver.prepare(grid, kNames);
  for (int d = 0; d < 3; ++d) {
    grid.acceleration[node * 3 + d] = (vL[d] - v0[d]) / dt;
    grid.velocity[node * 3 + d] = vL[d];
  }
  solver.constrain_grid_velocity(grid, dt);
  const double* v = &grid.velocity[node * 3];
  EXPECT_EQ(v[2], 0.02);
  EXPECT_NEAR((v[1] - 0.0) * s + (v[2] - 0.0) * s, 0.0, 1e-15);
  const double* F = solver.force(0);
  const double normal = F[1] * s + F[2] * s;
  double tangential = 0.0;
  for (int d = 0; d < 3; ++d) {
    const double n = d == 0 ? 0.0 : s;
    tangential += (F[d] - normal * n) * (F[d] - normal * n);
  }
  EXPECT_GT(normal, 0.0);
  EXPECT_LE(std::sqrt(tangential), mu * normal * (1.0 + 1e-12));
  EXPECT_GT(std::sqrt(tangential), 0.0);  // it slides (0.45 m/s relative along x)
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(solver.force(0)[d] + solver.force(1)[d], m * (v[d] - vL[d]) / dt, 1e-9);
}

TEST(Constraints, ARowOnTheOnlyFieldActsOnTheNodeAndBadFieldsAreRefused) {
  OneNode c({0.0, 0.0}, {0.0, -0.2});
  ConstraintSolver<2> solver;
  solver.begin(3);
  solver.rows_of(0).contact(c.node, 0, {0.0, 1.0}, {0.0, 0.0}, ContactRule::frictionless);
  solver.prepare(c.grid, kNames);  // field 0 of a one-field grid: the node's material
  c.grid_update();
  solver.constrain_grid_velocity(c.grid, c.dt);
  EXPECT_EQ(c.velocity()[1], 0.0);
  ConstraintSolver<2> bad;
  bad.begin(3);
  bad.rows_of(1).contact(c.node, -2, {0.0, 1.0}, {0.0, 0.0}, ContactRule::frictionless);
  EXPECT_THROW(bad.prepare(c.grid, kNames), RunError);
}

TEST(Constraints, TheReMapHoldsOnlyTheFieldsARowActedOn) {
  // Two velocity fields at a node, field 1 held apart by a row of its own (a wall it moves
  // away from). A no-slip floor on all fields acts on field 0, which approaches it, and not on
  // field 1, which leaves it. After the re-map the floor holds field 0 again and leaves field 1
  // alone, although field 1 now approaches it.
  GridGeometry<2> g;
  g.cells = {2, 2};
  g.nodes = {3, 3};
  Grid<2> grid;
  grid.allocate(g, 2);
  const NodeId node = 4;
  const double m0 = 2.0, m1 = 1.0, dt = 0.01;
  const double v0[2] = {0.1, -0.2}, v1[2] = {0.3, 0.1};
  const Index k0 = grid.field_node(0, node), k1 = grid.field_node(1, node);
  grid.mass[node] = m0 + m1;
  grid.field_mass[k0] = m0;
  grid.field_mass[k1] = m1;
  auto set = [&](const double* a, const double* b) {
    for (int d = 0; d < 2; ++d) {
      grid.field_velocity[k0 * 2 + d] = a[d];
      grid.field_velocity[k1 * 2 + d] = b[d];
      grid.velocity[node * 2 + d] = (m0 * a[d] + m1 * b[d]) / (m0 + m1);
    }
  };
  set(v0, v1);
  ConstraintSolver<2> solver;
  solver.begin(3);
  solver.rows_of(0).contact(node, 1, {1.0, 0.0}, {0.0, 0.0}, ContactRule::frictionless);
  solver.rows_of(1).contact(node, -1, {0.0, 1.0}, {0.0, 0.0}, ContactRule::no_slip);
  solver.prepare(grid, kNames);
  EXPECT_NE(grid.held[node] & 2u, 0u);  // field 1 held apart
  solver.constrain_grid_velocity(grid, dt);
  EXPECT_EQ(grid.field_velocity[k0 * 2], 0.0);  // field 0 stopped by the no-slip floor
  EXPECT_EQ(grid.field_velocity[k0 * 2 + 1], 0.0);
  EXPECT_EQ(grid.field_velocity[k1 * 2], v1[0]);  // field 1 untouched
  EXPECT_EQ(grid.field_velocity[k1 * 2 + 1], v1[1]);
  const double r0[2] = {0.05, 0.02}, r1[2] = {0.2, -0.05};  // re-mapped
  set(r0, r1);
  solver.constrain_remapped_velocity(grid);
  EXPECT_EQ(grid.field_velocity[k0 * 2], 0.0);  // held again, two-sided
  EXPECT_EQ(grid.field_velocity[k0 * 2 + 1], 0.0);
  EXPECT_EQ(grid.field_velocity[k1 * 2], r1[0]);  // the floor did not act on field 1
  EXPECT_EQ(grid.field_velocity[k1 * 2 + 1], r1[1]);
}

TEST(Constraints, ContradictingPrescriptionsAreRefused) {
  OneNode c({0.0, 0.0}, {0.0, 0.0});
  ConstraintSolver<2> solver;
  solver.begin(3);
  solver.rows_of(2).fix(c.node, 1, 0.0);
  solver.rows_of(0).fix(c.node, 1, -0.1);
  try {
    solver.prepare(c.grid, kNames);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'first' and 'third'"), std::string::npos) << m;
    EXPECT_NE(m.find("velocity_y"), std::string::npos) << m;
    EXPECT_NE(m.find("(1, 1) m"), std::string::npos) << m;
  }
}

// The opening of the small column scenarios below: grid, material, body (seven lines).
constexpr const char* kColumnOpening = R"(tsuchi: 1
dimension: 2
grid: {origin: [0, 0], extent: [0.4, 0.4], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0, 0], max: [0.4, 0.2]}}
)";

TEST(Constraints, ContradictingSupportsAreRefusedWhereTheFileSaysThem) {
  // A new user's column: a fixed base and a box driving the lower left corner down. Loading it
  // (run or check) stops with exit 2 at the second condition, naming both and the node.
  const std::string dir = test::temporary_directory("contradiction");
  const std::string file = dir + "/column.yaml";
  FILE* f = std::fopen(file.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs(kColumnOpening, f);
  std::fputs(R"(conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: push, type: velocity, box_min: [0, 0], box_max: [0.1, 0.1], velocity_y: -0.1}
time: {duration: 0.01}
)",
             f);
  std::fclose(f);
  for (const std::string command : {"run --quiet", "check"}) {
    const auto r = test::run_app(command + " " + file);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("column.yaml:10:5: the conditions 'base' and 'push' prescribe "
                            "velocity_y of the node at (0, 0) m"),
              std::string::npos)
        << r.output;
  }
}

TEST(Constraints, SupportsOfDifferentStagesMayDisagree) {
  // A stage's conditions act only while it runs: a support held in the first stage and driven
  // in the second is no contradiction; in one stage it is.
  const auto scenario = [](const std::string& second_stage_conditions) {
    return std::string(kColumnOpening) + R"(stages:
  - name: held
    duration: 0.01
    conditions:
      - {name: base, type: velocity, face: y_min, velocity_y: 0}
)" + second_stage_conditions +
           "time: {}\n";
  };
  const std::string push = "      - {name: push, type: velocity, face: y_min, velocity_y: -0.1}\n";
  EXPECT_EQ(
      test::error_of(scenario("  - name: driven\n    duration: 0.01\n    conditions:\n" + push)),
      "(no error)");
  const std::string together = test::error_of(scenario(push));
  EXPECT_NE(together.find("case.yaml:13:9: the conditions 'base' and 'push' prescribe velocity_y"),
            std::string::npos)
      << together;
  // A condition outside the stages acts in every stage: against one inside a stage it is
  // refused at the stage's condition.
  const std::string every = std::string(kColumnOpening) +
                            "conditions:\n"
                            "  - {name: base, type: velocity, face: y_min, velocity_y: 0}\n"
                            "stages:\n"
                            "  - name: driven\n"
                            "    duration: 0.01\n"
                            "    conditions:\n" +
                            push + "time: {}\n";
  const std::string e = test::error_of(every);
  EXPECT_NE(e.find("case.yaml:14:9: the conditions 'base' and 'push' prescribe velocity_y"),
            std::string::npos)
      << e;
}

TEST(Constraints, AComponentPrescribedTwiceIsBookedOnce) {
  // Two supports that agree on a shared node: the first listed books the reaction, the
  // other nothing, and their sum is the impulse the node received.
  OneNode c({0.4, 0.0}, {0.7, 0.0});
  ConstraintSolver<2> solver;
  solver.begin(3);
  solver.rows_of(1).fix(c.node, 0, 0.0);
  solver.rows_of(0).fix(c.node, 0, 0.0);
  solver.prepare(c.grid, kNames);
  c.grid_update();
  solver.constrain_grid_velocity(c.grid, c.dt);
  EXPECT_EQ(c.velocity()[0], 0.0);
  EXPECT_NEAR(solver.force(0)[0], c.m * (0.0 - 0.7) / c.dt, 1e-12);
  EXPECT_EQ(solver.force(1)[0], 0.0);
}

// A mirror (a face holding only its normal component at 0): the particles beside it keep their
// velocity, a = 0, not the jump from the velocity mapped to the node (docs/theory.md, "Supports
// and mirrors"); the reaction is the force that stops the node's acceleration. Where a
// support prescribes the same component too, it is the mirror's.
TEST(Constraints, AMirrorLeavesTheParticlesTheirVelocity) {
  for (const bool with_support : {false, true}) {
    OneNode c({0.3, -0.5}, {0.5, -1.0});
    ConstraintSolver<2> solver;
    solver.begin(3);
    if (with_support) solver.rows_of(0).fix(c.node, 0, 0.0);  // listed first
    solver.rows_of(1).fix(c.node, 0, 0.0, true);
    solver.prepare(c.grid, kNames);
    c.grid_update();
    solver.constrain_grid_velocity(c.grid, c.dt);
    EXPECT_EQ(c.velocity()[0], 0.0);
    EXPECT_EQ(c.grid.acceleration[c.node * 2], 0.0);
    // the grid update's acceleration was (0.5 - 0.3) / dt
    const int booked = with_support ? 0 : 1;
    EXPECT_NEAR(solver.force(booked)[0], -c.m * 0.2 / c.dt, 1e-9);
    EXPECT_EQ(c.velocity()[1], -1.0);  // the free component untouched
  }
  // the same row as a support: the jump from the mapped 0.3
  OneNode c({0.3, -0.5}, {0.5, -1.0});
  ConstraintSolver<2> solver;
  solver.begin(3);
  solver.rows_of(0).fix(c.node, 0, 0.0);
  solver.prepare(c.grid, kNames);
  c.grid_update();
  solver.constrain_grid_velocity(c.grid, c.dt);
  EXPECT_NEAR(c.grid.acceleration[c.node * 2], -0.3 / c.dt, 1e-12);
  EXPECT_NEAR(solver.force(0)[0], c.m * (-0.3 - 0.2) / c.dt, 1e-9);
}

TEST(Constraints, SeveralContactsOnANodeGiveOneResultInAnyOrder) {
  // Three bodies (a floor, a wall, an incline) moving, Coulomb and no-slip rules: every
  // listing order gives the same velocity to the bit, and the node approaches none after.
  const double s = 1.0 / std::sqrt(2.0);
  struct Body {
    Vec<2> normal, velocity;
    ContactRule rule;
    double friction;
  };
  const Body bodies[3] = {{{0.0, 1.0}, {0.05, 0.0}, ContactRule::coulomb, 0.3},
                          {{1.0, 0.0}, {0.0, 0.02}, ContactRule::frictionless, 0.0},
                          {{s, s}, {0.0, 0.0}, ContactRule::no_slip, 0.0}};
  int order[3] = {0, 1, 2};
  Vec<2> first{};
  double total[2] = {};
  bool have_first = false;
  do {
    OneNode c({-0.3, -0.4}, {-0.6, -0.8});
    ConstraintSolver<2> solver;
    solver.begin(3);
    for (int k = 0; k < 3; ++k) {
      const Body& b = bodies[order[k]];
      solver.rows_of(k).contact(c.node, -1, b.normal, b.velocity, b.rule, b.friction);
    }
    solver.prepare(c.grid, kNames);
    c.grid_update();
    solver.constrain_grid_velocity(c.grid, c.dt);
    const Vec<2> v = c.velocity();
    for (const Body& b : bodies) {
      double u = 0.0;
      for (int d = 0; d < 2; ++d) u += (v[d] - b.velocity[d]) * b.normal[d];
      EXPECT_GE(u, -1e-14);
    }
    double sum[2] = {};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 2; ++d) sum[d] += solver.force(k)[d];
    if (!have_first) {
      first = v;
      total[0] = sum[0], total[1] = sum[1];
      have_first = true;
    }
    EXPECT_EQ(v[0], first[0]);
    EXPECT_EQ(v[1], first[1]);
    for (int d = 0; d < 2; ++d) {  // the booked impulses are the node's change of momentum
      EXPECT_NEAR(sum[d], c.m * (v[d] - c.v_after_update[d]) / c.dt, 1e-12);
      EXPECT_NEAR(sum[d], total[d], 1e-12);
    }
  } while (std::next_permutation(order, order + 3));
}

TEST(Constraints, TheReMapHoldsTheStateOfTheGridUpdate) {
  // After the re-map (eq. 66) a row that acted holds again, two-sided: the normal relative
  // velocity is zero, and where it stuck (no-slip; Coulomb within mu) the tangential one too;
  // a frictionless or sliding row keeps the re-mapped tangential velocity; a row that did not
  // act leaves the node alone.
  for (const ContactRule rule : {ContactRule::no_slip, ContactRule::frictionless}) {
    OneNode c({0.2, -0.1}, {0.2, -0.3});
    ConstraintSolver<2> solver;
    solver.begin(3);
    solver.rows_of(0).contact(c.node, -1, {0.0, 1.0}, {0.1, 0.0}, rule);
    solver.prepare(c.grid, kNames);
    c.grid_update();
    solver.constrain_grid_velocity(c.grid, c.dt);
    c.grid.velocity[c.node * 2] = 0.25;  // re-mapped: the particles moved on
    c.grid.velocity[c.node * 2 + 1] = 0.05;
    solver.constrain_remapped_velocity(c.grid);
    EXPECT_EQ(c.velocity()[1], 0.0);  // held, although it now moves away
    EXPECT_EQ(c.velocity()[0], rule == ContactRule::no_slip ? 0.1 : 0.25);
  }
  // Coulomb, mu = 0.5: approaching at 0.2 m/s, it sticks where the slip is within 0.1 m/s
  // (held after the re-map at the floor's tangential velocity) and slides beyond it (the
  // re-mapped tangential velocity kept).
  for (const double slip : {0.05, 0.3}) {
    OneNode c({0.1 + slip, 0.0}, {0.1 + slip, -0.2});
    ConstraintSolver<2> solver;
    solver.begin(3);
    solver.rows_of(0).contact(c.node, -1, {0.0, 1.0}, {0.1, 0.0}, ContactRule::coulomb, 0.5);
    solver.prepare(c.grid, kNames);
    c.grid_update();
    solver.constrain_grid_velocity(c.grid, c.dt);
    EXPECT_NEAR(c.velocity()[0], slip < 0.1 ? 0.1 : 0.1 + slip - 0.1, 1e-15);
    c.grid.velocity[c.node * 2] = 0.25;
    c.grid.velocity[c.node * 2 + 1] = 0.05;
    solver.constrain_remapped_velocity(c.grid);
    EXPECT_EQ(c.velocity()[1], 0.0);
    EXPECT_EQ(c.velocity()[0], slip < 0.1 ? 0.1 : 0.25);
  }
  OneNode c({0.2, 0.1}, {0.2, 0.3});  // moving away from the floor: the row never acts
  ConstraintSolver<2> solver;
  solver.begin(3);
  solver.rows_of(0).contact(c.node, -1, {0.0, 1.0}, {0.0, 0.0}, ContactRule::no_slip);
  solver.prepare(c.grid, kNames);
  c.grid_update();
  solver.constrain_grid_velocity(c.grid, c.dt);
  c.grid.velocity[c.node * 2 + 1] = -0.05;
  solver.constrain_remapped_velocity(c.grid);
  EXPECT_EQ(c.velocity()[1], -0.05);
}

std::string exact(double x) {  // a number as YAML text that reads back to the same double
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

TEST(Constraints, APluginFloorSlidesABlockByCoulombsLaw) {
  // A block on the floor under gravity tilted by theta (an incline), tan theta > mu: it
  // slides with a = g (sin theta - mu cos theta). Gravity rises over 0.1 s (some 20 periods of
  // the block's first mode: applied at once, the block bounces, the normal force swings
  // between about 0 and 2 W cos(theta) and nodes stick at its peaks); then the floor never
  // sticks and its friction is mu N in every step. Each step the friction the floor books is
  // mu times its normal force; over the run the block's momentum along the floor is
  // M g sin(theta) t less mu times the normal impulse.
  const double theta = 30.0 * M_PI / 180.0, mu = 0.1, g = 9.81;
  // The floor is the plugin guide's example, built as a plugin (tests/plugins/coulomb_floor.cpp).
  const std::string text = "tsuchi: 1\nplugin_path: [" +
                           test::binary_path("tests/plugins/coulomb_floor") + R"(]
dimension: 2
grid: {origin: [0, 0], extent: [3.0, 0.6], cell_size: 0.05}
shape_function: linear
materials:
  - {name: soil, law: linear_elastic, density: 2000, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.0], max: [0.6, 0.2]}}
conditions:
  - {type: gravity, acceleration: [)" +
                           exact(g * std::sin(theta)) + ", " + exact(-g * std::cos(theta)) +
                           R"(], amplitude: {half_cosine_ramp: 0.1}}
  - {name: floor, type: coulomb_floor, friction_coefficient: )" +
                           exact(mu) + R"(}
time: {duration: 0.3}
)";
  Registry registry;
  auto sim = load_scenario_text(text, "floor.yaml", registry);
  auto& sv = test::as<2>(*sim).solver;
  double floor_impulse[2] = {}, gravity_impulse[2] = {}, worst_ratio = 0.0, before = 0.0;
  bool sliding = true;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& s) {
    const double* f = s.conditions[1]->reactions();        // the floor's force, the last step
    const double* gravity = s.conditions[0]->reactions();  // the body force, the last step
    const double dt = s.time - before;
    before = s.time;
    if (f[1] > 0.0) worst_ratio = std::max(worst_ratio, std::fabs(f[0]) / f[1]);
    sliding = sliding && (f[1] <= 0.0 || std::fabs(std::fabs(f[0]) / f[1] - mu) < 1e-9 * mu);
    for (int d = 0; d < 2; ++d) {
      floor_impulse[d] += f[d] * dt;
      gravity_impulse[d] += gravity[d] * dt;
    }
  });
  double mass = 0.0, momentum[2] = {};
  for (Index p = 0; p < sv.particles.count; ++p) {
    mass += sv.particles.mass[p];
    for (int d = 0; d < 2; ++d)
      momentum[d] += sv.particles.mass[p] * sv.particles.velocity[2 * p + d];
  }
  const double t = sv.time, weight = mass * g;
  std::printf("friction / normal force: max %.12f (mu = %.2f); floor impulse %.6f, %.6f N s/m\n",
              worst_ratio, mu, floor_impulse[0], floor_impulse[1]);
  EXPECT_LE(worst_ratio, mu * (1.0 + 1e-12));  // never more than mu N
  EXPECT_TRUE(sliding);                        // and always mu N: it slides throughout
  // Momentum balance of the block (gravity and the floor's impulses), to round-off.
  for (int d = 0; d < 2; ++d)
    EXPECT_NEAR(momentum[d], gravity_impulse[d] + floor_impulse[d], 1e-9 * weight * t);
  // Coulomb's law: friction = mu N, and the normal impulse is W cos(theta) times the
  // integral of the ramp less the block's momentum normal to the floor (bounded), so the
  // momentum along the floor is M g (sin theta - mu cos theta) times that integral to within
  // mu |P_y| (and the ramp's midpoint sums, O(dt^2)).
  const double ramp = 0.1, loaded = 0.5 * ramp + (t - ramp);  // the integral of the ramp
  const double expected = weight * (std::sin(theta) - mu * std::cos(theta)) * loaded;
  std::printf("momentum along the floor %.6f, Coulomb %.6f, mu |P_y| %.2e N s/m\n", momentum[0],
              expected, mu * std::fabs(momentum[1]));
  EXPECT_NEAR(momentum[0], expected, mu * std::fabs(momentum[1]) + 1e-6 * expected);
  EXPECT_GT(momentum[0], 0.5 * expected);  // it moved
}

}  // namespace
