// The `tsuchi` command line: run, check, plugins, bench.
// Exit codes: 0 success, 2 bad input (scenario, plugin, parameters, usage), 3 the run failed,
// 4 stopped before its end with a checkpoint (a signal, --stop-after-step).
#include <signal.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "app.hpp"
#include "tsuchi/element_test.hpp"
#include "tsuchi/error.hpp"
#include "tsuchi/memory.hpp"
#include "tsuchi/registry.hpp"
#include "tsuchi/scenario.hpp"

extern char** environ;

namespace {

using namespace tsuchi;

constexpr const char* kUsage =
    "usage: tsuchi <command> [options]\n"
    "  run FILE [--out DIR] [--overwrite] [--max-steps N] [--max-memory SIZE]\n"
    "           [--restart DIR] [--stop-after-step N] [--no-scenario-plugins] [--quiet]\n"
    "                                   run a scenario, writing HDF5/XDMF fields and CSV series\n"
    "                                   (--overwrite: replace an earlier run's files in DIR;\n"
    "                                   --max-steps: default 1e8; --max-memory: 8G, 512M, ...,\n"
    "                                   default the free memory; --restart: continue from the\n"
    "                                   newest checkpoint in DIR; --stop-after-step: stop there\n"
    "                                   with a checkpoint. SIGTERM or SIGINT: a checkpoint\n"
    "                                   after the step under way, then exit 4)\n"
    "  check FILE [--no-scenario-plugins]\n"
    "                                   validate a scenario and print it with every default\n"
    "  --no-scenario-plugins: refuse a plugin_path or a UMAT library the file names (no code\n"
    "                                   from the file is loaded or run)\n"
    "  plugins [--json | --markdown]    list the plugins found, their files and parameters\n"
    "  element-test FILE [--out DIR] [--no-plot]\n"
    "                                   drive one material point through laboratory paths\n"
    "  bench [--particles N] [--steps N] [--repeat N] [--threads N,M] [--shape NAME]\n"
    "        [--checkpoint]             particle-steps per second of a 2-D elastic problem\n"
    "                                   (--checkpoint: a restart checkpoint's size and times)\n"
    "Plugins are searched in the scenario's plugin_path, then TSUCHI_PLUGIN_PATH, then\n"
    "<libdir>/tsuchi/plugins. Exit codes: 0 done, 2 bad input, 3 the run failed, 4 stopped\n"
    "with a checkpoint (continue it with --restart).\n";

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
extern "C" void ask_to_stop(int signal) {
  stop_signal = signal;
}

// SIGTERM and SIGINT stop the run after the step under way, with a checkpoint; a second one
// acts as if there were no handler (SA_RESETHAND).
void stop_on_signals() {
  struct sigaction action {};
  action.sa_handler = ask_to_stop;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
}

int run(const std::vector<std::string>& args) {
  std::string file, out, restart;
  bool quiet = false, overwrite = false;
  Index max_steps = kDefaultMaxSteps, stop_after = 0;
  int exit_in_checkpoint = 0;
  LoadOptions load;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out" && i + 1 < args.size())
      out = args[++i];
    else if (args[i] == "--quiet")
      quiet = true;
    else if (args[i] == "--overwrite")
      overwrite = true;
    else if (args[i] == "--no-scenario-plugins")
      load.scenario_plugins = false;
    else if (args[i] == "--max-steps" && i + 1 < args.size())
      max_steps = parse_count(args[++i], "--max-steps");
    else if (args[i] == "--max-memory" && i + 1 < args.size())
      load.max_memory = parse_size(args[++i], "--max-memory");
    else if (args[i] == "--restart" && i + 1 < args.size())
      restart = args[++i];
    else if (args[i] == "--stop-after-step" && i + 1 < args.size())
      stop_after = parse_count(args[++i], "--stop-after-step");
    else if (args[i] == "--test-exit-in-checkpoint" && i + 1 < args.size())  // tests only
      exit_in_checkpoint = static_cast<int>(parse_count(args[++i], "--test-exit-in-checkpoint"));
    else if (!args[i].empty() && args[i][0] == '-')
      throw UsageError("unknown option " + args[i] + " for run");
    else if (file.empty())
      file = args[i];
    else
      throw UsageError("run takes one scenario file");
  }
  if (file.empty()) throw UsageError("run needs a scenario file: tsuchi run FILE");
  if (quiet) spdlog::set_level(spdlog::level::warn);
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

int element_test(const std::vector<std::string>& args) {
  std::string file, out;
  bool plot = true;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out" && i + 1 < args.size())
      out = args[++i];
    else if (args[i] == "--no-plot")
      plot = false;
    else if (!args[i].empty() && args[i][0] == '-')
      throw UsageError("unknown option " + args[i] + " for element-test");
    else if (file.empty())
      file = args[i];
    else
      throw UsageError("element-test takes one file");
  }
  if (file.empty()) throw UsageError("element-test needs a file: tsuchi element-test FILE");
  Registry registry;
  const auto files = run_element_test_file(file, out, registry);
  for (const std::string& csv : files) spdlog::info("wrote {}", csv);
  // PNG plots (stress-strain, p-q, s-t) with Debian's python3-matplotlib, when present.
  // The script installed beside the app (<prefix>/share/tsuchi/plots), else the source tree's.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::filesystem::path script =
      exe.parent_path().parent_path() / "share" / "tsuchi" / "plots" / "plot_element_test.py";
  if (ec || !std::filesystem::exists(script))
    script = std::filesystem::path(TSUCHI_SHARE_DIR) / "plots" / "plot_element_test.py";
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

int check(const std::vector<std::string>& args) {
  std::string file;
  LoadOptions load;
  for (const std::string& a : args) {
    if (a == "--no-scenario-plugins")
      load.scenario_plugins = false;
    else if (!a.empty() && a[0] == '-')
      throw UsageError("unknown option " + a + " for check");
    else if (file.empty())
      file = a;
    else
      throw UsageError("check takes one scenario file: tsuchi check FILE");
  }
  if (file.empty()) throw UsageError("check needs a scenario file: tsuchi check FILE");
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

int plugins(const std::vector<std::string>& args) {
  bool json = false, markdown = false;
  for (const auto& a : args) {
    if (a == "--json")
      json = true;
    else if (a == "--markdown")
      markdown = true;
    else
      throw UsageError("unknown option " + a + " for plugins");
  }
  if (json && markdown) throw UsageError("give --json or --markdown, not both");
  Registry registry;
  registry.load_directories(Registry::default_search_path());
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
    std::cout << "\n  ]\n}\n";
    return 0;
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
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_pattern("[%H:%M:%S] %v");
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "run") return run(args);
    if (command == "check") return check(args);
    if (command == "plugins") return plugins(args);
    if (command == "bench") return tsuchi::app::bench(args);
    if (command == "element-test") return element_test(args);
    throw UsageError("unknown command '" + command +
                     "' (run, check, plugins, element-test, bench)");
  } catch (const UsageError& e) {
    std::cerr << "tsuchi: error: " << e.what() << "\n" << kUsage;
    return 2;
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
