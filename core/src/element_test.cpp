// Element tests of constitutive laws (see element_test.hpp).
#include "tsuchi/element_test.hpp"

#include <Eigen/Eigenvalues>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "law_messages.hpp"
#include "tsuchi/error.hpp"
#include "tsuchi/law_check.hpp"
#include "tsuchi/output.hpp"
#include "tsuchi/stress.hpp"
#include "yaml_reader.hpp"

namespace tsuchi {

namespace fs = std::filesystem;

std::array<double, 3> principal_stresses(const std::array<double, kVoigt>& s) {
  Eigen::Matrix3d m;
  m << s[XX], s[XY], s[XZ], s[XY], s[YY], s[YZ], s[XZ], s[YZ], s[ZZ];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m, Eigen::EigenvaluesOnly);
  const auto v = solver.eigenvalues();  // ascending
  return {v[0], v[1], v[2]};
}

double update_point(const ConstitutiveLaw& law, std::array<double, kVoigt>& stress,
                    std::vector<double>& state, const std::array<double, kVoigt>& d, double density,
                    const PointHistory& history) {
  const double spin[kSpin] = {};
  const double position[3] = {};
  double F_old[9], F_new[9];  // small strain, no rotation: F = I + eps
  const std::array<double, kVoigt>& e = history.strain;
  const int voigt[3][3] = {{XX, XY, XZ}, {XY, YY, YZ}, {XZ, YZ, ZZ}};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      F_old[a * 3 + b] = (a == b) + e[voigt[a][b]];
      F_new[a * 3 + b] = F_old[a * 3 + b] + d[voigt[a][b]];
    }
  MaterialPointBatch b;
  b.count = 1;
  b.dimension = history.dimension;
  b.strain = e.data();
  b.position = position;
  if (law.needs_deformation_gradient()) {
    b.deformation_gradient_old = F_old;
    b.deformation_gradient = F_new;
  }
  b.step = history.step;
  b.time = static_cast<double>(history.step);
  b.stress = stress.data();
  b.strain_increment = d.data();
  b.rotation_increment = spin;
  b.state = state.data();
  b.density = &density;
  b.dt = 1.0;  // element tests are rate-independent: one unit of time per increment
  const std::string increment = " at increment " + std::to_string(history.step + 1);
  try {
    law.update(b);
  } catch (...) {
    throw RunError("the law threw" + increment + ": " +
                   detail::exception_text(std::current_exception()));
  }
  if (b.failed >= 0) throw RunError("the law failed" + increment + ": " + b.failure);
  const std::string non_finite = detail::non_finite_stress(stress.data());
  if (!non_finite.empty()) throw RunError("the law " + non_finite + increment);
  for (std::size_t k = 0; k < state.size(); ++k)
    if (!std::isfinite(state[k])) {
      const auto vars = law.state_variables();  // only to name it
      throw RunError(
          "the law returned a" + std::string(std::isnan(state[k]) ? " NaN" : "n infinite") +
          " state variable '" + (k < vars.size() ? vars[k].name : "?") + "'" + increment);
    }
  return b.max_wave_modulus;
}

std::vector<double> initial_state_of_point(const ConstitutiveLaw& law,
                                           const std::array<double, kVoigt>& stress, int dimension,
                                           double density) {
  std::vector<double> state;
  for (const auto& v : law.state_variables()) state.push_back(v.initial_value);
  const double position[3] = {};
  InitialStateBatch b;
  b.count = 1;
  b.dimension = dimension;
  b.stress = stress.data();
  b.position = position;
  b.density = &density;
  b.state = state.data();
  try {
    law.set_initial_state(b);
  } catch (...) {
    throw RunError("the law threw setting its initial state: " +
                   detail::exception_text(std::current_exception()));
  }
  if (b.refused >= 0) throw RunError("the law refused the initial stress: " + b.refusal);
  return state;
}

