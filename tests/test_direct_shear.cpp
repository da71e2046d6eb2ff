// The direct shear scenarios (share/scenarios/direct_shear/, written by generate.py) and the
// `shear_plane` probe, against statics: the committed files are the generator's output; at
// the end of consolidation the normal stress on the plane is the load plus the weight of the
// soil above it, less what the box carries (the side walls by friction, here frictionless:
// zero; the lower half's lip at the corner node it shares with the plane), within 2 %; the box's
// shear force over the contact length equals the mean shear stress of the particles on the
// plane (5 %) early in shearing, and at residual in a wide model and, on a fine grid, in the
// tallest narrow one; near-uniform shearing reaches Davis's ratio; and under constant volume
// the held top's force is the normal stress on the contact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support.hpp"

namespace {

using namespace tsuchi;
namespace fs = std::filesystem;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t condition(const Solver<2>& solver, const std::string& name) {  // by name
  for (std::size_t c = 0; c < solver.conditions.size(); ++c)
    if (solver.conditions[c].name == name) return c;
  ADD_FAILURE() << "no condition " << name;
  return 0;
}

// Run share/scenarios/direct_shear/generate.py with `options` into a fresh folder; returns it.
std::string generate(const std::string& name, const std::string& options) {
  const std::string dir = test::temporary_directory(name);
  const std::string command = "python3 " +
                              test::source_path("share/scenarios/direct_shear/generate.py") + " " +
                              options + " --out " + dir + " > /dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return dir;
}

TEST(DirectShear, ScenariosAreTheGeneratorsOutput) {
  const std::string dir = generate("direct_shear_generated", "");
  int files = 0;
  for (const auto& f : fs::directory_iterator(dir)) {
    const std::string committed =
        test::source_path("share/scenarios/direct_shear/" + f.path().filename().string());
    EXPECT_EQ(slurp(f.path().string()), slurp(committed))
        << committed << " differs from generate.py's output: run the script";
    ++files;
  }
  EXPECT_EQ(files, 7);
}

TEST(DirectShear, NormalStressOnThePlaneAfterConsolidation) {
  YAML::Node s = test::read_yaml("share/scenarios/direct_shear/model_30x20.yaml");
  s["stages"][1]["duration"] = 1e-6;  // stop as shearing begins
  Registry registry;
  auto sim = test::load(s, "direct_shear/model_30x20.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const double L = 0.3, p = 15696, rho = 1600, g = 9.81, above = 0.1;
  double carried = 0.0, friction = 0.0, probe[8] = {};
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    if (sv.stage() != 0) return;  // the state at the end of consolidation
    // What the box carries: the side walls by friction (their y forces; here frictionless)
    // and the lower half's lip (its y force).
    friction = sv.conditions[condition(sv, "upper_left")]->reactions()[1] +
               sv.conditions[condition(sv, "upper_right")]->reactions()[1];
    carried = friction + sv.conditions[condition(sv, "held_lip")]->reactions()[1];
    const double* r = sv.conditions[condition(sv, "probe")]->reactions();
    for (int k = 0; k < 8; ++k) probe[k] = r[k];
  });
  (void)solver;
  const double expected = p + rho * g * above - carried / L;
  const double measured = probe[7];  // sigma_n_plane
  std::printf(
      "sigma_n on the plane %.1f Pa, load + weight - carried by the box / L %.1f Pa "
      "(%+.2f %%; the box carries %.2f N/m); left %.1f, centre %.1f, right %.1f Pa\n",
      measured, expected, 100 * (measured / expected - 1), carried, probe[1], probe[3], probe[5]);
  EXPECT_NEAR(friction, 0.0, 1e-9 * p * L);  // frictionless walls
  EXPECT_NEAR(measured, expected, 0.02 * expected);
}

