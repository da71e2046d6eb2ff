// The `tsuchi` command line: run, check, plugins, schema, element-test, law-check, new-law,
// bench.
// Exit codes: 0 success, 2 bad input (scenario, plugin, parameters, usage), 3 the run failed,
// 4 stopped before its end with a checkpoint (a signal, --stop-after-step); law-check: 1 when a
// check of the law test kit fails.
#include <signal.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app.hpp"
#include "tsuchi/abi.hpp"
#include "tsuchi/element_test.hpp"
#include "tsuchi/error.hpp"
#include "tsuchi/memory.hpp"
#include "tsuchi/registry.hpp"
#include "tsuchi/scenario.hpp"
#include "tsuchi/scenario_schema.hpp"

extern char** environ;

namespace {

using namespace tsuchi;

struct UsageError : InputError {
  using InputError::InputError;
};

double parse_size(const std::string& text, const std::string& option) {
  try {
    return parse_bytes(text, option);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

// A positive whole number of at most 1e15 given for `option` (100000 or 1e5).
Index parse_count(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double n = 0.0;
  try {
    n = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(n >= 1.0 && n <= 1e15) || n != std::floor(n))
    throw UsageError(option + " takes a whole number from 1 to 1e15, not '" + text.substr(0, 40) +
                     "'");
  return static_cast<Index>(n);
}

volatile std::sig_atomic_t stop_signal = 0;  // the signal that asks the run to stop

// SIGTERM or SIGINT stops the run after the step under way, with a checkpoint; the next one of
// either acts as if there were no handler (it ends the process). Only async-signal-safe calls.
extern "C" void ask_to_stop(int signal) {
  stop_signal = signal;
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  sigaction(SIGTERM, &fallback, nullptr);
  sigaction(SIGINT, &fallback, nullptr);
}

void stop_on_signals() {
  struct sigaction action {};
  action.sa_handler = ask_to_stop;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write under way goes on
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
}

struct RunArguments {
  std::string file, out, restart, max_steps = "1e8", max_memory, stop_after;
  bool quiet = false, overwrite = false, no_scenario_plugins = false;
  int exit_in_checkpoint = 0;  // tests only
};

int run(const RunArguments& a) {
  const std::string& file = a.file;
  const std::string& out = a.out;
  LoadOptions load;
  load.scenario_plugins = !a.no_scenario_plugins;
  if (!a.max_memory.empty()) load.max_memory = parse_size(a.max_memory, "--max-memory");
  const Index max_steps = parse_count(a.max_steps, "--max-steps");
  const Index stop_after =
      a.stop_after.empty() ? 0 : parse_count(a.stop_after, "--stop-after-step");
  const bool overwrite = a.overwrite;
  const std::string& restart = a.restart;
  const int exit_in_checkpoint = a.exit_in_checkpoint;
  if (a.quiet) spdlog::set_level(spdlog::level::warn);  // warnings, errors, the last line
  Registry registry;
  auto sim = load_scenario(file, registry, load);
  RunOptions options;
  options.output_directory = out;
  options.overwrite = overwrite;
  options.max_steps = max_steps;
  options.restart_directory = restart;
  options.stop_after_step = stop_after;
  options.exit_in_checkpoint = exit_in_checkpoint;
  options.stop_requested = &stop_signal;
  stop_on_signals();
  spdlog::info("running '{}' ({}-D, {} particles, about {} of memory, {} s) into {}", sim->title,
               sim->dimension(), sim->particle_count, format_bytes(sim->memory.total()),
               sim->time.duration, out.empty() ? sim->output.directory : out);
  const RunSummary s = sim->run(options);
  if (s.stopped) {  // the one line, at every verbosity
    const std::string dir = std::filesystem::path(s.checkpoint).parent_path().string();
    std::fprintf(stderr,
                 "tsuchi: stopped at step %lld, t = %.9g s (%s): checkpoint %s; continue with: "
                 "tsuchi run %s --restart %s\n",
                 static_cast<long long>(s.steps), s.time,
                 stop_signal == SIGTERM  ? "SIGTERM"
                 : stop_signal == SIGINT ? "SIGINT"
                                         : "--stop-after-step",
                 s.checkpoint.empty() ? "none (no output)" : s.checkpoint.c_str(), file.c_str(),
                 dir.empty() ? "." : dir.c_str());
    return 4;
  }
  spdlog::set_level(spdlog::level::info);  // the summary, at every verbosity
  spdlog::info(
      "done: {} steps to t = {:.6g} s in {:.2f} s ({:.1f} % writing output), peak memory {} "
      "(estimated {}); output in {}",
      s.steps, s.time, s.wall_seconds,
      s.wall_seconds > 0 ? 100.0 * s.output_seconds / s.wall_seconds : 0.0,
      format_bytes(peak_resident_memory()), format_bytes(sim->memory.total()), s.output_directory);
  return 0;
}

// Run a program with these arguments, no shell in between (nothing in them is interpreted:
// a folder named "x'; id; '" is a folder name), and wait for it. Its exit status, or -1 where
// it could not be started or did not exit normally.
int run_program(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The app's shared files of `kind` ("plots", "templates"): <prefix>/share/tsuchi/<kind> when
// installed (beside bin/), else the source tree's share/<kind>.
std::filesystem::path share_directory(const char* kind) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path installed =
      exe.parent_path().parent_path() / "share" / "tsuchi" / kind;
  if (!ec && std::filesystem::exists(installed)) return installed;
  return std::filesystem::path(TSUCHI_SHARE_DIR) / kind;
}

int element_test(const std::string& file, const std::string& out, bool plot) {
  Registry registry;
  const auto files = run_element_test_file(file, out, registry);
  for (const std::string& csv : files) spdlog::info("wrote {}", csv);
  // PNG plots (stress-strain, p-q, s-t) with Debian's python3-matplotlib, when present.
  // The script installed beside the app (<prefix>/share/tsuchi/plots), else the source tree's.
  const std::filesystem::path script = share_directory("plots") / "plot_element_test.py";
  if (plot && !files.empty() && std::filesystem::exists(script) &&
      std::filesystem::exists("/usr/bin/python3")) {
    const std::string dir = std::filesystem::path(files.front()).parent_path().string();
    if (run_program({"/usr/bin/python3", script.string(), dir}) != 0)
      spdlog::warn(
          "the plots were not made (/usr/bin/python3 {} {} failed); the CSV files are "
          "complete",
          script.string(), dir);
  }
  return 0;
}

// `tsuchi new-law NAME [DIR]`: a compilable law project from share/templates/new_law, with
// NAME (snake_case) and its CamelCase class name filled in.
int new_law(const std::string& name, std::string directory) {
  const bool valid = !name.empty() && name.size() <= 64 &&
                     std::islower(static_cast<unsigned char>(name[0])) &&
                     std::all_of(name.begin(), name.end(), [](char c) {
                       return std::islower(static_cast<unsigned char>(c)) ||
                              std::isdigit(static_cast<unsigned char>(c)) || c == '_';
                     });
  if (!valid)
    throw UsageError("law name '" + name +
                     "': use lower-case letters, digits and '_', starting with a letter (it names "
                     "the plugin, libtsuchi_" +
                     name + ".so, and the scenario's `law:`)");
  std::string class_name;
  for (std::size_t k = 0; k < name.size(); ++k) {
    if (name[k] == '_') continue;
    const bool start = k == 0 || name[k - 1] == '_';
    class_name +=
        start ? static_cast<char>(std::toupper(static_cast<unsigned char>(name[k]))) : name[k];
  }
  if (directory.empty()) directory = name;
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(directory, ec) && !fs::is_empty(directory, ec))
    throw UsageError("folder " + directory +
                     " exists and is not empty: give another DIR (nothing was written)");
  const fs::path templates = share_directory("templates") / "new_law";
  const std::pair<const char*, std::string> files[] = {
      {"law.cpp.in", name + ".cpp"},           {"test.cpp.in", "test_" + name + ".cpp"},
      {"CMakeLists.txt.in", "CMakeLists.txt"}, {"element_tests.yaml.in", "element_tests.yaml"},
      {"scenario.yaml.in", "scenario.yaml"},   {"README.md.in", "README.md"}};
  std::vector<std::pair<std::string, std::string>> contents;  // read all before writing any
  for (const auto& [from, to] : files) {
    std::ifstream in(templates / from);
    if (!in)
      throw RunError("cannot read the template " + (templates / from).string() +
                     " (an incomplete installation?)");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const auto& [key, value] :
         {std::pair<std::string, std::string>{"@NAME@", name}, {"@CLASS@", class_name}})
      for (std::size_t at = 0; (at = text.find(key, at)) != std::string::npos; at += value.size())
        text.replace(at, key.size(), value);
    contents.emplace_back(to, std::move(text));
  }
  fs::create_directories(directory);
  for (const auto& [to, text] : contents) {
    std::ofstream out(fs::path(directory) / to);
    out << text;
    if (!out) throw RunError("cannot write " + (fs::path(directory) / to).string());
  }
  std::printf("wrote %s/ (law '%s', class %s): see its README.md to build, test and run it\n",
              directory.c_str(), name.c_str(), class_name.c_str());
  return 0;
}

// The law test kit on a file's material: one line per check; exit 1 if any fails.
int law_check(const std::string& file) {
  Registry registry;
  const LawCheckReport report = run_law_check_file(file, registry);
  std::printf("law check of material '%s' (law '%s'):\n", report.material.c_str(),
              report.law.c_str());
  bool passed = true;
  for (const LawCheckResult& r : report.results) {
    std::printf("  %-4s %-15s %s\n", r.passed ? "ok" : "FAIL", r.check.c_str(), r.detail.c_str());
    passed = passed && r.passed;
  }
  std::printf("%s\n", passed ? "every check passed" : "a check failed");
  return passed ? 0 : 1;
}

int check(const std::string& file, bool no_scenario_plugins) {
  LoadOptions load;
  load.scenario_plugins = !no_scenario_plugins;
  load.build = false;
  Registry registry;
  auto sim = load_scenario(file, registry, load);
  std::cout << "# " << file << ": valid. The scenario with every default filled in:\n"
            << sim->resolved_yaml;
  std::printf("# %lld particles; memory about %s\n", static_cast<long long>(sim->particle_count),
              sim->memory.text().c_str());
  const double available = available_memory();
  if (sim->memory.model() > available)
    std::printf(
        "# warning: that is more than the %s this machine has free: `run` refuses it here (check "
        "grid.cell_size and particles_per_cell; --max-memory sets the limit)\n",
        format_bytes(available).c_str());
  for (const std::string& item : sim->not_checked)
    std::printf("# not checked here: %s\n", item.c_str());
  const double steps = sim->estimated_steps();
  if (!std::isfinite(steps) && !sim->time_step_note.empty())
    std::printf("# steps: not estimated here: %s\n", sim->time_step_note.c_str());
  if (std::isfinite(steps)) {
    std::printf("# about %.3g steps (first time step %.3g s over %.6g s)\n", steps,
                sim->estimated_dt, sim->time.duration);
    if (steps > static_cast<double>(kDefaultMaxSteps))
      std::printf("# warning: %s\n", step_limit_text(sim->time.duration, sim->estimated_dt,
                                                     kDefaultMaxSteps, sim->time_step_note)
                                         .c_str());
  }
  return 0;
}

int plugins(bool json, bool markdown) {
  if (json && markdown) throw UsageError("give --json or --markdown, not both");
  Registry registry;
  std::vector<std::string> refused;  // files that did not load: listed after the others
  registry.load_directories(Registry::default_search_path(), markdown ? nullptr : &refused);
  const int code = refused.empty() ? 0 : 2;
  const PluginKind kinds[] = {PluginKind::law, PluginKind::shape, PluginKind::condition};
  if (markdown) {  // the generated part of docs/scenario-reference.md
    for (PluginKind kind : kinds) {
      std::cout << "### " << to_string(kind) << "s\n";
      for (const PluginEntry* e : registry.entries(kind))
        std::cout << "\n#### `" << e->name << "`\n\n"
                  << e->doc << ".\n\n"
                  << schema_to_markdown(e->schema);
      std::cout << "\n";
    }
    return 0;
  }
  if (json) {
    std::cout << "{\n  \"abi_version\": " << TSUCHI_ABI_VERSION << ",\n  \"search_path\": [";
    const auto& dirs = registry.searched();
    for (std::size_t i = 0; i < dirs.size(); ++i)
      std::cout << (i ? ", " : "") << "\"" << json_escape(dirs[i]) << "\"";
    std::cout << "],\n  \"plugins\": [";
    bool first = true;
    for (PluginKind kind : kinds)
      for (const PluginEntry* e : registry.entries(kind)) {
        std::cout << (first ? "\n" : ",\n") << "    {\"kind\": \"" << key_of(kind)
                  << "\", \"name\": \"" << json_escape(e->name) << "\", \"file\": \""
                  << json_escape(e->file) << "\", \"doc\": \"" << json_escape(e->doc)
                  << "\",\n     \"parameters\": " << schema_to_json(e->schema, 5) << "}";
        first = false;
      }
    std::cout << "\n  ],\n  \"refused\": [";
    for (std::size_t i = 0; i < refused.size(); ++i)
      std::cout << (i ? ", " : "") << "\"" << json_escape(refused[i]) << "\"";
    std::cout << "]\n}\n";
    return code;
  }
  std::cout << "Plugin directories searched:\n";
  for (const auto& d : registry.searched()) std::cout << "  " << d << "\n";
  for (PluginKind kind : kinds) {
    std::cout << "\n" << to_string(kind) << "s:\n";
    for (const PluginEntry* e : registry.entries(kind)) {
      std::cout << "  " << e->name << " - " << e->doc << "\n    file: " << e->file << "\n";
      for (const ParameterSpec& s : e->schema.specs()) {
        std::cout << "    " << s.name << " (" << to_string(s.type)
                  << (s.unit.empty() || s.unit == "1" ? "" : ", " + s.unit) << ")";
        if (s.default_value)
          std::cout << " = " << format_value(*s.default_value);
        else if (s.optional)
          std::cout << ", optional";
        else
          std::cout << ", required";
        const std::string range = s.range_str();
        if (!range.empty()) std::cout << ", " << range;
        std::cout << ": " << s.doc << "\n";
      }
      for (const Schema::KeyGroup& g : e->schema.groups()) {
        std::cout << "    " << (g.required ? "exactly" : "at most") << " one of ";
        for (std::size_t k = 0; k < g.names.size(); ++k) std::cout << (k ? ", " : "") << g.names[k];
        std::cout << ": " << g.doc << "\n";
      }
      if (!e->state_variables.empty()) std::cout << "    state variables:\n";
      for (const StateVariable& v : e->state_variables)
        std::cout << "      " << v.name << " (" << (v.unit.empty() ? "no unit given" : v.unit)
                  << ", initially " << v.initial_value << "): " << v.doc << "\n";
    }
  }
  if (!refused.empty()) {
    std::cout << "\nRefused plugin files (fix or remove them):\n";
    for (const std::string& why : refused) std::cout << "  " << why << "\n";
  }
  return code;
}

struct SchemaArguments {
  std::string block;
  bool json_schema = false, markdown = false, list = false;
};

// The scenario's schema: a JSON Schema with the plugins found (as `plugins` finds them), a
// block's table of the scenario reference, or the blocks' paths.
int schema(const SchemaArguments& a) {
  if (a.json_schema + a.markdown + a.list != 1)
    throw UsageError("give one of --json-schema, --markdown [BLOCK] or --list");
  if (!a.block.empty() && !a.markdown) throw UsageError("BLOCK goes with --markdown");
  if (a.json_schema) {
    Registry registry;
    registry.load_directories(Registry::default_search_path());
    std::cout << scenario_json_schema(registry);
    return 0;
  }
  std::vector<std::string> paths = scenario_block_paths();
  paths.erase(paths.begin());  // "": the top level
  if (a.list) {
    for (const std::string& p : paths) std::cout << p << "\n";
    return 0;
  }
  if (!a.block.empty() && std::find(paths.begin(), paths.end(), a.block) == paths.end()) {
    const std::string nearest = nearest_name(a.block, paths);
    std::string list;
    for (const std::string& p : paths) list += (list.empty() ? "" : ", ") + p;
    throw UsageError("the scenario has no block '" + excerpt(a.block) + "'" +
                     (nearest.empty() ? "" : " (did you mean '" + nearest + "'?)") +
                     "; its blocks: " + list);
  }
  std::cout << scenario_block_markdown(a.block);
  return 0;
}

std::string version_text() {
  return std::string("tsuchi ") + TSUCHI_VERSION + " (ABI " + std::to_string(TSUCHI_ABI_VERSION) +
         ", " + TSUCHI_BUILD_MODE + " build, commit " + TSUCHI_COMMIT + ")";
}

// The exit code of a command-line error: the line, and where to read more.
int usage_error(const std::string& what, const CLI::App* command) {
  std::cerr << "tsuchi: error: " << what << " (see: tsuchi "
            << (command && command->get_parent() ? command->get_name() + " " : "") << "--help)\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_pattern("[%H:%M:%S] %v");
  CLI::App app{
      "Tsuchi: the material point method for geomechanics, with plugins.\n"
      "Exit codes: 0 done, 2 bad input, 3 the run failed, 4 stopped with a checkpoint\n"
      "(continue it with run --restart). Plugins are searched in the scenario's\n"
      "plugin_path, then TSUCHI_PLUGIN_PATH, then <libdir>/tsuchi/plugins.",
      "tsuchi"};
  app.set_version_flag("--version", version_text(), "the version, ABI, build type and commit");
  app.require_subcommand(1, 1);
  // an option given twice: the last one counts (as a shell user expects of --out a --out b)
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  int code = 0;

  RunArguments r;
  CLI::App* run_command =
      app.add_subcommand("run", "run a scenario, writing HDF5/XDMF fields and CSV series");
  run_command->add_option("FILE", r.file, "the scenario file")->type_name("FILE")->required();
  run_command
      ->add_option("--out", r.out, "the output folder (default: the scenario's output.directory)")
      ->type_name("DIR");
  run_command->add_flag("--overwrite", r.overwrite, "replace an earlier run's files in the folder");
  run_command->add_option("--max-steps", r.max_steps, "the most steps (default 1e8)")
      ->type_name("N");
  run_command
      ->add_option("--max-memory", r.max_memory,
                   "the most memory: 8G, 512M, ... (default: the memory free)")
      ->type_name("SIZE");
  run_command
      ->add_option("--restart", r.restart, "continue from the newest checkpoint in this folder")
      ->type_name("DIR");
  run_command
      ->add_option("--stop-after-step", r.stop_after,
                   "stop after this step, with a checkpoint (exit 4)")
      ->type_name("N");
  run_command->add_flag("--no-scenario-plugins", r.no_scenario_plugins,
                        "refuse a plugin_path or a UMAT library the file names");
  run_command->add_flag("--quiet", r.quiet, "warnings, errors and the final line only");
  run_command->add_option("--test-exit-in-checkpoint", r.exit_in_checkpoint)
      ->group("")
      ->check(CLI::PositiveNumber);
  run_command->footer("SIGTERM or SIGINT: a checkpoint after the step under way, then exit 4.");
  run_command->callback([&] { code = run(r); });

  std::string check_file;
  bool check_no_plugins = false;
  CLI::App* check_command = app.add_subcommand(
      "check", "validate a scenario without building it, and print it with every default");
  check_command->add_option("FILE", check_file, "the scenario file")->type_name("FILE")->required();
  check_command->add_flag("--no-scenario-plugins", check_no_plugins,
                          "refuse a plugin_path or a UMAT library the file names");
  check_command->callback([&] { code = check(check_file, check_no_plugins); });

  bool json = false, markdown = false;
  CLI::App* plugins_command =
      app.add_subcommand("plugins", "list the plugins found, their files and parameters");
  plugins_command->add_flag("--json", json, "as JSON");
  plugins_command->add_flag("--markdown", markdown, "as the scenario reference's tables");
  plugins_command->callback([&] { code = plugins(json, markdown); });

  SchemaArguments sa;
  CLI::App* schema_command = app.add_subcommand(
      "schema", "the scenario's keys: a JSON Schema for editors, or the reference's tables");
  schema_command->add_flag("--json-schema", sa.json_schema,
                           "a JSON Schema (draft-07) with the plugins found, for editors");
  schema_command->add_flag("--markdown", sa.markdown,
                           "the scenario reference's table of BLOCK (none: the top level)");
  schema_command->add_flag("--list", sa.list, "the blocks' paths, for --markdown");
  schema_command->add_option("BLOCK", sa.block, "a block's path: grid, bodies.rigid, ...")
      ->type_name("BLOCK");
  schema_command->callback([&] { code = schema(sa); });

  std::string test_file, test_out;
  bool no_plot = false;
  CLI::App* element_command =
      app.add_subcommand("element-test", "drive one material point through laboratory paths");
  element_command->add_option("FILE", test_file, "the element-test file")
      ->type_name("FILE")
      ->required();
  element_command->add_option("--out", test_out, "the output folder")->type_name("DIR");
  element_command->add_flag("--no-plot", no_plot, "no PNG plots");
  element_command->callback([&] { code = element_test(test_file, test_out, !no_plot); });

  std::string new_law_name, new_law_directory;
  CLI::App* new_law_command = app.add_subcommand(
      "new-law", "write a compilable law project (law, test with the kit, element tests)");
  new_law_command->add_option("NAME", new_law_name, "the law's name, snake_case")
      ->type_name("NAME")
      ->required();
  new_law_command->add_option("DIR", new_law_directory, "the folder to write (default: NAME)")
      ->type_name("DIR");
  new_law_command->callback([&] { code = new_law(new_law_name, new_law_directory); });

  std::string law_check_file;
  CLI::App* law_check_command = app.add_subcommand(
      "law-check", "put a law through the test kit: objectivity, convergence, NaN, stiffness");
  law_check_command
      ->add_option("FILE", law_check_file,
                   "an element-test file (its material; law_check: options)")
      ->type_name("FILE")
      ->required();
  law_check_command->callback([&] { code = law_check(law_check_file); });

  tsuchi::app::BenchArguments b;
  CLI::App* bench_command =
      app.add_subcommand("bench", "particle-steps per second of a 2-D block (benchmark)");
  bench_command->add_option("--particles", b.particles, "about this many particles")
      ->type_name("N")
      ->check(CLI::Range(4L, 1000000000L));
  bench_command->add_option("--steps", b.steps, "steps a round")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  bench_command->add_option("--repeat", b.repeat, "rounds, the best kept")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  bench_command->add_option("--threads", b.threads, "thread counts, as 1,2")
      ->type_name("N,M")
      ->delimiter(',');
  bench_command->add_option("--shape", b.shape, "shape functions")
      ->check(CLI::IsMember({"linear", "uGIMP", "cpGIMP", "bspline"}));
  bench_command->add_option("--law", b.law, "constitutive law")
      ->check(CLI::IsMember({"linear_elastic", "drucker_prager"}));
  bench_command->add_flag("--laws", b.laws, "stress updates per second of each law instead");
  bench_command->add_flag("--checkpoint", b.checkpoint,
                          "a restart checkpoint's size and times instead");
  bench_command->callback([&] { code = tsuchi::app::bench(b); });

  if (argc == 2 && std::string(argv[1]) == "help") {  // as `tsuchi --help`
    std::cout << app.help();
    return 0;
  }
  bool known = argc <= 1 || argv[1][0] == '-';
  for (const CLI::App* c : app.get_subcommands({})) known = known || c->get_name() == argv[1];
  if (!known)
    return usage_error(
        std::string("unknown command '") + excerpt(argv[1]) +
            "' (run, check, plugins, schema, element-test, law-check, new-law, bench)",
        nullptr);
  try {
    app.parse(argc, argv);
    return code;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const CLI::App* command = nullptr;
    for (const CLI::App* c : app.get_subcommands()) command = c;
    if (argc <= 1) {
      std::cerr << app.help();
      return 2;
    }
    return usage_error(e.what(), command);
  } catch (const UsageError& e) {
    const std::vector<CLI::App*> chosen = app.get_subcommands();
    return usage_error(e.what(), chosen.empty() ? nullptr : chosen.front());
  } catch (const tsuchi::InputError& e) {
    std::cerr << "tsuchi: error: " << e.what() << "\n";
    return 2;
  } catch (const tsuchi::RunError& e) {
    std::cerr << "tsuchi: run failed: " << e.what() << "\n";
    return 3;
  } catch (const std::bad_alloc&) {  // while reading and building the model
    std::cerr << "tsuchi: run failed: out of memory while building the model: it needs more "
                 "memory than is free; check grid.cell_size, the bodies' particles_per_cell and "
                 "the laws' state_variables\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "tsuchi: run failed: " << e.what() << "\n";
    return 3;
  }
}