namespace {

// The fraction of a stage's total change reached after `step` of `steps` increments: linear,
// or log (from 1e-4 of the total at the first increment to all of it at the last,
// geometrically).
double stage_fraction(int step, int steps, bool log_spacing) {
  if (!log_spacing || step == steps) return static_cast<double>(step) / steps;
  if (steps == 1) return 1.0;
  return std::pow(10.0, -4.0 * (1.0 - (step - 1.0) / (steps - 1.0)));
}

// Runs one stage from `now` (the record where the previous ended), appending its records.
void run_stage(const ConstitutiveLaw& law, const ElementTestSpec& spec, const ElementStage& stage,
               int stage_number, ElementRecord& now, std::vector<ElementRecord>& records) {
  const ElementControl c = stage.control(now);
  const int dimension = spec.plane_strain ? 2 : 3;
  const ElementRecord start = now;
  const double start_volume = start.strain[XX] + start.strain[YY] + start.strain[ZZ];
  // The unknowns u: the strain increment is d = d0 + sum_a u_a direction_a, and the residuals
  // are row_a . stress - target_a (stress control: direction and row the component's unit
  // vector; undrained: the lateral difference eps_xx - eps_zz against sigma_xx - sigma_zz).
  std::vector<std::array<double, kVoigt>> directions;
  const bool undrained = c.undrained && dimension == 3;
  if (undrained) directions.push_back({1, 0, -1, 0, 0, 0});
  for (int k = 0; k < kVoigt; ++k)
    if (c.stress_controlled[k] && !(c.undrained && (k == XX || k == ZZ))) {
      std::array<double, kVoigt> e{};
      e[k] = 1.0;
      directions.push_back(e);
    }
  const int n = static_cast<int>(directions.size());
  auto project = [](const std::array<double, kVoigt>& row, const std::array<double, kVoigt>& v) {
    double sum = 0.0;
    for (int k = 0; k < kVoigt; ++k) sum += row[k] * v[k];
    return sum;
  };
  const std::string where = spec.stages.empty() ? "" : " of stage " + std::to_string(stage_number);
  for (int step = 1; step <= stage.steps; ++step) {
    const double fraction = stage_fraction(step, stage.steps, stage.log_spacing);
    // targets from the stage's start: the stage ends on its target (to the Newton tolerance),
    // whatever the increments' errors on the way
    std::array<double, kVoigt> d{}, target_stress{};
    for (int k = 0; k < kVoigt; ++k) {
      if (c.stress_controlled[k])
        target_stress[k] = start.stress[k] + fraction * c.total_change[k];
      else
        d[k] = start.strain[k] + fraction * c.total_change[k] - now.strain[k];
    }
    if (c.undrained) {  // the volume of the stage's start, shared equally (3-D) or by eps_xx
      const double lateral =
          start_volume - (now.strain[XX] + now.strain[YY] + now.strain[ZZ]) - d[YY];
      d[XX] = dimension == 3 ? 0.5 * lateral : lateral;
      d[ZZ] = dimension == 3 ? 0.5 * lateral : 0.0;
    }
    std::vector<double> target(n);
    for (int a = 0; a < n; ++a)
      target[a] = undrained && a == 0 ? start.stress[XX] - start.stress[ZZ]
                                      : project(directions[a], target_stress);
    // Newton on the unknowns, Jacobian by differences.
    const double scale = std::max(1.0, [&] {  // the stress level, for the tolerance
      double m = 0.0;
      for (int k = 0; k < kVoigt; ++k)
        m = std::max({m, std::fabs(now.stress[k]), std::fabs(target_stress[k])});
      return m;
    }());
    const long increment = static_cast<long>(records.size() - 1);
    auto evaluate = [&](const std::array<double, kVoigt>& inc, std::array<double, kVoigt>& s,
                        std::vector<double>& st) {
      s = now.stress;
      st = now.state;
      update_point(law, s, st, inc, spec.density, {dimension, now.strain, increment});
    };
    std::array<double, kVoigt> s;
    std::vector<double> st;
    bool converged = n == 0;
    evaluate(d, s, st);
    auto residual = [&](Eigen::VectorXd& r) {
      for (int a = 0; a < n; ++a) r[a] = project(directions[a], s) - target[a];
      return r.cwiseAbs().maxCoeff();
    };
    Eigen::VectorXd r(n);
    int stagnant = 0;
    for (int it = 0; it <= 200 && !converged; ++it) {
      const double norm = residual(r);
      if (norm <= 1e-10 * scale) {
        converged = true;
        break;
      }
      if (it == 200) break;
      Eigen::MatrixXd J(n, n);
      // finite-difference step: 1e-5 of the strain increment (smaller steps see only one side of
      // a yield-surface edge and the iteration cycles there)
      double size = 1e-9;
      for (double component : d) size = std::max(size, std::fabs(component));
      const double h = 1e-5 * size;
      for (int b = 0; b < n; ++b) {
        std::array<double, kVoigt> dp = d, sp;
        std::vector<double> stp;
        for (int k = 0; k < kVoigt; ++k) dp[k] += h * directions[b][k];
        evaluate(dp, sp, stp);
        for (int a = 0; a < n; ++a)
          J(a, b) = (project(directions[a], sp) - project(directions[a], s)) / h;
      }
      const Eigen::VectorXd delta = J.fullPivLu().solve(-r);
      if (!delta.allFinite())
        throw RunError("element test '" + spec.name + "': the stress control is singular at step " +
                       std::to_string(step) + where +
                       " (the material cannot carry the prescribed stress)");
      // Backtracking: the law's response has kinks (edges of a yield surface), where a full
      // Newton step can overshoot; halve it until the residual decreases.
      std::array<double, kVoigt> trial_d = d;
      bool decreased = false;
      for (double alpha = 1.0; alpha > 1e-6 && !decreased; alpha *= 0.5) {
        trial_d = d;
        for (int a = 0; a < n; ++a)
          for (int k = 0; k < kVoigt; ++k) trial_d[k] += alpha * delta[a] * directions[a][k];
        evaluate(trial_d, s, st);
        decreased = residual(r) < norm;
      }
      // At a kink a step may not decrease the residual while the next Jacobian gets through;
      // take the smallest step then, and stop after ten such steps in a row (reported below).
      stagnant = decreased ? 0 : stagnant + 1;
      if (stagnant >= 10) break;
      d = trial_d;
    }
    if (!converged)
      throw RunError("element test '" + spec.name +
                     "': the stress control did not converge at step " + std::to_string(step) +
                     where + " (the material cannot carry the prescribed stress?)");
    now.stress = s;
    now.state = st;
    for (int k = 0; k < kVoigt; ++k) now.strain[k] += d[k];
    now.stage = stage_number;
    records.push_back(now);
  }
}

}  // namespace