// The box's shear force (its upper walls' x reactions) over the contact length L - delta, and
// the mean shear stress of the particles on the plane, early in shearing (5-20 mm of travel)
// and at residual (the last 20 % of the travel). Returns {box, plane} for both windows [Pa].
// Also, at residual, the friction ratios: the box's F / N (N the normal force on the contact:
// load and soil above, less what the lower half's lip holds up) and the particles' tau / sigma_n,
// each a ratio of sums over the window (a mean of F / N would be biased upwards where the lip's
// force, and so N, fluctuates: 30x30 at h = 0.005 m).
struct BoxAndPlane {
  double box[2] = {}, plane[2] = {};
  double box_ratio = 0.0, plane_ratio = 0.0;
};
// The committed scenario (cell 0), or the generator's at another cell size [m].
BoxAndPlane box_and_plane(const std::string& model, double width, double height,
                          const std::string& cell = "") {
  const std::string file = "model_" + model + ".yaml";
  YAML::Node s = cell.empty() ? test::read_yaml("share/scenarios/direct_shear/" + file)
                              : YAML::LoadFile(generate("direct_shear_" + model + "_" + cell,
                                                        "--model " + model + " --cell " + cell) +
                                               "/" + file);
  Registry registry;
  auto sim = test::load(s, "direct_shear/model_" + model + ".yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const std::size_t probe = condition(solver, "probe");
  const std::size_t left = condition(solver, "upper_left"),
                    right = condition(solver, "upper_right"), lip = condition(solver, "lower_lip");
  const double travel = width / 3;  // 0.2 m/s x (W / 30 cm) for 0.5 s
  const double normal_force = (15696 + 1600 * 9.81 * height / 2) * width;  // load + soil above
  BoxAndPlane out;
  int samples[2] = {};
  double tau = 0.0, sigma = 0.0, box_force = 0.0, box_normal = 0.0;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    if (sv.stage() != 1) return;
    const double* r = sv.conditions[probe]->reactions();
    const double delta = std::fabs(r[8]);
    const int window = delta >= 0.005 && delta <= 0.02 ? 0 : delta >= 0.8 * travel ? 1 : -1;
    if (window < 0) return;
    const double force =
        -(sv.conditions[left]->reactions()[0] + sv.conditions[right]->reactions()[0]);
    out.box[window] += force / (width - delta);
    out.plane[window] += r[6];  // tau_plane
    ++samples[window];
    if (window == 1) {
      box_force += force;
      box_normal += normal_force - sv.conditions[lip]->reactions()[1];
      tau += r[6];
      sigma += r[7];  // sigma_n_plane
    }
  });
  out.box_ratio = box_force / box_normal;
  out.plane_ratio = tau / sigma;
  std::printf("Model %s, residual: box F / N %.4f, particles tau / sigma_n %.4f (%+.2f %%)\n",
              model.c_str(), out.box_ratio, out.plane_ratio,
              100 * (out.box_ratio / out.plane_ratio - 1));
  for (int w = 0; w < 2; ++w) {
    EXPECT_GT(samples[w], 100);
    out.box[w] /= std::max(samples[w], 1);
    out.plane[w] /= std::max(samples[w], 1);
    std::printf("Model %s, %s: box tau %.1f Pa, particles on the plane %.1f Pa (%+.2f %%)\n",
                model.c_str(), w == 0 ? "5-20 mm" : "residual", out.box[w], out.plane[w],
                100 * (out.box[w] / out.plane[w] - 1));
  }
  return out;
}

// Model 30x20 (the main job): the stresses early in shearing, and the friction ratios at
// residual, within 5 %.
TEST(DirectShear, BoxForceMatchesThePlaneInTheMainModel) {
  const BoxAndPlane r = box_and_plane("30x20", 0.3, 0.2);
  EXPECT_NEAR(r.box[0], r.plane[0], 0.05 * r.plane[0]);
  EXPECT_NEAR(r.box_ratio, r.plane_ratio, 0.05 * r.plane_ratio);
}

// The stresses at residual, within 5 %, in a wide model (Model 60x20) at the default grid.
TEST(DirectShear, BoxForceMatchesThePlaneAtResidualInAWideModel) {
  const BoxAndPlane r = box_and_plane("60x20", 0.6, 0.2);
  EXPECT_NEAR(r.box[0], r.plane[0], 0.05 * r.plane[0]);
  EXPECT_NEAR(r.box[1], r.plane[1], 0.05 * r.plane[1]);
}

// The 30 cm models miss the stresses at residual at h = 0.02 m, where their contact is some ten
// cells long (30x10 -5 %, 30x20 +7 %, 30x30 +17 %), and converge to them as the grid is refined
// (30x30: +8 % at h = 0.01 m; docs/validation/direct-shear.md, "Checks"). The worst of them,
// Model 30x30, at h = 0.005 m: the stresses at residual and the friction ratios, within 5 %.
TEST(DirectShear, BoxForceMatchesThePlaneAtResidualInTheTallestNarrowModelOnAFineGrid) {
  const BoxAndPlane r = box_and_plane("30x30", 0.3, 0.3, "0.005");
  EXPECT_NEAR(r.box[1], r.plane[1], 0.05 * r.plane[1]);
  EXPECT_NEAR(r.box_ratio, r.plane_ratio, 0.05 * r.plane_ratio);
}

}  // namespace

