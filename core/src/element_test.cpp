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

std::vector<ElementRecord> run_element_test(const ConstitutiveLaw& law,
                                            const ElementTestSpec& spec) {
  std::vector<ElementRecord> records;
  ElementRecord now;
  now.stress = spec.initial_stress;
  // the law sets its state from the initial stress, as a run's particles at t = 0
  now.state = initial_state_of_point(law, now.stress, spec.plane_strain ? 2 : 3, spec.density);
  records.push_back(now);
  std::vector<int> unknown;  // stress-controlled components: their strain is solved for
  for (int k = 0; k < kVoigt; ++k)
    if (spec.control.stress_controlled[k]) unknown.push_back(k);
  const int n = static_cast<int>(unknown.size());
  double previous_fraction = 0.0;
  for (int step = 1; step <= spec.steps; ++step) {
    const double x = static_cast<double>(step) / spec.steps;
    // log: from 1e-4 of the total at the first step to all of it at the last, geometrically
    const double fraction = !spec.log_spacing ? x
                            : spec.steps == 1
                                ? 1.0
                                : std::pow(10.0, -4.0 * (1.0 - (step - 1.0) / (spec.steps - 1.0)));
    const double part = fraction - previous_fraction;
    previous_fraction = fraction;
    std::array<double, kVoigt> d{}, target{};
    for (int k = 0; k < kVoigt; ++k) {
      if (spec.control.stress_controlled[k])
        target[k] = now.stress[k] + part * spec.control.total_change[k];
      else
        d[k] = part * spec.control.total_change[k];
    }
    // Newton on the strains of the stress-controlled components, Jacobian by differences.
    const double scale = std::max(1.0, [&] {  // the stress level, for the tolerance
      double m = 0.0;
      for (int k = 0; k < kVoigt; ++k)
        m = std::max({m, std::fabs(now.stress[k]), std::fabs(target[k])});
      return m;
    }());
    auto evaluate = [&](const std::array<double, kVoigt>& inc, std::array<double, kVoigt>& s,
                        std::vector<double>& st) {
      s = now.stress;
      st = now.state;
      update_point(law, s, st, inc, spec.density,
                   {spec.plane_strain ? 2 : 3, now.strain, static_cast<long>(step - 1)});
    };
    std::array<double, kVoigt> s;
    std::vector<double> st;
    bool converged = n == 0;
    evaluate(d, s, st);
    auto residual = [&](Eigen::VectorXd& r) {
      for (int a = 0; a < n; ++a) r[a] = s[unknown[a]] - target[unknown[a]];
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
        dp[unknown[b]] += h;
        evaluate(dp, sp, stp);
        for (int a = 0; a < n; ++a) J(a, b) = (sp[unknown[a]] - s[unknown[a]]) / h;
      }
      const Eigen::VectorXd delta = J.fullPivLu().solve(-r);
      if (!delta.allFinite())
        throw RunError("element test '" + spec.name + "': the stress control is singular at step " +
                       std::to_string(step) + " (the material cannot carry the prescribed stress)");
      // Backtracking: the law's response has kinks (edges of a yield surface), where a full
      // Newton step can overshoot; halve it until the residual decreases.
      std::array<double, kVoigt> trial_d = d;
      bool decreased = false;
      for (double alpha = 1.0; alpha > 1e-6 && !decreased; alpha *= 0.5) {
        trial_d = d;
        for (int a = 0; a < n; ++a) trial_d[unknown[a]] += alpha * delta[a];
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
                     " (the material cannot carry the prescribed stress?)");
    now.stress = s;
    now.state = st;
    for (int k = 0; k < kVoigt; ++k) now.strain[k] += d[k];
    records.push_back(now);
  }
  return records;
}