std::vector<ElementRecord> run_element_test(const ConstitutiveLaw& law,
                                            const ElementTestSpec& spec) {
  std::vector<ElementRecord> records;
  ElementRecord now;
  now.stress = spec.initial_stress;
  // the law sets its state from the initial stress, as a run's particles at t = 0
  now.state = initial_state_of_point(law, now.stress, spec.plane_strain ? 2 : 3, spec.density);
  records.push_back(now);
  if (spec.stages.empty()) {
    ElementStage one{spec.path, spec.steps, spec.log_spacing,
                     [&](const ElementRecord&) { return spec.control; }};
    run_stage(law, spec, one, 1, now, records);
  }
  for (std::size_t k = 0; k < spec.stages.size(); ++k)
    run_stage(law, spec, spec.stages[k], static_cast<int>(k) + 1, now, records);
  return records;
}

namespace {

const char* const kComponents[kVoigt] = {"xx", "yy", "zz", "yz", "xz", "xy"};

const std::vector<std::string> kPaths{
    "triaxial_compression", "isotropic_compression", "oedometer", "simple_shear", "mixed",
    "undrained_triaxial"};

// A test (or stage) of more steps than this writes more rows than a CSV should hold: a row of
// the CSV and of memory per step (about 190 and 530 bytes): 1e7 steps took 5.3 GB and wrote
// 1.9 GB; 1e6 keep a test under 0.6 GB.
constexpr long kMostSteps = 1000000;

int read_steps(MapReader& m, int fallback) {
  const long steps = m.integer("steps", fallback);
  if (steps < 1 || steps > kMostSteps)
    m.fail("steps", "must be 1 to 1e6 (one CSV row each; 1e6 steps write about 190 MB)");
  return static_cast<int>(steps);
}

double not_negative(MapReader& m, const std::string& key, double fallback) {
  const double v = m.real(key, fallback);
  if (v < 0.0) m.fail(key, "must not be negative (compression is positive here) [Pa or 1]");
  return v;
}

// The mixed path's control block: per component {stress: change} or {strain: change}
// (tension-positive stress, tensor strain; the change over the test or stage).
ElementControl read_mixed_control(MapReader& t) {
  ElementControl c;
  MapReader ctl(t.node("control"), t.file(), t.context() + ".control");
  for (int k = 0; k < kVoigt; ++k) {
    if (!ctl.has(kComponents[k])) continue;
    MapReader comp(ctl.node(kComponents[k]), t.file(), ctl.context() + "." + kComponents[k]);
    if (comp.has("stress") == comp.has("strain"))
      throw InputError(comp.where(),
                       comp.context() + ": give either stress or strain (the change over the " +
                           (t.context().find(".stages[") == std::string::npos ? "test" : "stage") +
                           ")");
    c.stress_controlled[k] = comp.has("stress");
    c.total_change[k] = comp.has("stress") ? comp.real("stress") : comp.real("strain");
    comp.finish({"stress", "strain"});
  }
  ctl.finish({"xx", "yy", "zz", "yz", "xz", "xy"});
  return c;
}

// A plane-strain point: the zz, yz and xz strains stay zero (triaxial becomes plane-strain,
// biaxial, compression).
void make_plane_strain(ElementControl& c) {
  for (int k : {ZZ, YZ, XZ}) {
    c.stress_controlled[k] = false;
    c.total_change[k] = 0.0;
  }
}

// Compression-positive p = -tr(sigma)/3 and the signed deviator q = sigma_a - sigma_r of an
// axisymmetric (about y) stress: axial sigma_a = -sigma_yy, radial sigma_r = -(xx + zz)/2.
double mean_pressure(const std::array<double, kVoigt>& s) {
  return -(s[XX] + s[YY] + s[ZZ]) / 3.0;
}
double axial_deviator(const std::array<double, kVoigt>& s) {
  return -s[YY] + 0.5 * (s[XX] + s[ZZ]);
}

struct StageDefaults {
  int steps = 200;
  std::string spacing = "linear";
};

// One stage of a staged test (not a group): a named path to a target or a stress target.
ElementStage read_stage(MapReader& st, const StageDefaults& defaults, bool plane_strain) {
  ElementStage stage;
  const bool stress_target = st.has("p") || st.has("q");
  if (stress_target && st.has("path"))
    st.fail("path",
            "a stage is either a path or a stress target (p, q), not both: split it into two "
            "stages");
  for (const char* key :
       {"confining_pressure", "initial_pressure", "normal_stress", "initial_stress"})
    if (st.has(key))
      st.fail(key,
              "a stage goes on from where the previous one ended: the start of a test with "
              "stages is the test's initial_pressure or initial_stress");
  if (!stress_target && !st.has("path"))
    throw InputError(
        st.where(), st.context() + ": give the stage a path (" + [] {
          std::string list;
          for (const auto& p : kPaths) list += (list.empty() ? "" : ", ") + p;
          return list;
        }() + ") or a stress target (p and/or q [Pa])");
  // the keys of the stage's kind, checked before any is read: a key of another path is
  // reported as unknown, not this path's target as missing
  if (!stress_target) stage.path = st.choice("path", kPaths, "");
  const std::string target_key = stage.path == "isotropic_compression" ? "final_pressure"
                                 : stage.path == "oedometer"           ? "vertical_strain"
                                 : stage.path == "simple_shear"        ? "shear_strain"
                                 : stage.path == "mixed"               ? "control"
                                                                       : "axial_strain";
  const std::vector<std::string> keys =
      stress_target ? std::vector<std::string>{"p", "q", "constant", "steps", "spacing"}
                    : std::vector<std::string>{"path", target_key, "steps", "spacing"};
  st.only(keys);
  stage.steps = read_steps(st, defaults.steps);
  stage.log_spacing = st.choice("spacing", {"linear", "log"}, defaults.spacing) == "log";
  if (stress_target) {
    stage.path = "stress_target";
    if (plane_strain)
      st.fail(st.has("p") ? "p" : "q",
              "a stress target (p, q) needs a 3-D point: a plane-strain point keeps its zz "
              "strain at zero, so sigma_zz is not controlled");
    const bool has_p = st.has("p"), has_q = st.has("q");
    const double p = has_p ? not_negative(st, "p", 0.0) : 0.0;
    const double q = has_q ? st.real("q") : 0.0;
    if (has_p && st.has("constant"))
      st.fail("constant",
              "keeps sigma_3 or p constant while q alone goes to its target: with both p and q "
              "given the end is fixed (leave constant out)");
    const bool constant_p =
        has_q && !has_p && st.choice("constant", {"sigma_3", "p"}, "sigma_3") == "p";
    st.finish(keys);
    stage.control = [=](const ElementRecord& start) {
      const double p_now = mean_pressure(start.stress), q_now = axial_deviator(start.stress);
      const double radial = -0.5 * (start.stress[XX] + start.stress[ZZ]);
      const double q_end = has_q ? q : q_now;
      const double p_end = has_p ? p : constant_p ? p_now : radial + q_end / 3.0;
      ElementControl c;
      const double end[3] = {-(p_end - q_end / 3.0), -(p_end + 2.0 * q_end / 3.0),
                             -(p_end - q_end / 3.0)};
      for (int k : {XX, YY, ZZ}) {
        c.stress_controlled[k] = true;
        c.total_change[k] = end[k] - start.stress[k];
      }
      return c;  // the shear strains stay
    };
    return stage;
  }
  const std::string path = stage.path;
  if (path == "triaxial_compression" || path == "undrained_triaxial") {
    const double axial = st.real("axial_strain");  // the total to reach, compression positive
    st.finish(keys);
    const bool undrained = path == "undrained_triaxial";
    stage.control = [=](const ElementRecord& start) {
      ElementControl c;
      c.stress_controlled[XX] = c.stress_controlled[ZZ] = !undrained;  // held where they are
      c.undrained = undrained;
      c.total_change[YY] = -axial - start.strain[YY];
      if (plane_strain) make_plane_strain(c);
      return c;
    };
  } else if (path == "isotropic_compression") {
    if (!st.has("final_pressure")) st.missing("final_pressure", "the mean stress to reach [Pa]");
    const double p1 = not_negative(st, "final_pressure", 0.0);
    st.finish(keys);
    stage.control = [=](const ElementRecord& start) {
      ElementControl c;
      for (int k = 0; k < 3; ++k) {
        c.stress_controlled[k] = true;
        c.total_change[k] = -p1 - start.stress[k];
      }
      if (plane_strain) make_plane_strain(c);
      return c;
    };
  } else if (path == "oedometer") {
    const double vertical = st.real("vertical_strain");
    st.finish(keys);
    stage.control = [=](const ElementRecord& start) {
      ElementControl c;
      c.total_change[YY] = -vertical - start.strain[YY];
      return c;
    };
  } else if (path == "simple_shear") {
    const double gamma = st.real("shear_strain");  // engineering gamma = 2 eps_xy, either sign
    st.finish(keys);
    stage.control = [=](const ElementRecord& start) {
      ElementControl c;
      c.stress_controlled[YY] = true;  // the normal stress held where it is
      c.total_change[XY] = 0.5 * gamma - start.strain[XY];
      if (plane_strain) make_plane_strain(c);
      return c;
    };
  } else {  // mixed: the changes over the stage
    const ElementControl c = read_mixed_control(st);
    if (plane_strain)
      for (int k : {ZZ, YZ, XZ})
        if (c.stress_controlled[k])
          st.fail("control", std::string("a plane-strain point keeps the ") + kComponents[k] +
                                 " strain at zero: it cannot be stress-controlled");
    st.finish(keys);
    stage.control = [c, plane_strain](const ElementRecord&) {
      ElementControl e = c;
      if (plane_strain) make_plane_strain(e);
      return e;
    };
  }
  return stage;
}

// The stages of `list` (a list of stages and of groups {cycles, stages}), `cycles` times, onto
// `out`; `total` counts their steps, at most kMostSteps.
void read_stage_list(MapReader& owner, const std::string& key, const StageDefaults& defaults,
                     long cycles, bool plane_strain, std::vector<ElementStage>& out, long& total) {
  const YAML::Node list = owner.node(key);
  if (!list.IsSequence() || list.size() == 0)
    owner.fail(key,
               "expected a list of stages, each a path with its target ({path: "
               "triaxial_compression, axial_strain: 0.05}) or a stress target ({p: 200.0e3, "
               "q: 0})");
  std::vector<ElementStage> once;
  long steps = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader st(list[i], owner.file(),
                 owner.context() + "." + key + "[" + std::to_string(i) + "]");
    if (st.has("stages")) {  // a group, repeated
      st.only({"stages", "cycles", "steps", "spacing"});
      const long n = st.integer("cycles", 1);
      if (n < 1 || n > kMostSteps) st.fail("cycles", "must be 1 to 1e6");
      StageDefaults inner = defaults;
      inner.steps = read_steps(st, defaults.steps);
      inner.spacing = st.choice("spacing", {"linear", "log"}, defaults.spacing);
      read_stage_list(st, "stages", inner, n, plane_strain, once, steps);
      st.finish({"stages", "cycles", "steps", "spacing"});
    } else {
      once.push_back(read_stage(st, defaults, plane_strain));
      steps += once.back().steps;
      if (steps > kMostSteps)
        st.fail("steps", "the stages add up to more than 1e6 steps (one CSV row each)");
    }
  }
  if (static_cast<double>(steps) * cycles + total > kMostSteps)
    owner.fail(owner.has("cycles") ? "cycles" : key,
               std::to_string(cycles) + " cycles of " + std::to_string(steps) +
                   " steps add up to more than 1e6 steps in the test (one CSV row each)");
  total += steps * cycles;
  for (long c = 0; c < cycles; ++c) out.insert(out.end(), once.begin(), once.end());
}