namespace {

// Near-uniform shearing (frictionless side walls, perfect plasticity, h = 0.01 m): at
// residual the particles on the plane carry tau / sigma_n = sin(phi) cos(psi) /
// (1 - sin(phi) sin(psi)) (Davis 1968), for the law's plane-strain phi = 33 deg and psi = 0:
// 0.5446, within 5 %.
// The box's residual friction ratio, a ratio of sums over the second half of the travel: the
// upper half's horizontal reaction (its walls, and a rigid loading plate held with it) over
// the normal force the contact carries (the load and the soil above, less what the lower
// half's lip holds up). Also the lip's mean share of that load and, with a rigid plate, its
// largest tilt [rad].
struct BoxResidual {
  double ratio = 0.0, lip_share = 0.0, tilt = 0.0;
};
BoxResidual box_residual(const YAML::Node& s, double width, double height) {
  Registry registry;
  auto sim = test::load(s, "direct_shear/model.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const std::size_t probe = condition(solver, "probe"), lip = condition(solver, "lower_lip");
  const std::size_t left = condition(solver, "upper_left"),
                    right = condition(solver, "upper_right");
  const Condition<2>* plate = nullptr;
  for (const auto& c : solver.conditions)
    if (c.name == "plate") plate = c.condition.get();
  const double travel = width / 3, load = 15696 * width;
  const double normal = load + 1600 * 9.81 * height / 2 * width;  // load + soil above
  double force = 0.0, carried = 0.0, lip_share = 0.0, samples = 0.0;
  BoxResidual out;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    if (sv.stage() != 1) return;
    if (plate) out.tilt = std::max(out.tilt, std::fabs(plate->reactions()[5]));
    if (std::fabs(sv.conditions[probe]->reactions()[8]) < 0.5 * travel) return;
    double f = -(sv.conditions[left]->reactions()[0] + sv.conditions[right]->reactions()[0]);
    if (plate) f += plate->reactions()[0];  // the soil's push on the plate, held with the half
    force += f;
    carried += normal - sv.conditions[lip]->reactions()[1];
    lip_share += sv.conditions[lip]->reactions()[1] / normal;
    samples += 1;
  });
  EXPECT_GT(samples, 100);
  out.ratio = force / carried;
  out.lip_share = lip_share / samples;
  return out;
}

// Issue 18: the study's loading plate as a free rigid body (vertical and rotation free, held
// in x with the upper half, Coulomb contact mu = 0.5 with the soil; generate.py --load
// rigid_plate), Model 30x20: the box's residual F / N within 3 % of the pressure-loaded
// model's. The plate's ratio scatters by +-2 % between windows of a tenth of the travel (the
// pressure's by 0.2 %), so the window is the second half of the travel, where both are
// residual: measured 0.5023 against 0.5024 (-0.04 %); the lower half's lip carries 46 % of the
// load there (35 % under the pressure), and the plate tilts by up to 0.041 rad.
TEST(DirectShear, AFreeRigidLoadingPlateGivesThePressureModelsFriction) {
  const BoxResidual pressure =
      box_residual(test::read_yaml("share/scenarios/direct_shear/model_30x20.yaml"), 0.3, 0.2);
  const BoxResidual rigid = box_residual(
      YAML::LoadFile(generate("direct_shear_rigid_plate", "--model 30x20 --load rigid_plate") +
                     "/model_30x20.yaml"),
      0.3, 0.2);
  std::printf(
      "Model 30x20, residual box F / N: pressure %.4f, rigid plate %.4f (%+.2f %%); lip share "
      "%.3f / %.3f; the plate's largest tilt %.4f rad\n",
      pressure.ratio, rigid.ratio, 100 * (rigid.ratio / pressure.ratio - 1), pressure.lip_share,
      rigid.lip_share, rigid.tilt);
  EXPECT_NEAR(rigid.ratio, pressure.ratio, 0.03 * pressure.ratio);
}