namespace {

const char* const kComponents[kVoigt] = {"xx", "yy", "zz", "yz", "xz", "xy"};

ElementTestSpec read_test(MapReader& t, int index) {
  ElementTestSpec spec;
  spec.name = t.string("name", "test" + std::to_string(index));
  for (char ch : spec.name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.'))
      t.fail("name", "use letters, digits, '_', '-' and '.' only (it names the CSV file)");
  spec.path = t.choice(
      "path",
      {"triaxial_compression", "isotropic_compression", "oedometer", "simple_shear", "mixed"},
      "triaxial_compression");
  spec.steps = static_cast<int>(t.integer("steps", 200));
  // A row of the CSV and of memory per step (about 190 and 530 bytes): 1e7 steps took 5.3 GB
  // and wrote 1.9 GB; 1e6 keep a test under 0.6 GB.
  if (spec.steps < 1 || spec.steps > 1000000)
    t.fail("steps", "must be 1 to 1e6 (one CSV row each; 1e6 steps write about 190 MB)");
  spec.log_spacing = t.choice("spacing", {"linear", "log"}, "linear") == "log";
  auto positive = [&](const std::string& key, double fallback) {
    const double v = t.real(key, fallback);
    if (v < 0.0) t.fail(key, "must not be negative (compression is positive here) [Pa or 1]");
    return v;
  };
  auto& c = spec.control;
  if (spec.path == "triaxial_compression") {
    // sigma3 = confining pressure on x and z; axial strain in y compressive.
    const double sigma3 = positive("confining_pressure", 100e3);
    const double axial = positive("axial_strain", 0.1);
    spec.initial_stress = {-sigma3, -sigma3, -sigma3, 0, 0, 0};
    c.stress_controlled[XX] = c.stress_controlled[ZZ] = true;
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
    MapReader ctl(t.node("control"), t.file(), t.context() + ".control");
    for (int k = 0; k < kVoigt; ++k) {
      if (!ctl.has(kComponents[k])) continue;
      MapReader comp(ctl.node(kComponents[k]), t.file(), ctl.context() + "." + kComponents[k]);
      if (comp.has("stress") == comp.has("strain"))
        throw InputError(
            comp.where(),
            comp.context() + ": give either stress or strain (the change over the test)");
      c.stress_controlled[k] = comp.has("stress");
      c.total_change[k] = comp.has("stress") ? comp.real("stress") : comp.real("strain");
      comp.finish({"stress", "strain"});
    }
    ctl.finish({"xx", "yy", "zz", "yz", "xz", "xy"});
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
      for (int k = 0; k < kVoigt; ++k) s[k] = list[i][k].as<double>();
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

std::vector<std::string> run_element_test_file(const std::string& file, const std::string& out,
                                               Registry& registry) {
  const YAML::Node root = parse_yaml(read_input_file(file, "an element-test"), file);
  MapReader top(root, file, "element test");
  MaterialUnderTest m = read_material_under_test(top, file, registry);
  const std::string& law_name = m.law_name;
  const std::string& material_name = m.name;
  const double density = m.density;
  const std::unique_ptr<ConstitutiveLaw>& law = m.law;
  read_law_check(top, file, density);  // checked here too: the same file runs both
  const YAML::Node tests = top.node("tests");
  if (!tests.IsSequence() || tests.size() == 0) top.fail("tests", "expected a list of tests");
  std::vector<ElementTestSpec> specs;
  for (std::size_t i = 0; i < tests.size(); ++i) {
    MapReader t(tests[i], file, "tests[" + std::to_string(i) + "]");
    specs.push_back(read_test(t, static_cast<int>(i)));
    specs.back().density = density;
    for (std::size_t k = 0; k + 1 < specs.size(); ++k)
      if (specs[k].name == specs.back().name)
        t.fail("name", "test name '" + specs.back().name + "' is used twice");
  }
  const YAML::Node output = top.optional_node("output");
  std::string directory = (fs::path("results") / fs::path(file).stem()).string();
  if (output) {  // read (and checked) even when --out overrides it
    MapReader o(output, file, "output");
    directory = o.string("directory", directory);
    o.finish({"directory"});
  }
  if (!out.empty()) directory = out;
  top.finish({"tsuchi", "title", "plugin_path", "material", "tests", "output", "law_check"});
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
      throw RunError("element test '" + spec.name + "' of material '" + material_name +
                     "': " + e.what());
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
          << number(-(e.strain[XX] + e.strain[YY] + e.strain[ZZ]));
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