// A test of stages: its start (initial_pressure or initial_stress), then the stages.
void read_staged_test(MapReader& t, ElementTestSpec& spec) {
  if (t.has("path"))
    t.fail("path",
           "a test with stages gives each stage its own path (or a stress target p, q): move "
           "the path into the stages");
  const std::vector<std::string> keys{"name",    "initial_pressure", "initial_stress",
                                      "stages",  "cycles",           "steps",
                                      "spacing", "plane_strain"};
  t.only(keys);
  if (t.has("initial_pressure") == t.has("initial_stress"))
    throw InputError(t.where(), t.context() +
                                    ": a test with stages starts from initial_pressure "
                                    "(isotropic, compression positive [Pa]) or from "
                                    "initial_stress ([xx, yy, zz, yz, xz, xy], tension positive "
                                    "[Pa]): give one of them");
  if (t.has("initial_pressure")) {
    const double p0 = not_negative(t, "initial_pressure", 0.0);
    spec.initial_stress = {-p0, -p0, -p0, 0, 0, 0};
  } else {
    const auto init = t.reals("initial_stress", kVoigt);
    for (int k = 0; k < kVoigt; ++k) spec.initial_stress[k] = init[k];
  }
  spec.plane_strain = t.boolean("plane_strain", false);
  const long cycles = t.integer("cycles", 1);
  if (cycles < 1 || cycles > kMostSteps) t.fail("cycles", "must be 1 to 1e6");
  StageDefaults defaults;
  defaults.steps = read_steps(t, 200);
  defaults.spacing = t.choice("spacing", {"linear", "log"}, "linear");
  spec.steps = defaults.steps;
  spec.log_spacing = defaults.spacing == "log";
  long total = 0;
  read_stage_list(t, "stages", defaults, cycles, spec.plane_strain, spec.stages, total);
  spec.path.clear();
  for (const ElementStage& s : spec.stages)
    if (spec.path.find(s.path) == std::string::npos)
      spec.path += (spec.path.empty() ? "" : ", ") + s.path;
  spec.path = "stages: " + spec.path;
  t.finish(keys);
}

