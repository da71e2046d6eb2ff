// Plugin failures through the real app: a plugin moved out of the search path, a plugin_path
// that does not exist, a plugin built against another ABI version, an unknown name and an
// out-of-range parameter each give a clear message and exit code 2. Also `plugins --json`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support.hpp"
#include "tsuchi/abi.hpp"

namespace {

using namespace tsuchi;
namespace fs = std::filesystem;

std::string write_scenario(const std::string& dir, const std::string& extra_top,
                           const std::string& law_line) {
  const std::string path = dir + "/case.yaml";
  std::ofstream(path) << "tsuchi: 1\n"
                      << extra_top << "grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.25}\n"
                      << "materials:\n  - " << law_line << "\n"
                      << "bodies: [{material: m, box: {min: [0.25, 0.25], max: [0.75, 0.75]}}]\n"
                      << "time: {duration: 0.001}\noutput: {directory: " << dir << "/out}\n";
  return path;
}

const std::string kLaw =
    "{name: m, law: linear_elastic, density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.2}";

TEST(PluginLoading, RunWorksWithThePluginsInPlace) {
  const std::string dir = test::temporary_directory("plugins_ok");
  const auto r = test::run_app("run --quiet " + write_scenario(dir, "", kLaw));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/out/fields.xdmf"));
  EXPECT_TRUE(fs::exists(dir + "/out/fields_000000.h5"));
  EXPECT_TRUE(fs::exists(dir + "/out/series.csv"));
}

TEST(PluginLoading, PluginMovedOutOfTheSearchPath) {
  // A copy of the installed layout (bin/, lib/, lib/tsuchi/plugins/) without linear_elastic.
  const std::string root = test::temporary_directory("plugins_moved");
  fs::create_directories(root + "/bin");
  fs::create_directories(root + "/lib/tsuchi/plugins");
  fs::copy_file(test::binary_path("bin/tsuchi"), root + "/bin/tsuchi");
  for (const auto& f : fs::directory_iterator(test::binary_path("lib")))
    if (f.is_regular_file() || f.is_symlink())
      fs::copy(f.path(), root + "/lib/" + f.path().filename().string(),
               fs::copy_options::copy_symlinks);
  for (const auto& f : fs::directory_iterator(test::binary_path("lib/tsuchi/plugins")))
    if (f.path().filename() != "libtsuchi_linear_elastic.so")
      fs::copy_file(f.path(), root + "/lib/tsuchi/plugins/" + f.path().filename().string());
  const auto r = test::run_app("run " + write_scenario(root, "", kLaw),
                               "env -u TSUCHI_PLUGIN_PATH " + root + "/bin/tsuchi");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown constitutive law 'linear_elastic'"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("Plugin directories searched: " + root + "/lib/tsuchi/plugins"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("case.yaml:4:20"), std::string::npos) << r.output;
}

TEST(PluginLoading, MissingPluginDirectory) {
  const std::string dir = test::temporary_directory("plugins_missing_dir");
  const auto r =
      test::run_app("run " + write_scenario(dir, "plugin_path: [no_such_plugins]\n", kLaw));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("case.yaml:2:15"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no_such_plugins does not exist"), std::string::npos) << r.output;
}

TEST(PluginLoading, AbiMismatchIsRefusedBeforeRegistration) {
  const std::string dir = test::temporary_directory("plugins_abi");
  const std::string plugins = test::binary_path("tests/plugins/bad_abi");
  const auto r =
      test::run_app("run " + write_scenario(dir, "plugin_path: [" + plugins + "]\n", kLaw));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("libtsuchi_test_bad_abi.so was built against Tsuchi plugin ABI 999"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("this Tsuchi uses ABI " + std::to_string(TSUCHI_ABI_VERSION)),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("rebuild the plugin"), std::string::npos) << r.output;
}

TEST(PluginLoading, UnknownNameAndOutOfRangeParameter) {
  const std::string dir = test::temporary_directory("plugins_names");
  auto r = test::run_app("run " +
                         write_scenario(dir, "", "{name: m, law: druker_prager, density: 1000}"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown constitutive law 'druker_prager'"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("Registered constitutive laws: drucker_prager, linear_elastic, "
                          "modified_cam_clay, mohr_coulomb"),
            std::string::npos)
      << r.output;
  r = test::run_app(
      "run " +
      write_scenario(
          dir, "",
          "{name: m, law: linear_elastic, density: 1000, youngs_modulus: -5, poisson_ratio: 0.2}"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("youngs_modulus [Pa] must be in (0, inf)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("case.yaml:4:"), std::string::npos) << r.output;
}

TEST(PluginLoading, PluginsJsonListsSchemas) {
  const auto r = test::run_app("plugins --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* name :
       {"\"name\": \"linear_elastic\"", "\"name\": \"linear\"", "\"name\": \"velocity\"",
        "\"name\": \"gravity\"", "\"name\": \"youngs_modulus\"", "\"unit\": \"Pa\"",
        "libtsuchi_linear_elastic.so"})
    EXPECT_NE(r.output.find(name), std::string::npos) << name;
}

// The generated part of docs/scenario-reference.md is what the plugins' schemas say now.
TEST(PluginLoading, ScenarioReferenceMatchesTheSchemas) {
  const auto r = test::run_app("plugins --markdown");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(test::source_path("docs/scenario-reference.md"));
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::string begin = "<!-- generated by tsuchi plugins --markdown: begin -->\n";
  const std::string end = "<!-- generated by tsuchi plugins --markdown: end -->";
  const auto a = doc.find(begin), b = doc.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(doc.substr(a + begin.size(), b - a - begin.size()), r.output)
      << "regenerate it: build/bin/tsuchi plugins --markdown";
}

TEST(PluginLoading, RunFailureExitsThreeAndKeepsOutput) {
  // A body thrown out of the grid: exit 3, the message names the particle, output is written.
  const std::string dir = test::temporary_directory("plugins_run_failure");
  const std::string path = dir + "/case.yaml";
  std::ofstream(path)
      << "tsuchi: 1\ngrid: {origin: [0, 0], extent: [1, 1], cell_size: 0.25}\n"
      << "materials: [" << kLaw << "]\n"
      << "bodies: [{material: m, velocity: [50, 0], box: {min: [0.25, 0.25], max: [0.75, 0.75]}}]\n"
      << "time: {duration: 1, dt: 0.001}\noutput: {directory: " << dir << "/out}\n";
  const auto r = test::run_app("run " + path);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("left the grid"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("material 'm'"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/out/fields_000001.h5"));
  EXPECT_TRUE(fs::exists(dir + "/out/series.csv"));
}

}  // namespace

namespace {

TEST(PluginLoading, BuildModeMismatchIsRefused) {
  Registry registry;
  const std::string dir = test::binary_path("tests/plugins/other_mode");
  try {
    registry.load_directories({dir});
    FAIL() << "a plugin of the other build mode must be refused";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("libtsuchi_test_other_mode.so is a "), std::string::npos) << m;
    EXPECT_NE(m.find("but this Tsuchi is a " TSUCHI_BUILD_MODE " build"), std::string::npos) << m;
    EXPECT_NE(m.find("CMAKE_BUILD_TYPE"), std::string::npos) << m;
  }
  EXPECT_TRUE(registry.all().empty());
}

// One refused file in the search path (here a plugin of the other build mode) used to make
// `tsuchi plugins` list nothing: it lists every plugin that loads, then the refused files with
// why, and exits 2.
TEST(PluginLoading, PluginsListsWhatLoadsAndNamesTheRefusedFile) {
  const std::string other = test::binary_path("tests/plugins/other_mode");
  const auto r = test::run_app(
      "plugins", "TSUCHI_PLUGIN_PATH=" + other + " " + test::binary_path("bin/tsuchi"));
  std::printf("exit %d\n%s", r.exit_code, r.output.c_str());
  EXPECT_EQ(r.exit_code, 2);
  for (const char* part :
       {"  linear_elastic - ", "  drucker_prager - ", "  gimp - ",
        "Refused plugin files (fix or remove them):", "libtsuchi_test_other_mode.so is a "})
    EXPECT_NE(r.output.find(part), std::string::npos) << part;
  const auto json = test::run_app(
      "plugins --json", "TSUCHI_PLUGIN_PATH=" + other + " " + test::binary_path("bin/tsuchi"));
  EXPECT_EQ(json.exit_code, 2);
  EXPECT_NE(json.output.find("\"refused\": [\"plugin file "), std::string::npos) << json.output;
  EXPECT_NE(json.output.find("\"name\": \"linear_elastic\""), std::string::npos);
}

// `tsuchi plugins` lists a law's state variables (name, unit, initial value, doc).
TEST(PluginLoading, PluginsListsTheLawsStateVariables) {
  const auto r = test::run_app("plugins");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* part :
       {"    state variables:\n      equivalent_plastic_strain (1, initially 0): sqrt(2/3",
        "      yield_state (1, initially 0): last update: 0 elastic, 1 cone"})
    EXPECT_NE(r.output.find(part), std::string::npos) << part;
}

TEST(PluginLoading, DuplicateNamesNameBothFiles) {
  // The same plugin under a second file name registers "linear_elastic" twice.
  const std::string dir = test::temporary_directory("plugins_duplicate");
  const std::string copy = dir + "/libtsuchi_linear_elastic_copy.so";
  fs::copy_file(test::binary_path("lib/tsuchi/plugins/libtsuchi_linear_elastic.so"), copy);
  Registry registry;
  try {
    registry.load_directories({dir, test::binary_path("lib/tsuchi/plugins")});
    FAIL() << "a name registered twice must be an error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("constitutive law 'linear_elastic' is registered twice"), std::string::npos)
        << m;
    EXPECT_NE(m.find(copy), std::string::npos) << m;
    EXPECT_NE(m.find("plugins/libtsuchi_linear_elastic.so"), std::string::npos) << m;
  }
}

TEST(PluginLoading, CheckPrintsTheResolvedScenario) {
  auto r = test::run_app("check " +
                         test::source_path("share/scenarios/verification/colliding_disks.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("valid"), std::string::npos);
  EXPECT_NE(r.output.find("courant: 0.5"), std::string::npos) << r.output;  // a default
  EXPECT_NE(r.output.find("particles_per_cell: 2"), std::string::npos) << r.output;
  r = test::run_app("check " + test::source_path("share/scenarios/no_such_file.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no such file: "), std::string::npos) << r.output;
  r = test::run_app("frobnicate");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown command 'frobnicate'"), std::string::npos) << r.output;
}

// The command line (issue 20: `tsuchi run --help`, `bench --help` and `--version` were errors,
// and --quiet dropped even the last line): every subcommand has --help, --version says the
// version, ABI, build type and commit, a bad option is named, and --quiet keeps the summary.
TEST(PluginLoading, EveryCommandHasHelpAndTheAppItsVersion) {
  const std::vector<std::pair<std::string, std::string>> commands = {
      {"run", "--restart"},
      {"check", "--no-scenario-plugins"},
      {"plugins", "--json"},
      {"element-test", "--no-plot"},
      {"bench", "--particles"}};
  for (const auto& [command, option] : commands) {
    const auto r = test::run_app(command + " --help");
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.output;
    EXPECT_NE(r.output.find("Usage: tsuchi " + command), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(option), std::string::npos) << r.output;
  }
  auto r = test::run_app("--version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ABI " + std::to_string(TSUCHI_ABI_VERSION)), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(" build, commit "), std::string::npos) << r.output;
  r = test::run_app("run --frobnicate x.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--frobnicate"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tsuchi run --help"), std::string::npos) << r.output;
  const std::string out = test::temporary_directory("app_quiet");
  r = test::run_app("run " +
                    test::source_path("share/scenarios/verification/wall_compression.yaml") +
                    " --out " + out + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("done: 954 steps"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("running '"), std::string::npos) << r.output;  // the first line goes
}

}  // namespace

namespace {

// Issue 17: `check` loaded every libtsuchi_*.so of a scenario's plugin_path, which runs the
// library's constructors before the scenario is even read. Now it reads them as files only.
// This plugin's constructor writes a marker file when the library is loaded: `check` leaves
// none and names the block it could not check; `run` loads it (the marker appears), so the
// test would see a load.
TEST(PluginLoading, CheckReadsAScenariosPluginsAsFilesOnly) {
  const std::string dir = test::temporary_directory("plugins_check_no_load");
  const std::string plugins = test::binary_path("tests/plugins/load_marker");
  const std::string marker = dir + "/loaded";
  const std::string env = "TSUCHI_TEST_LOAD_MARKER=" + marker + " ";
  const std::string file = write_scenario(dir, "plugin_path: [" + plugins + "]\n", kLaw);
  std::ofstream(file, std::ios::app)
      << "conditions: [{type: velocity, face: y_min, velocity_y: 0}, {type: from_my_plugins}]\n";
  const auto check = test::run_app("check " + file, env + test::binary_path("bin/tsuchi"));
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_FALSE(fs::exists(marker)) << "check loaded the scenario's plugin library";
  EXPECT_NE(check.output.find("# not checked here: conditions[1] (" + file + ":9:"),
            std::string::npos)
      << check.output;
  EXPECT_NE(check.output.find("boundary condition 'from_my_plugins' is none of the installed"),
            std::string::npos)
      << check.output;
  // what only loading would tell (a name registered twice, another ABI) is said to be left
  EXPECT_NE(check.output.find("# not checked here: plugin_path: " + plugins +
                              "/libtsuchi_test_load_marker.so were read as files, not loaded"),
            std::string::npos)
      << check.output;
  // run loads the library (and then refuses the condition type nobody registered)
  const auto run = test::run_app("run " + file, env + test::binary_path("bin/tsuchi"));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("from_my_plugins"), std::string::npos) << run.output;
  EXPECT_TRUE(fs::exists(marker)) << "run did not load the plugin: the test cannot see a load";
}

// A plugin_path naming the installed plugin directory itself (review of issue 17's change): its
// plugins are the installed ones, so check loads them and validates as usual, here refusing a
// negative Young's modulus (before, the directory was only inspected and nothing validated).
TEST(PluginLoading, CheckLoadsAPluginPathThatIsTheInstalledDirectory) {
  const std::string dir = test::temporary_directory("plugins_installed_path");
  const std::string file = write_scenario(
      dir, "plugin_path: [" + test::binary_path("lib/tsuchi/plugins") + "]\n",
      "{name: m, law: linear_elastic, density: 1000, youngs_modulus: -5, poisson_ratio: 0.2}");
  const auto r = test::run_app("check " + file);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("youngs_modulus"), std::string::npos) << r.output;
}

// A library that is no plugin (here the C library under a plugin's name) is refused from its
// file alone, by check and run alike, before dlopen could run its constructors.
TEST(PluginLoading, ALibraryWithoutTheEntryPointIsRefusedAsAFile) {
  const std::string dir = test::temporary_directory("plugins_not_a_plugin");
  fs::create_directories(dir + "/plugins");
  fs::copy_file("/lib/x86_64-linux-gnu/libc.so.6", dir + "/plugins/libtsuchi_fake.so");
  const std::string file = write_scenario(dir, "plugin_path: [plugins]\n", kLaw);
  for (const char* command : {"check ", "run "}) {
    const auto r = test::run_app(command + file);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("case.yaml:2:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("libtsuchi_fake.so is not a Tsuchi plugin: it has no "
                            "tsuchi_plugin_entry symbol"),
              std::string::npos)
        << r.output;
  }
}

}  // namespace

#include <cstring>
#include <random>

#include <elf.h>

#include "tsuchi/memory.hpp"
#include "tsuchi/shared_library.hpp"

namespace {

// The ELF reader behind both: what it finds in real files, and no crash or hang on damaged
// ones (every offset comes from the file).
TEST(SharedLibrary, IsReadAsAFile) {
  const std::string libc = "/lib/x86_64-linux-gnu/libc.so.6";
  const std::string plugin = test::binary_path("lib/tsuchi/plugins/libtsuchi_linear.so");
  EXPECT_EQ(inspect_shared_library(plugin, "tsuchi_plugin_entry").problem, LibraryProblem::none);
  EXPECT_EQ(inspect_shared_library(libc, "abort").problem, LibraryProblem::none);
  EXPECT_EQ(inspect_shared_library(libc, "").problem, LibraryProblem::none);
  EXPECT_EQ(inspect_shared_library(libc, "tsuchi_plugin_entry").problem, LibraryProblem::no_symbol);
  // a symbol the library uses but does not define is not exported by it
  EXPECT_EQ(inspect_shared_library(plugin, "dlopen").problem, LibraryProblem::no_symbol);
  const std::string dir = test::temporary_directory("shared_library");
  EXPECT_EQ(inspect_shared_library(dir + "/missing.so", "").problem, LibraryProblem::unreadable);
  EXPECT_EQ(inspect_shared_library(dir, "").problem, LibraryProblem::unreadable);
  std::ofstream(dir + "/text.so") << "<html>not a library</html>\n";
  EXPECT_EQ(inspect_shared_library(dir + "/text.so", "").problem, LibraryProblem::not_elf);

  std::ifstream in(libc, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 4096u);
  auto inspect = [&](const std::string& content, const std::string& symbol) {
    std::ofstream(dir + "/damaged.so", std::ios::binary) << content;
    return inspect_shared_library(dir + "/damaged.so", symbol).problem;
  };
  EXPECT_EQ(inspect(bytes.substr(0, 40), "abort"), LibraryProblem::not_elf);  // header cut
  EXPECT_EQ(inspect(bytes.substr(0, 4096), "abort"), LibraryProblem::no_symbols);
  std::string changed = bytes;
  changed[4] = 1;  // ELFCLASS32
  EXPECT_EQ(inspect(changed, "abort"), LibraryProblem::wrong_class);
  changed = bytes;
  changed[16] = 2;  // e_type ET_EXEC
  EXPECT_EQ(inspect(changed, "abort"), LibraryProblem::not_shared);
  changed = bytes;
  changed[18] = static_cast<char>(183);  // e_machine EM_AARCH64: dlopen would refuse it
  EXPECT_EQ(inspect(changed, "abort"), LibraryProblem::wrong_class);
  // Review: tables claiming sizes beyond the file (here 200 MB each in a 2 MB file) were
  // allocated before they were found not to fit. Now nothing is sized by them.
  {
    Elf64_Ehdr header{};
    std::memcpy(&header, bytes.data(), sizeof header);
    changed = bytes;
    for (int k = 0; k < header.e_shnum; ++k) {
      Elf64_Shdr section{};
      const std::size_t at = header.e_shoff + k * sizeof(Elf64_Shdr);
      std::memcpy(&section, changed.data() + at, sizeof section);
      if (section.sh_type == SHT_DYNSYM || section.sh_type == SHT_STRTAB)
        section.sh_size = 200u << 20;
      std::memcpy(changed.data() + at, &section, sizeof section);
    }
    const double before = peak_resident_memory();
    EXPECT_EQ(inspect(changed, "abort"), LibraryProblem::no_symbols);
    if (!test::address_sanitizer()) {
      EXPECT_LT(peak_resident_memory() - before, 100e6) << "the tables were allocated";
    }
  }
  // Random bytes over the file header, the section headers or anywhere: an answer, with no
  // read outside the file (the sanitizer build would report one).
  std::uint64_t section_headers = 0;
  std::memcpy(&section_headers, bytes.data() + 0x28, sizeof section_headers);  // e_shoff
  ASSERT_LT(section_headers, bytes.size());
  std::mt19937 random(17);
  for (int trial = 0; trial < 300; ++trial) {
    changed = bytes;
    for (int k = 0; k < 16; ++k) {
      const std::size_t at = trial % 3 == 0 ? random() % 64
                             : trial % 3 == 1
                                 ? section_headers + random() % (bytes.size() - section_headers)
                                 : random() % bytes.size();
      changed[at] = static_cast<char>(random());
    }
    EXPECT_NE(inspect(changed, "abort"), LibraryProblem::unreadable);
  }
}

}  // namespace