TEST(DirectShear, ResidualOnThePlaneIsDavis) {
  const std::string dir = generate("direct_shear_fine", "--model 30x20 --cell 0.01");
  YAML::Node s = YAML::LoadFile(dir + "/model_30x20.yaml");
  Registry registry;
  auto sim = test::load(s, "direct_shear/model_30x20.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  const std::size_t probe = condition(solver, "probe");
  double tau = 0, sigma = 0;
  int samples = 0;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    const double* r = sv.conditions[probe]->reactions();
    if (sv.stage() != 1 || std::fabs(r[8]) < 0.08) return;  // the last 20 mm of travel
    tau += r[6];
    sigma += r[7];
    ++samples;
  });
  const double davis = std::sin(33.0 * 3.14159265358979323846 / 180.0);
  std::printf("residual on the plane: tau / sigma_n = %.4f (Davis %.4f, %+.2f %%), %d samples\n",
              tau / sigma, davis, 100 * (tau / sigma / davis - 1), samples);
  ASSERT_GT(samples, 100);
  EXPECT_NEAR(tau / sigma, davis, 0.05 * davis);
}

// Constant volume (JGS 0561, generate.py --mode constant_volume): the top held at its
// consolidated height, the normal stress measured as the held top's force plus the weight of
// the soil above the plane. By the upper half's vertical equilibrium (frictionless side
// walls) that is what the contact carries, less what the lower half's lip holds up: over
// 10-50 mm of travel the particles' mean sigma_n on the contact agrees with it within 5 %.
TEST(DirectShear, ConstantVolumeTopForceIsTheNormalStressOnTheContact) {
  const std::string dir =
      generate("direct_shear_constant_volume", "--model 30x20 --mode constant_volume");
  Registry registry;
  auto sim = test::load(YAML::LoadFile(dir + "/model_30x20.yaml"), "direct_shear/model_30x20.yaml",
                        registry);
  const auto& solver = test::as<2>(*sim).solver;
  const std::size_t probe = condition(solver, "probe"), top = condition(solver, "top"),
                    lip = condition(solver, "lower_lip");
  const double L = 0.3, above = 1600 * 9.81 * 0.1 * L;  // the soil above the plane [N/m]
  double from_top = 0.0, on_contact = 0.0;
  int samples = 0;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    if (sv.stage() != 1) return;
    const double* r = sv.conditions[probe]->reactions();
    const double delta = std::fabs(r[8]);
    if (delta < 0.01 || delta > 0.05) return;
    from_top += (sv.conditions[top]->reactions()[2] + above - sv.conditions[lip]->reactions()[1]) /
                (L - delta);
    on_contact += r[7];  // sigma_n_plane
    ++samples;
  });
  std::printf(
      "constant volume, 10-50 mm: sigma_n from the top %.1f Pa, on the contact %.1f Pa "
      "(%+.2f %%)\n",
      from_top / samples, on_contact / samples, 100 * (on_contact / from_top - 1));
  EXPECT_GT(samples, 100);
  EXPECT_GT(from_top, 0.0);
  EXPECT_NEAR(on_contact, from_top, 0.05 * from_top);
}

}  // namespace

// With each half on a velocity field of its own (generate.py --fields two) and each half's
// walls acting on its own soil only, no upper soil leaves the upper half under its right wall
// (with one field 10 particles do by the end at h = 0.02 m: docs/validation/direct-shear.md),
// and no lower soil is left behind the lower half's left wall.
TEST(DirectShear, TwoVelocityFieldsKeepEachHalfsSoilInItsHalf) {
  for (const std::string fields : {"one", "two"}) {
    const std::string dir =
        generate("direct_shear_fields_" + fields, "--model 30x20 --fields " + fields);
    Registry registry;
    auto sim = test::load(YAML::LoadFile(dir + "/model_30x20.yaml"),
                          "direct_shear/model_30x20.yaml", registry);
    const auto& solver = test::as<2>(*sim).solver;
    test::as<2>(*sim).run(test::quiet_run());
    const double plane = 0.14, x_left = 0.04, x_right = 0.34;
    const double delta = std::fabs(solver.conditions[condition(solver, "probe")]->reactions()[8]);
    int upper_out = 0, lower_out = 0;
    const auto& P = solver.particles;
    for (Index q = 0; q < P.count; ++q) {
      const double x = P.position[2 * q], y0 = P.reference_position[2 * q + 1];
      if (y0 > plane && x > x_right) ++upper_out;                // past the upper right wall
      if (y0 < plane && x < x_left + delta - 0.01) ++lower_out;  // behind the lower left wall
    }
    std::printf(
        "%s field(s): travel %.1f mm; upper soil past the upper right wall: %d "
        "particles; lower soil behind the lower left wall: %d\n",
        fields.c_str(), 1e3 * delta, upper_out, lower_out);
    EXPECT_GT(delta, 0.09);
    if (fields == "two") {
      EXPECT_EQ(upper_out, 0);
      EXPECT_EQ(lower_out, 0);
    }
  }
}