ElementTestSpec read_test(MapReader& t, int index) {
  ElementTestSpec spec;
  spec.name = t.string("name", "test" + std::to_string(index));
  for (char ch : spec.name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.'))
      t.fail("name", "use letters, digits, '_', '-' and '.' only (it names the CSV file)");
  if (t.has("stages")) {
    read_staged_test(t, spec);
    return spec;
  }
  spec.path = t.choice("path", kPaths, "triaxial_compression");
  spec.steps = read_steps(t, 200);
  spec.log_spacing = t.choice("spacing", {"linear", "log"}, "linear") == "log";
  auto positive = [&](const std::string& key, double fallback) {
    return not_negative(t, key, fallback);
  };
  auto& c = spec.control;
  if (spec.path == "triaxial_compression" || spec.path == "undrained_triaxial") {
    // sigma3 = confining pressure on x and z; axial strain in y compressive. Undrained: the
    // lateral strains keep the volume and sigma_xx = sigma_zz (mixed control).
    const double sigma3 = positive("confining_pressure", 100e3);
    const double axial = positive("axial_strain", 0.1);
    spec.initial_stress = {-sigma3, -sigma3, -sigma3, 0, 0, 0};
    c.undrained = spec.path == "undrained_triaxial";
    c.stress_controlled[XX] = c.stress_controlled[ZZ] = !c.undrained;
    c.total_change[YY] = -axial;
  } else if (spec.path == "isotropic_compression") {
    const double p0 = positive("initial_pressure", 10e3), p1 = positive("final_pressure", 100e3);
    spec.initial_stress = {-p0, -p0, -p0, 0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      c.stress_controlled[k] = true;
      c.total_change[k] = -(p1 - p0);
    }
  } else if (spec.path == "oedometer") {
    const double p0 = positive("initial_pressure", 10e3);
    spec.initial_stress = {-p0, -p0, -p0, 0, 0, 0};
    c.total_change[YY] = -positive("vertical_strain", 0.05);
  } else if (spec.path == "simple_shear") {
    // plane-strain simple shear in x-y at constant normal stress sigma_yy; engineering
    // shear strain gamma = 2 eps_xy.
    const double sn = positive("normal_stress", 100e3);
    spec.initial_stress = {-sn, -sn, -sn, 0, 0, 0};
    c.stress_controlled[YY] = true;
    c.total_change[XY] = 0.5 * positive("shear_strain", 0.2);
  } else {  // mixed: initial_stress and, per component, {stress: change} or {strain: change}
    const auto init = t.reals("initial_stress", kVoigt);
    for (int k = 0; k < kVoigt; ++k) spec.initial_stress[k] = init[k];
    c = read_mixed_control(t);
  }
  spec.plane_strain = t.boolean("plane_strain", false);
  if (spec.plane_strain)
    for (int k : {ZZ, YZ, XZ}) {
      if (spec.path == "mixed" && c.stress_controlled[k])
        t.fail("plane_strain", std::string("a plane-strain point keeps the ") + kComponents[k] +
                                   " strain at zero: it cannot be stress-controlled");
      c.stress_controlled[k] = false;  // triaxial becomes plane-strain (biaxial) compression
      c.total_change[k] = 0.0;
    }
  t.finish();
  return spec;
}

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

}  // namespace

