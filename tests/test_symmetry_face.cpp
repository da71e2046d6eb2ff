// A symmetry face is the mirror (issue 22, part 3; docs/theory.md, "Why the prescription's own
// acceleration"): the sand column of share/scenarios/examples/sand_column_collapse.yaml
// (Drucker-Prager, phi = 33 deg, h = 0.01 m, 2 particles per cell, FLIP, a `velocity` face
// v_x = 0 at x = 0) collapses as the right half of the full column, mirrored about x = 0, does:
//  - with linear shapes every particle's position, velocity and stress after the 0.5 s of the
//    collapse equal those of its twin in the full model to round-off grown by the plastic
//    decisions (positions within 1e-4 h, velocities within 1e-6 m/s; measured 2e-11 h and
//    2e-11 m/s), with FLIP, PIC and XPIC(5);
//  - with cpGIMP, whose domains are clipped at the face (no mirror there), the top of the
//    particle column beside the face is the full model's within a tenth of a cell (measured
//    0.005 h).
// Under the old rule for prescribed components (a = (v - v^k) / dt) the column beside the face
// ended two cells above its twin (0.1425 against 0.1218 m with cpGIMP, 0.1531 against 0.1335 m
// with linear shapes): the needle of issue 22.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "support.hpp"

namespace {

using namespace tsuchi;

constexpr double kCell = 0.01;  // [m]

struct Twin {
  double max_position = 0.0;  // largest |x_half - x_full| [m]
  double max_velocity = 0.0;  // [m/s]
  double max_stress = 0.0;    // largest |sigma_half - sigma_full| [Pa]
  double stress_scale = 0.0;  // largest |sigma| [Pa]
  double face_top = 0.0;      // top of the particle column beside the face, half model [m]
  double twin_top = 0.0;      // the same column in the full model [m]
};

// The particles' state at the end, keyed by their reference position on the lattice.
using State = std::map<std::pair<long, long>, std::vector<double>>;

// The run, with the lowest particle y over every step [m].
State run(YAML::Node s, double* lowest = nullptr) {
  Registry registry;
  auto sim = test::load(s, "examples/sand_column_collapse.yaml", registry);
  double low = INFINITY;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    for (Index i = 0; i < sv.particles.count; ++i)
      low = std::min(low, sv.particles.position[2 * i + 1]);
  });
  if (lowest) *lowest = low;
  const Particles<2>& p = test::as<2>(*sim).solver.particles;
  State state;
  for (Index i = 0; i < p.count; ++i) {
    const auto key = std::make_pair(std::lround(p.reference_position[2 * i] / (0.25 * kCell)),
                                    std::lround(p.reference_position[2 * i + 1] / (0.25 * kCell)));
    std::vector<double> v = {p.position[2 * i], p.position[2 * i + 1], p.velocity[2 * i],
                             p.velocity[2 * i + 1]};
    for (int k = 0; k < kVoigt; ++k) v.push_back(p.stress[i * kVoigt + k]);
    state[key] = v;
  }
  return state;
}

Twin compare(const std::string& shape, const std::string& transfer = "{scheme: flip}") {
  YAML::Node half = test::read_yaml("share/scenarios/examples/sand_column_collapse.yaml");
  half.remove("output");
  half["shape_function"] = YAML::Load(shape);
  half["velocity_transfer"] = YAML::Load(transfer);
  YAML::Node full = YAML::Clone(half);  // mirrored about x = 0, no symmetry face
  full["grid"]["origin"][0] = -0.8;
  full["grid"]["extent"][0] = 1.6;
  full["bodies"][0]["box"]["min"][0] = -0.1;
  YAML::Node conditions;
  for (const YAML::Node& c : half["conditions"])
    if (c["name"].as<std::string>() != "symmetry") conditions.push_back(c);
  full["conditions"] = conditions;
  const State a = run(half), b = run(full);
  Twin t;
  for (const auto& [key, v] : a) {
    const auto twin = b.find(key);
    EXPECT_NE(twin, b.end());
    if (twin == b.end()) continue;
    const std::vector<double>& w = twin->second;
    for (int d = 0; d < 2; ++d) {
      t.max_position = std::max(t.max_position, std::fabs(v[d] - w[d]));
      t.max_velocity = std::max(t.max_velocity, std::fabs(v[2 + d] - w[2 + d]));
    }
    for (int k = 0; k < kVoigt; ++k) {
      t.max_stress = std::max(t.max_stress, std::fabs(v[4 + k] - w[4 + k]));
      t.stress_scale = std::max(t.stress_scale, std::fabs(w[4 + k]));
    }
    if (key.first == 1) {  // the particle column at x0 = h / 4, beside the face
      t.face_top = std::max(t.face_top, v[1]);
      t.twin_top = std::max(t.twin_top, w[1]);
    }
  }
  EXPECT_EQ(2 * a.size(), b.size());
  std::printf(
      "%s, %s: half against full, |dx| %.2e h, |dv| %.2e m/s, |dsigma| %.2e of %.3g Pa; the "
      "column beside the face tops at %.4f m, its twin at %.4f m (%+.3f h)\n",
      shape.c_str(), transfer.c_str(), t.max_position / kCell, t.max_velocity, t.max_stress,
      t.stress_scale, t.face_top, t.twin_top, (t.face_top - t.twin_top) / kCell);
  return t;
}