namespace {

// The material of an element-test or law-check file: its law built from the `material` block,
// the plugins found on the file's plugin_path and the default search path.
struct MaterialUnderTest {
  std::string name, law_name;
  double density = 1000.0;
  std::unique_ptr<ConstitutiveLaw> law;
};

MaterialUnderTest read_material_under_test(MapReader& top, const std::string& file,
                                           Registry& registry) {
  if (top.integer("tsuchi") != 1) top.fail("tsuchi", "this Tsuchi reads version 1");
  top.string("title", fs::path(file).stem().string());
  std::vector<std::string> dirs;
  for (const std::string& d : top.strings("plugin_path")) {
    fs::path p(d);
    if (p.is_relative()) p = fs::absolute(fs::path(file).parent_path() / p);
    dirs.push_back(p.lexically_normal().string());
  }
  for (const auto& d : Registry::default_search_path()) dirs.push_back(d);
  registry.load_directories(dirs);
  MapReader material(top.node("material"), file, "material");
  MaterialUnderTest m;
  m.law_name = material.string("law");
  const PluginEntry& entry = registry.find(PluginKind::law, m.law_name, material.where("law"));
  m.density = material.real("density", 1000.0);  // handed to the law [kg/m^3]
  if (!(m.density > 0.0)) material.fail("density", "must be positive [kg/m^3]");
  m.name = material.string("name", "material");
  ParameterSet params =
      read_parameters(material, entry.schema, 3, "constitutive law '" + m.law_name + "'");
  params.owner = m.name;
  params.dimension = 0;  // tests may be plane strain or 3-D
  m.law = entry.make_law(params);
  return m;
}

// The law_check block of a file (all optional): tsuchi/law_check.hpp's options.
LawCheckOptions read_law_check(MapReader& top, const std::string& file, double density) {
  LawCheckOptions o;
  o.density = density;
  const YAML::Node node = top.optional_node("law_check");
  if (!node) return o;
  MapReader c(node, file, "law_check");
  o.dimension = c.boolean("plane_strain", false) ? 2 : 3;
  if (c.has("start_stresses")) {
    const YAML::Node list = c.node("start_stresses");
    if (!list.IsSequence() || list.size() == 0)
      c.fail("start_stresses", "expected a list of stresses, each [xx, yy, zz, yz, xz, xy] [Pa]");
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].IsSequence() || list[i].size() != kVoigt)
        c.fail("start_stresses", "each stress is [xx, yy, zz, yz, xz, xy] [Pa], tension positive");
      std::array<double, kVoigt> s{};
      for (int k = 0; k < kVoigt; ++k) {
        try {
          s[k] = list[i][k].as<double>();
        } catch (const YAML::Exception&) {
          c.fail("start_stresses", "each component is a number [Pa], tension positive");
        }
      }
      o.start_stresses.push_back(s);
    }
  }
  auto count = [&](const char* key, int fallback, int most) {
    const long v = c.integer(key, fallback);
    if (v < 1 || v > most) c.fail(key, "must be 1 to " + std::to_string(most));
    return static_cast<int>(v);
  };
  auto positive = [&](const char* key, double fallback) {
    const double v = c.real(key, fallback);
    if (!(v > 0.0)) c.fail(key, "must be positive");
    return v;
  };
  o.paths = count("paths", o.paths, 10000);
  o.increments = count("increments", o.increments, 100000);
  o.path_increments = count("path_increments", o.path_increments, 100000);
  o.strain_increment = positive("strain_increment", o.strain_increment);
  o.path_strain = positive("path_strain", o.path_strain);
  o.order = positive("order", o.order);
  o.tolerance = positive("tolerance", o.tolerance);
  o.seed = static_cast<std::uint64_t>(count("seed", 1, 1 << 30));
  c.finish({"plane_strain", "start_stresses", "paths", "increments", "path_increments",
            "strain_increment", "path_strain", "order", "tolerance", "seed"});
  return o;
}

}  // namespace

std::unique_ptr<ConstitutiveLaw> law_from_yaml(const std::string& material, Registry& registry) {
  const std::string file = "(law_from_yaml)";
  const YAML::Node root = parse_yaml("tsuchi: 1\nmaterial: " + material + "\n", file);
  MapReader top(root, file, "law");
  MaterialUnderTest m = read_material_under_test(top, file, registry);
  top.finish({"tsuchi", "material"});
  return std::move(m.law);
}

LawCheckReport run_law_check_file(const std::string& file, Registry& registry) {
  const YAML::Node root = parse_yaml(read_input_file(file, "a law-check"), file);
  MapReader top(root, file, "law check");
  MaterialUnderTest m = read_material_under_test(top, file, registry);
  const LawCheckOptions options = read_law_check(top, file, m.density);
  top.optional_node("tests");  // an element-test file checks as it is
  top.optional_node("output");
  top.finish({"tsuchi", "title", "plugin_path", "material", "tests", "output", "law_check"});
  return {m.name, m.law_name, check_law(*m.law, options)};
}

ElementTestFile read_element_test_file(const std::string& file, const std::string& out,
                                       Registry& registry) {
  const YAML::Node root = parse_yaml(read_input_file(file, "an element-test"), file);
  MapReader top(root, file, "element test");
  MaterialUnderTest m = read_material_under_test(top, file, registry);
  ElementTestFile f;
  f.material = m.name;
  f.law_name = m.law_name;
  f.law = std::move(m.law);
  read_law_check(top, file, m.density);  // checked here too: the same file runs both
  const YAML::Node tests = top.node("tests");
  if (!tests.IsSequence() || tests.size() == 0) top.fail("tests", "expected a list of tests");
  std::vector<ElementTestSpec>& specs = f.tests;
  for (std::size_t i = 0; i < tests.size(); ++i) {
    MapReader t(tests[i], file, "tests[" + std::to_string(i) + "]");
    specs.push_back(read_test(t, static_cast<int>(i)));
    specs.back().density = m.density;
    for (std::size_t k = 0; k + 1 < specs.size(); ++k)
      if (specs[k].name == specs.back().name)
        t.fail("name", "test name '" + specs.back().name + "' is used twice");
  }
  const YAML::Node output = top.optional_node("output");
  f.directory = (fs::path("results") / fs::path(file).stem()).string();
  if (output) {  // read (and checked) even when --out overrides it
    MapReader o(output, file, "output");
    f.directory = o.string("directory", f.directory);
    o.finish({"directory"});
  }
  if (!out.empty()) f.directory = out;
  top.finish({"tsuchi", "title", "plugin_path", "material", "tests", "output", "law_check"});
  return f;
}