// With every transfer that runs on linear shapes: XPIC's series holds the face's component in
// every term (with it held in the first term only, XPIC(5) blew up beside a fixed base).
TEST(SymmetryFace, HalfColumnIsTheFullColumnToRoundOffWithLinearShapes) {
  for (const char* transfer : {"{scheme: flip}", "{scheme: pic}", "{scheme: xpic, order: 5}"}) {
    const Twin t = compare("linear", transfer);
    EXPECT_LT(t.max_position, 1e-4 * kCell) << transfer;
    EXPECT_LT(t.max_velocity, 1e-6) << transfer;
    EXPECT_LT(t.max_stress, 1e-4 * t.stress_scale) << transfer;
    EXPECT_LT(std::fabs(t.face_top - t.twin_top), 1e-4 * kCell) << transfer;
  }
}

TEST(SymmetryFace, NoNeedleBesideTheFaceWithCpGimp) {
  const Twin t = compare("{type: gimp, variant: cpGIMP}");
  EXPECT_LT(std::fabs(t.face_top - t.twin_top), 0.1 * kCell);
}

// The rough base held inside the grid as the single node row y = 0, three cells above the
// grid's bottom (cpGIMP, whose domains reach the free nodes behind it): no particle ever passes
// y = 0, and the deposit's surface (the top of every particle column) is the one with the base
// on the grid's face within a tenth of a cell (measured 0.069 h). (With the mirror's rule at a
// support, the particles on it kept velocities the grid no longer saw, and one crept through the
// row at t = 0.36 s: docs/theory.md, "Constraints".)
TEST(SymmetryFace, NoParticlePassesABaseHeldInsideTheGrid) {
  YAML::Node face = test::read_yaml("share/scenarios/examples/sand_column_collapse.yaml");
  face.remove("output");
  YAML::Node inside = YAML::Clone(face);
  inside["grid"]["origin"][1] = -3 * kCell;
  inside["grid"]["extent"][1] = 0.3 + 3 * kCell;
  inside["conditions"][0] = YAML::Load(
      "{name: base, type: velocity, box_min: [0, -0.001], box_max: [0.8, 0.001], velocity_x: 0, "
      "velocity_y: 0}");
  double lowest = 0.0;
  const State a = run(inside, &lowest), b = run(face);
  std::map<long, std::pair<double, double>> tops;  // per particle column: top inside, on the face
  for (const auto& [key, v] : a) {
    auto& top = tops.try_emplace(key.first, -INFINITY, -INFINITY).first->second;
    top.first = std::max(top.first, v[1]);
    top.second = std::max(top.second, b.at(key)[1]);
  }
  double largest = 0.0;
  for (const auto& [column, top] : tops)
    largest = std::max(largest, std::fabs(top.first - top.second));
  std::printf(
      "base held inside the grid: lowest particle %.5f m; the surface differs from the face's by "
      "%.3f h at most\n",
      lowest, largest / kCell);
  EXPECT_GE(lowest, 0.0);
  EXPECT_LT(largest, 0.1 * kCell);
}

}  // namespace