std::vector<std::string> run_element_test_file(const std::string& file, const std::string& out,
                                               Registry& registry) {
  const ElementTestFile f = read_element_test_file(file, out, registry);
  const std::string& law_name = f.law_name;
  const std::string& material_name = f.material;
  const std::unique_ptr<ConstitutiveLaw>& law = f.law;
  const std::vector<ElementTestSpec>& specs = f.tests;
  const std::string& directory = f.directory;
  fs::create_directories(directory);
  const auto vars = law->state_variables();
  // The columns of each test's CSV, as its sidecar <name>.csv-metadata.json describes them.
  std::vector<CsvColumn> columns{
      {"step", "1", "increment number (0: the initial state)", "integer"}};
  for (const char* c : kComponents)
    columns.push_back({std::string("strain_") + c, "1",
                       std::string("total strain ") + c + " (tensor shear component)"});
  for (const char* c : kComponents)
    columns.push_back(
        {std::string("stress_") + c, "Pa", std::string("stress ") + c + " (tension positive)"});
  columns.push_back({"p", "Pa", "mean stress -tr(sigma)/3 (compression positive)"});
  columns.push_back({"q", "Pa", "deviatoric stress sqrt(3 J2)"});
  columns.push_back({"s", "Pa", "(sigma1 + sigma3)/2 of the principal compressions"});
  columns.push_back({"t", "Pa", "(sigma1 - sigma3)/2 of the principal compressions"});
  columns.push_back({"axial_strain", "1", "-strain_yy (compression positive)"});
  columns.push_back({"volumetric_strain", "1", "-tr(strain) (compression positive)"});
  columns.push_back({"stage", "1",
                     "stage of the test's path (1, 2, ... in the order run, cycles counted out; "
                     "0: the start)",
                     "integer"});
  // a law's state variable as a column: its name made a plain column name, once
  for (const auto& v : vars) {
    const std::string name = column_name(v.name);
    for (const CsvColumn& c : columns)
      if (c.name == name)
        throw InputError(file + ": law '" + law_name + "' has a state variable '" + v.name +
                         "' that would head the column '" + name +
                         "', which another column has: rename the state variable in the law");
    columns.push_back({name, v.unit, "state variable of law '" + law_name + "': " + v.doc});
  }
  std::string header;
  for (const CsvColumn& c : columns) header += (header.empty() ? "" : ",") + c.name;
  std::vector<std::string> written;
  for (const ElementTestSpec& spec : specs) {
    std::vector<ElementRecord> records;
    try {
      records = run_element_test(*law, spec);
    } catch (const RunError& e) {
      std::string what = e.what();  // said once: "element test 'x' of material 'm': ..."
      const std::string named = "element test '" + spec.name + "': ";
      if (what.rfind(named, 0) == 0) what.erase(0, named.size());
      throw RunError("element test '" + spec.name + "' of material '" + material_name +
                     "': " + what);
    }
    std::ostringstream csv;
    csv << header << "\n";
    for (std::size_t r = 0; r < records.size(); ++r) {
      const ElementRecord& e = records[r];
      // Compression-positive summary quantities, as laboratories report them.
      const auto sp = principal_stresses(e.stress);
      const double p = -(e.stress[XX] + e.stress[YY] + e.stress[ZZ]) / 3.0;
      const double q = std::sqrt(3.0 * second_invariant(e.stress.data()));
      const double s1 = -sp[0], s3 = -sp[2];
      csv << r;
      for (double v : e.strain) csv << "," << number(v);
      for (double v : e.stress) csv << "," << number(v);
      csv << "," << number(p) << "," << number(q) << "," << number(0.5 * (s1 + s3)) << ","
          << number(0.5 * (s1 - s3)) << "," << number(-e.strain[YY]) << ","
          << number(-(e.strain[XX] + e.strain[YY] + e.strain[ZZ])) << "," << e.stage;
      for (double v : e.state) csv << "," << number(v);
      csv << "\n";
    }
    const std::string path = (fs::path(directory) / (spec.name + ".csv")).string();
    write_file_atomically(path, csv.str());
    write_file_atomically(path + "-metadata.json",
                          csv_metadata(spec.name + ".csv",
                                       "element test '" + spec.name + "' (" + spec.path +
                                           ") of material '" + material_name + "'",
                                       columns));
    written.push_back(path);
  }
  return written;
}

}  // namespace tsuchi
