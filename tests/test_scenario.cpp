// Strict scenario reading: every error names file:line:column and what was expected; `check`
// prints the resolved scenario with defaults.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "support.hpp"
#include "tsuchi/element_test.hpp"
#include "tsuchi/error.hpp"
#include "tsuchi/output.hpp"

namespace {

using namespace tsuchi;
using test::error_of;
using test::replace;

const std::string kGood = std::string(
                              "tsuchi: 1\n"
                              "grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}\n") +
                          test::kBlockOnFloor;

TEST(Scenario, GoodScenarioResolvesDefaults) {
  Registry registry;
  auto sim = load_scenario_text(kGood, "case.yaml", registry);
  EXPECT_EQ(sim->dimension(), 2);
  EXPECT_NE(sim->resolved_yaml.find("scheme: musl"), std::string::npos);
  EXPECT_NE(sim->resolved_yaml.find("courant: 0.5"), std::string::npos);
  EXPECT_NE(sim->resolved_yaml.find("particles_per_cell: 2"), std::string::npos);
  EXPECT_NE(sim->resolved_yaml.find("type: linear"), std::string::npos);
  // 0.6 x 0.4 m at 2 x 2 particles per 0.1 m cell
  EXPECT_EQ(test::as<2>(*sim).solver.particles.count, 6 * 4 * 4);
  // The resolved text is itself a valid scenario.
  Registry again;
  EXPECT_NO_THROW(load_scenario_text(sim->resolved_yaml, "resolved.yaml", again));
}

TEST(Scenario, UnknownKeyNamesLineColumnAndNearest) {
  const std::string e =
      error_of(replace(kGood, "time: {duration: 0.01}", "time: {duration: 0.01, corant: 0.3}"));
  EXPECT_NE(e.find("case.yaml:9:24"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'corant'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'courant'"), std::string::npos) << e;
}

TEST(Scenario, WrongTypeIsAnError) {
  const std::string e = error_of(replace(kGood, "cell_size: 0.1", "cell_size: fine"));
  EXPECT_NE(e.find("case.yaml:2:51"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a finite real number, got 'fine'"), std::string::npos) << e;
}

TEST(Scenario, OutOfRangeParameterNamesTheRange) {
  const std::string e = error_of(replace(kGood, "poisson_ratio: 0.3", "poisson_ratio: 0.7"));
  EXPECT_NE(e.find("case.yaml:4:92"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  EXPECT_NE(e.find("[-0.999, 0.5)"), std::string::npos) << e;
}

// Issue 17: a condition named with a comma or a newline broke the header of reactions.csv,
// and a 1 MB plugin name was echoed whole. Names are refused where they are given, briefly.
TEST(Scenario, NamesThatWouldBreakTheCsvColumnsAreRefused) {
  const std::string comma = error_of(replace(kGood, "{type: velocity, face: y_min",
                                             "{name: \"floor,left\", type: velocity, face: y_min"));
  EXPECT_NE(comma.find("case.yaml:8:"), std::string::npos) << comma;
  EXPECT_NE(comma.find("comma"), std::string::npos) << comma;
  const std::string newline = error_of(replace(kGood, "{type: velocity, face: y_min",
                                               "{name: \"a\\nb\", type: velocity, face: y_min"));
  EXPECT_NE(newline.find("control character"), std::string::npos) << newline;
  const std::string quote = error_of(replace(kGood, "{name: soil,", "{name: 'so\"il',"));
  EXPECT_NE(quote.find("double quote"), std::string::npos) << quote;
  const std::string long_name =
      error_of(replace(kGood, "{type: velocity, face: y_min",
                       "{name: " + std::string(1000000, 'x') + ", type: velocity, face: y_min"));
  EXPECT_NE(long_name.find("1000000 characters"), std::string::npos) << long_name.substr(0, 300);
  EXPECT_LT(long_name.size(), 400u);
  EXPECT_EQ(error_of(replace(kGood, "{type: velocity, face: y_min",
                             "{name: floor_1.left-side, type: velocity, face: y_min")),
            "(no error)");
}

// Issue 20: reactions.csv names a column <condition>_<value>, every character of the condition's
// name but a letter, digit or '_' as '_' (numpy.genfromtxt(names=True) keeps such names). Two
// conditions that would give one column its name are refused where the later one is given.
TEST(Scenario, ConditionsThatWouldShareAReactionColumnAreRefused) {
  const std::string clash =
      error_of(replace(kGood, "  - {type: velocity, face: y_min, velocity_y: 0}\n",
                       "  - {name: left-wall, type: velocity, face: x_min, velocity_x: 0}\n"
                       "  - {name: left_wall, type: velocity, face: y_min, velocity_y: 0}\n"));
  EXPECT_NE(clash.find("case.yaml:9:"), std::string::npos) << clash;
  EXPECT_NE(clash.find("condition 'left_wall' (constraint) and condition 'left-wall' both give "
                       "the reactions.csv column 'left_wall_force_x'"),
            std::string::npos)
      << clash;
  Registry registry;
  auto sim = load_scenario_text(replace(kGood, "{type: velocity, face: y_min",
                                        "{name: floor-1.b, type: velocity, face: y_min"),
                                "case.yaml", registry);
  const auto columns = reaction_columns(test::as<2>(*sim).solver.conditions);
  ASSERT_EQ(columns.size(), 2u);
  EXPECT_EQ(columns[0].name, "floor_1_b_force_x");
  EXPECT_EQ(columns[1].unit, "N/m");  // 2-D: per metre of thickness
}

// Issue 17: `time: {dt: 1e-300}` passed `check` and the run never ended (its ETA a 300-digit
// number). The run is refused before it starts when its first time step says it would take
// more than the limit of steps, and stopped when it reaches the limit anyway.
TEST(Scenario, ARunThatWouldNeverEndIsRefusedBeforeItStarts) {
  Registry registry;
  auto sim = load_scenario_text(
      replace(kGood, "time: {duration: 0.01}", "time: {duration: 1, dt: 1.0e-300}"), "case.yaml",
      registry);
  EXPECT_DOUBLE_EQ(sim->estimated_steps(), 1e300);
  try {
    sim->run(test::quiet_run());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("about 1e+300 steps"), std::string::npos) << m;
    EXPECT_NE(m.find("--max-steps"), std::string::npos) << m;
  }
  // the estimate of a Courant run: C h / sqrt(M / rho), M = E (1 - nu) / ((1 + nu)(1 - 2 nu))
  Registry again;
  auto courant = load_scenario_text(kGood, "case.yaml", again);
  const double c = std::sqrt(1.0e7 * 0.7 / (1.3 * 0.4) / 1800.0);
  EXPECT_NEAR(courant->estimated_dt, 0.5 * 0.1 / c, 1e-12 * courant->estimated_dt);
}

TEST(Scenario, ARunIsStoppedAtTheMostStepsAllowed) {
  // two stages of 1.5 steps each: 3 steps estimated, 4 taken (each stage's last one cut short)
  const std::string staged = replace(kGood, "time: {duration: 0.01}",
                                     "time: {dt: 0.001}\nstages:\n  - {name: a, duration: 0.0015}\n"
                                     "  - {name: b, duration: 0.0015}");
  auto run = [&](Index max_steps) {
    Registry registry;
    auto sim = load_scenario_text(staged, "case.yaml", registry);
    RunOptions options = test::quiet_run();
    options.max_steps = max_steps;
    return sim->run(options).steps;
  };
  try {
    run(3);
    ADD_FAILURE() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("stopped after 3 steps"), std::string::npos) << e.what();
  }
  EXPECT_EQ(run(4), 4);
}

// Issue 17: `check` passed what `run` refused. B-splines on a one-cell grid: run exited 2
// without file:line:col; a body velocity of 1e300: run exited 3 ("wave speed is inf"); a body
// partly outside the grid: clipped silently, then it left the grid.
TEST(Scenario, WhatARunWouldRefuseIsRefusedAtLoad) {
  const std::string one_cell = error_of(
      replace(replace(kGood, "extent: [1, 1], cell_size: 0.1", "extent: [0.1, 1], cell_size: 0.1"),
              "tsuchi: 1\n", "tsuchi: 1\nshape_function: bspline\n"));
  EXPECT_NE(one_cell.find("case.yaml:2:17"), std::string::npos) << one_cell;
  EXPECT_NE(one_cell.find("needs at least 2 cells"), std::string::npos) << one_cell;

  const std::string outside = error_of(replace(kGood, "max: [0.8, 0.6]", "max: [0.8, 1.3]"));
  EXPECT_NE(outside.find("case.yaml:6:5"), std::string::npos) << outside;
  EXPECT_NE(outside.find("reaches beyond the grid in y"), std::string::npos) << outside;

  Registry registry;
  auto fast =
      load_scenario_text(replace(kGood, "box: {min: [0.2, 0.2], max: [0.8, 0.6]}",
                                 "box: {min: [0.2, 0.2], max: [0.8, 0.6]}, velocity: [1.0e300, 0]"),
                         "case.yaml", registry);
  EXPECT_GT(fast->estimated_steps(), 1e290);  // check says so
  try {
    fast->run(test::quiet_run());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {  // bad input (exit 2), before any step
    EXPECT_NE(std::string(e.what()).find("--max-steps"), std::string::npos) << e.what();
  }
}

// Issue 17: misleading messages. A folder given as the scenario ("must be a YAML mapping") or
// as an element-test file (exit 3, a libstdc++ message); 10^5-deep nesting ("bad file"); a
// 10 MB key ("illegal map value"); a 1 MB plugin name echoed whole.
TEST(Scenario, MessagesSayWhatIsWrong) {
  const std::string dir = test::temporary_directory("folder_as_file");
  std::ofstream(dir + "/model.yaml") << kGood;
  Registry registry;
  auto error = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string folder = error([&] { load_scenario(dir, registry); });
  EXPECT_NE(folder.find("is a folder, not a scenario file"), std::string::npos) << folder;
  EXPECT_NE(folder.find("holds model.yaml"), std::string::npos) << folder;
  const std::string tests = error([&] { run_element_test_file(dir, dir + "/out", registry); });
  EXPECT_NE(tests.find("is a folder, not an element-test file"), std::string::npos) << tests;
  const std::string missing = error([&] { load_scenario(dir + "/nothing.yaml", registry); });
  EXPECT_NE(missing.find("no such file"), std::string::npos) << missing;

  const std::string deep =
      error_of("tsuchi: 1\ntitle: " + std::string(100000, '[') + std::string(100000, ']') + "\n");
  EXPECT_NE(deep.find("levels deep"), std::string::npos) << deep.substr(0, 300);
  const std::string key = error_of("tsuchi: 1\n" + std::string(10000000, 'k') + ": 1\n");
  EXPECT_NE(key.find("longer than 1024 characters"), std::string::npos) << key.substr(0, 300);
  const std::string plugin =
      error_of(replace(kGood, "law: linear_elastic", "law: " + std::string(1000000, 'q')));
  EXPECT_NE(plugin.find("unknown constitutive law"), std::string::npos) << plugin.substr(0, 300);
  EXPECT_NE(plugin.find("(1000000 characters)"), std::string::npos) << plugin.substr(0, 300);
  EXPECT_LT(plugin.size(), 1000u);
}

// Issue 17: a scenario from someone else may bring code: a plugin_path whose libraries run
// their constructors when loaded, a UMAT `library` whose symbol is called (`library:
// libc.so.6, symbol: abort` ended `tsuchi check` with SIGABRT). --no-scenario-plugins refuses
// both where they are written; nothing is loaded or called (this test would abort otherwise).
TEST(Scenario, NoScenarioPluginsRefusesTheCodeAFileBrings) {
  LoadOptions safe;
  safe.scenario_plugins = false;
  auto error = [&](const std::string& text) {
    Registry registry;
    try {
      load_scenario_text(text, "case.yaml", registry, safe);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string paths = error(replace(kGood, "tsuchi: 1\n", "tsuchi: 1\nplugin_path: [.]\n"));
  EXPECT_NE(paths.find("case.yaml:2:"), std::string::npos) << paths;
  EXPECT_NE(paths.find("--no-scenario-plugins"), std::string::npos) << paths;
  const std::string umat = error(replace(
      kGood, "law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3",
      "law: umat, density: 1800, library: libc.so.6, symbol: abort, wave_modulus: 1.0e7"));
  EXPECT_NE(umat.find("case.yaml:4:"), std::string::npos) << umat;
  EXPECT_NE(umat.find("would load and run the library that 'library' names"), std::string::npos)
      << umat;
  EXPECT_EQ(error(kGood), "(no error)");  // a file that brings no code loads as before
}

// Issue 17: out of memory was reported as "run failed" with std::bad_alloc's "std::bad_alloc".
// A model of 1.5e9 particles under a 1 GB address-space limit, with --max-memory set above it so
// that the estimate lets it through: the app says it ran out of memory, and what to change.
TEST(Scenario, OutOfMemoryIsReportedAsSuch) {
  if (test::address_sanitizer()) GTEST_SKIP() << "AddressSanitizer reserves the address space";
  const std::string dir = test::temporary_directory("out_of_memory");
  std::ofstream(dir + "/big.yaml")
      << replace(replace(kGood, "cell_size: 0.1", "cell_size: 0.0002"), "max: [0.8, 0.6]}",
                 "max: [0.8, 0.6]}, particles_per_cell: 16");
  const auto r = test::run_app("run " + dir + "/big.yaml --max-memory 1T --out " + dir + "/out",
                               "ulimit -v 1000000 && " + test::binary_path("bin/tsuchi"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("out of memory"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("grid.cell_size"), std::string::npos) << r.output;
}

// Issue 17: a mistyped cell_size made `check` alone take over 10 GB (it built the model), and
// `run` died of bad_alloc after 7.8 GB. Now `check`, under a 1 GB address-space limit, counts
// the 1.5e9 particles without making them and prints the estimate with a warning; `run`
// refuses the model before building any of it, with the numbers and what to change.
TEST(Scenario, ModelsAboveTheMemoryAreEstimatedNotBuilt) {
  if (test::address_sanitizer()) GTEST_SKIP() << "AddressSanitizer reserves the address space";
  const std::string dir = test::temporary_directory("too_big");
  const std::string file = dir + "/big.yaml";
  std::ofstream(file) << replace(replace(kGood, "cell_size: 0.1", "cell_size: 0.0002"),
                                 "max: [0.8, 0.6]}", "max: [0.8, 0.6]}, particles_per_cell: 16");
  const std::string limited = "ulimit -v 1000000 && " + test::binary_path("bin/tsuchi");
  const auto check = test::run_app("check " + file, limited);
  EXPECT_EQ(check.exit_code, 0) << check.output;
  // 48000 x 32000 particles (the body's 0.6 x 0.4 m at 16 per 0.0002 m cell and direction)
  EXPECT_NE(check.output.find("# 1536000000 particles; memory about"), std::string::npos)
      << check.output;
  EXPECT_NE(check.output.find("# warning: that is more than the"), std::string::npos)
      << check.output;
  // its condition (a velocity face) is checked without particles: nothing is left to `run`
  EXPECT_EQ(check.output.find("# not checked here:"), std::string::npos) << check.output;
  const auto run = test::run_app("run " + file + " --out " + dir + "/out", limited);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("big.yaml:2:"), std::string::npos) << run.output;  // cell_size
  EXPECT_NE(run.output.find("1536000000 particles"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("this machine has free"), std::string::npos) << run.output;
  const auto capped =
      test::run_app("run " + file + " --max-memory 512M --out " + dir + "/out", limited);
  EXPECT_EQ(capped.exit_code, 2) << capped.output;
  EXPECT_NE(capped.output.find("more than the 512 MB --max-memory allows"), std::string::npos)
      << capped.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));  // refused before the output folder was made
  // Found by the fuzzer: a body along a row of 9e8 cells held its candidate coordinates in
  // arrays (14 GB) before its particles were counted. A uniform axis is now arithmetic.
  const std::string row = dir + "/row.yaml";
  std::ofstream(row) << "tsuchi: 1\n"
                        "grid: {origin: [0, 0], extent: [0.9, 1.0e-9], cell_size: 1.0e-9}\n"
                        "materials:\n"
                        "  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: "
                        "1.0e7, poisson_ratio: 0.3}\n"
                        "bodies:\n"
                        "  - {material: soil, particles_per_cell: 1, box: {min: [0, 0], max: "
                        "[0.9, 1.0e-9]}}\n"
                        "time: {duration: 1.0e-9}\n";
  const auto along = test::run_app("check " + row, limited);
  EXPECT_EQ(along.exit_code, 0) << along.output;
  EXPECT_NE(along.output.find("# 900000000 particles; memory about"), std::string::npos)
      << along.output;
}

// Issue 17: `check` made the particles of models under 1 GB so that the conditions could be
// placed on them, and above that left every condition's node and particle sets to `run`
// ("# not checked here: the model ... was not built"), exit 0. Each of these mistakes in a
// model of 1.5e9 particles now ends `check`, under a 1 GB address-space limit, at its line:
// the conditions check themselves against the bodies' layout, with no particle made. A
// velocity box over the whole grid (2.5e7 nodes) is left to `run`, not selected.
TEST(Scenario, ConditionsOfModelsAboveTheMemoryAreCheckedWithoutParticles) {
  if (test::address_sanitizer()) GTEST_SKIP() << "AddressSanitizer reserves the address space";
  const std::string dir = test::temporary_directory("too_big_conditions");
  // 48000 x 32000 particles, 1.25e-5 m apart: the top row at y = 0.6 - 6.25e-6 m
  const std::string big = replace(replace(kGood, "cell_size: 0.1", "cell_size: 0.0002"),
                                  "max: [0.8, 0.6]}", "max: [0.8, 0.6]}, particles_per_cell: 16");
  const std::string limited = "ulimit -v 1000000 && " + test::binary_path("bin/tsuchi");
  const struct {
    const char* name;
    const char* condition;
    int exit_code;
    const char* message;
  } cases[] = {
      {"traction_above",
       "{type: traction, surface: y_max, traction: [0, -1.0e4], "
       "box_min: [0.2, 0.61], box_max: [0.8, 0.62]}",
       2, "the traction condition's box holds no particle"},
      {"traction_two_rows",
       "{type: traction, surface: y_max, traction: [0, -1.0e4], "
       "box_min: [0.2, 0.59997], box_max: [0.8, 0.6]}",
       2, "holds particles one behind the other"},
      {"traction_top_row",
       "{type: traction, surface: y_max, traction: [0, -1.0e4], "
       "box_min: [0.2, 0.59999], box_max: [0.8, 0.6]}",
       0, "# 1536000000 particles"},
      {"traction_whole",
       "{type: traction, surface: y_max, traction: [0, -1.0e4], "
       "box_min: [0.2, 0.2], box_max: [0.8, 0.6]}",
       0, "# not checked here: conditions[1] ("},
      {"velocity_everywhere", "{type: velocity, box_min: [0, 0], box_max: [1, 1], velocity_x: 0}",
       0, "selects 25010001 nodes, too many to check here"},
      {"plane_below", "{type: shear_plane, plane_y: 0.1, x_min: 0.2, x_max: 0.8}", 2,
       "must have soil above and below it"},
      {"plane_through", "{type: shear_plane, plane_y: 0.4, x_min: 0.2, x_max: 0.8}", 0,
       "# 1536000000 particles"},
      {"contradiction", "{type: velocity, face: y_min, velocity_y: 0.1}", 2,
       "prescribe velocity_y of the node at (0, 0) m differently"},
  };
  for (const auto& c : cases) {
    const std::string file = dir + "/" + c.name + ".yaml";
    std::ofstream(file) << replace(big, "time:", std::string("  - ") + c.condition + "\ntime:");
    const auto check = test::run_app("check " + file, limited);
    EXPECT_EQ(check.exit_code, c.exit_code) << c.name << ": " << check.output;
    EXPECT_NE(check.output.find(c.message), std::string::npos) << c.name << ": " << check.output;
    if (c.exit_code == 2) {  // at the condition's line (the second in the list)
      EXPECT_NE(check.output.find(c.name + std::string(".yaml:9:")), std::string::npos)
          << c.name << ": " << check.output;
    } else if (std::string(c.message).find("check") == std::string::npos) {  // nothing left
      EXPECT_EQ(check.output.find("# not checked here:"), std::string::npos)
          << c.name << ": " << check.output;
    }
  }
}

// The layout the scenario reader gives conditions to check themselves against, with no particle
// made (box bodies answered from index ranges, others by walking the queried box), is the
// particles the run then makes: the count in a box, the walk over it and the bounds, exactly;
// the sums of positions and half-widths to rounding. A circle and a polygon on a graded grid
// with a box of another particle density (2-D), and a sphere beside a box (3-D); boxes that cut
// the bodies, hold all, hold none, and hold one particle row.
TEST(Scenario, TheBodiesLayoutIsTheParticlesMade) {
  const std::string plugin = test::binary_path("tests/plugins/layout_probe");
  const std::string probe = "  - {type: layout_probe, box_min: ";
  const std::string two_d =
      "tsuchi: 1\nplugin_path: [" + plugin +
      "]\n"
      "grid:\n  origin: [0, 0]\n  extent: [1, 1]\n  cell_size: 0.05\n"
      "  refine: [{axis: y, from: 0.3, to: 0.55, cell_size: 0.0125}]\n"
      "shape_function: {type: gimp}\n"
      "materials:\n"
      "  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, "
      "poisson_ratio: 0.3}\n"
      "bodies:\n"
      "  - {material: soil, circle: {centre: [0.3, 0.4], radius: 0.17}}\n"
      "  - {material: soil, polygon: {vertices: [[0.55, 0.1], [0.95, 0.12], [0.7, 0.6]]}}\n"
      "  - {material: soil, particles_per_cell: 3, box: {min: [0.05, 0.7], max: [0.9, 0.85]}}\n"
      "conditions:\n" +
      probe + "[0.2, 0.35], box_max: [0.8, 0.5]}\n" + probe + "[0, 0], box_max: [1, 1]}\n" + probe +
      "[0.0, 0.9], box_max: [1, 1]}\n" + probe + "[0.1, 0.72], box_max: [0.6, 0.73]}\n" + probe +
      "[0.4, 0.0], box_max: [0.9, 0.8]}\n" + "time: {duration: 1.0e-4}\n";
  const std::string three_d =
      "tsuchi: 1\nplugin_path: [" + plugin +
      "]\ndimension: 3\n"
      "grid: {origin: [0, 0, 0], extent: [0.6, 0.6, 0.4], cell_size: 0.05}\n"
      "materials:\n"
      "  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, "
      "poisson_ratio: 0.3}\n"
      "bodies:\n"
      "  - {material: soil, sphere: {centre: [0.3, 0.3, 0.2], radius: 0.15}}\n"
      "  - {material: soil, box: {min: [0.0, 0.0, 0.0], max: [0.6, 0.1, 0.4]}}\n"
      "conditions:\n" +
      probe + "[0.1, 0.05, 0.1], box_max: [0.35, 0.3, 0.25]}\n" + probe +
      "[0, 0, 0], box_max: [0.6, 0.6, 0.4]}\n" + probe +
      "[0.5, 0.5, 0], box_max: [0.6, 0.6, 0.4]}\n" + "time: {duration: 1.0e-4}\n";
  for (const std::string& text : {two_d, three_d}) {
    Registry registry;
    const auto sim = load_scenario_text(text, "layout.yaml", registry);
    const int dim = sim->dimension();
    auto compare = [&](const auto& solver) {
      ASSERT_FALSE(solver.conditions.empty());
      const int n = 2 + 4 * dim;
      for (const auto& c : solver.conditions) {
        const double* v = c->reactions();
        const double* w = v + n;
        EXPECT_EQ(v[0], w[0]) << c.name << ": count";
        EXPECT_EQ(v[1], w[1]) << c.name << ": walked";
        EXPECT_EQ(v[0], v[1]) << c.name << ": the count is the walk's";
        for (int k = 2; k < 2 + 2 * dim; ++k)
          EXPECT_NEAR(v[k], w[k], 1e-12 * (1.0 + w[1])) << c.name << ": sum " << k;
        for (int k = 2 + 2 * dim; k < n; ++k) EXPECT_EQ(v[k], w[k]) << c.name << ": bounds";
      }
      EXPECT_EQ(solver.conditions[1]->reactions()[0], static_cast<double>(solver.particles.count));
      EXPECT_GT(solver.conditions[0]->reactions()[0], 0.0);
    };
    if (dim == 2) {
      auto& solver = test::as<2>(*sim).solver;
      solver.initialize();
      compare(solver);
      EXPECT_EQ(solver.conditions[2]->reactions()[0], 0.0);  // above every body
      // the row at y = 0.725 m: x = 0.05 + (i + 1/2) h/3 in [0.1, 0.6] for i = 3 ... 32
      EXPECT_EQ(solver.conditions[3]->reactions()[0], 30.0);
    } else {
      auto& solver = test::as<3>(*sim).solver;
      solver.initialize();
      compare(solver);
    }
  }
}

// Review of issue 17's change: particle counts above 2^31 - 1 (the solver's 32-bit particle
// ids) were refused only by initialize(), after the model was built. Two bodies of 1.2e9
// particles each are now refused from their counts, by check too, in a fraction of a second.
TEST(Scenario, MoreParticlesThanIdsAreRefusedFromTheCounts) {
  const std::string text =
      "tsuchi: 1\n"
      "grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.0001}\n"
      "materials:\n"
      "  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, "
      "poisson_ratio: 0.3}\n"
      "bodies:\n"
      "  - {material: soil, particles_per_cell: 4, box: {min: [0, 0], max: [1, 0.75]}}\n"
      "  - {material: soil, particles_per_cell: 4, box: {min: [0, 0.25], max: [1, 1]}}\n"
      "time: {duration: 1.0e-6}\n";
  for (const bool build : {false, true}) {
    LoadOptions options;
    options.build = build;
    options.max_memory = 1e15;  // not the memory: the count
    Registry registry;
    try {
      load_scenario_text(text, "case.yaml", registry, options);
      FAIL() << "no error";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("case.yaml:2:"), std::string::npos) << m;
      EXPECT_NE(m.find("2400000000 particles; at most 2147483647"), std::string::npos) << m;
    }
  }
}

// Issue 17: integers beyond an int were cut to their low 32 bits before their range check
// (state_variables: 4294967297 became 1, an element test's steps: 4294967346 ran 50 steps).
TEST(Scenario, IntegersBeyondAnIntAreRefusedNotTruncated) {
  const std::string umat = replace(
      kGood, "law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3",
      "law: umat, density: 1800, library: no_such_umat.so, state_variables: 4294967297");
  const std::string e = error_of(umat);
  EXPECT_NE(e.find("state_variables"), std::string::npos) << e;
  EXPECT_NE(e.find("is 4294967297, out of range"), std::string::npos) << e;
  EXPECT_NE(error_of(replace(kGood, "tsuchi: 1", "tsuchi: 4294967297")).find("out of range"),
            std::string::npos);

  const std::string dir = test::temporary_directory("element_test_steps");
  const std::string file = dir + "/steps.yaml";
  std::ofstream(file)
      << "tsuchi: 1\n"
         "material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: "
         "0.3}\n"
         "tests:\n"
         "  - {name: a, path: oedometer, vertical_strain: 0.01, steps: 4294967346}\n";
  Registry registry;
  try {
    run_element_test_file(file, dir + "/out", registry);
    FAIL() << "no error";
  } catch (const InputError& x) {
    const std::string m = x.what();
    EXPECT_NE(m.find("steps.yaml:4:"), std::string::npos) << m;
    EXPECT_NE(m.find("is 4294967346, out of range"), std::string::npos) << m;
  }
}

TEST(Scenario, MisspeltParameterAndMissingParameter) {
  std::string e = error_of(replace(kGood, "youngs_modulus", "young_modulus"));
  EXPECT_NE(e.find("has no parameter 'young_modulus'; did you mean 'youngs_modulus'?"),
            std::string::npos)
      << e;
  e = error_of(replace(kGood, ", poisson_ratio: 0.3", ""));
  EXPECT_NE(e.find("needs parameter 'poisson_ratio'"), std::string::npos) << e;
}

TEST(Scenario, UnknownPluginNameListsRegisteredAndNearest) {
  const std::string e = error_of(replace(kGood, "law: linear_elastic", "law: linear_elastc"));
  EXPECT_NE(e.find("case.yaml:4:23"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown constitutive law 'linear_elastc'; did you mean 'linear_elastic'?"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("Registered constitutive laws: drucker_prager, linear_elastic, "
                   "modified_cam_clay, mohr_coulomb"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("Plugin directories searched:"), std::string::npos) << e;
}

TEST(Scenario, OtherMistakes) {
  EXPECT_NE(error_of(replace(kGood, "tsuchi: 1", "tsuchi: 2")).find("scenario version 1"),
            std::string::npos);
  EXPECT_NE(
      error_of(replace(kGood, "extent: [1, 1]", "extent: [1.05, 1]")).find("whole number of cells"),
      std::string::npos);
  EXPECT_NE(
      error_of(replace(kGood, "material: soil", "material: sand")).find("no material named 'sand'"),
      std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "face: y_min", "face: y_mid")).find("one of: x_min"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "face: y_min, ", "")).find("either face"), std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "box: {min: [0.2, 0.2], max: [0.8, 0.6]}",
                             "box: {min: [2, 2], max: [3, 3]}"))
                .find("reaches beyond the grid in x"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "box: {min: [0.2, 0.2], max: [0.8, 0.6]}",
                             "box: {min: [0.21, 0.21], max: [0.22, 0.22]}"))
                .find("has no particles"),
            std::string::npos);
  EXPECT_NE(error_of("tsuchi: 1\ngrid: [1, 2\n").find("case.yaml:"), std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "time: {duration: 0.01}",
                             "time: {duration: 0.01, dt: 1e-4, courant: 0.2}"))
                .find("not both"),
            std::string::npos);
}

TEST(Scenario, MalformedValuesAreRefusedWithALocation) {
  std::string e =
      error_of(replace(kGood, "time: {duration: 0.01}", "time: {duration: 0.01, duration: 5}"));
  EXPECT_NE(e.find("case.yaml:9:24"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'duration' is given twice"), std::string::npos) << e;
  e = error_of(replace(kGood, "time: {duration: 0.01}", "time: {duration: .inf}"));
  EXPECT_NE(e.find("expected a finite real number, got '.inf'"), std::string::npos) << e;
  e = error_of(replace(kGood, "cell_size: 0.1", "cell_size: nan"));
  EXPECT_NE(e.find("expected a finite real number"), std::string::npos) << e;
  e = error_of(replace(kGood, "box: {min: [0.2, 0.2], max: [0.8, 0.6]}",
                       "box: {min: [0.2, 0.2], max: [0.8, 0.6]}, velocity: [\"1e999 * x\", 0]"));
  EXPECT_NE(e.find("case.yaml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  e = error_of(std::string(kGood) + "dimension: 4294967298\n");  // not 2 after truncation
  EXPECT_NE(e.find("case.yaml:10:12"), std::string::npos) << e;
  EXPECT_NE(e.find("is 4294967298, out of range"), std::string::npos) << e;
  e = error_of(std::string(kGood) + "dimension: 4\n");
  EXPECT_NE(e.find("must be 2 (plane strain) or 3"), std::string::npos) << e;
  e = error_of(replace(kGood, "cell_size: 0.1", "cell_size: 1e-12"));
  EXPECT_NE(e.find("more than 2e9"), std::string::npos) << e;
}

TEST(Scenario, EmptyNodeSetIsFoundWhenChecking) {
  const std::string e =
      error_of(replace(kGood, "face: y_min, ", "box_min: [5, 5], box_max: [6, 6], "));
  EXPECT_NE(e.find("case.yaml:8:5: conditions[0]:"), std::string::npos) << e;
  EXPECT_NE(e.find("selects no grid node"), std::string::npos) << e;
}

// Stages: the shear box's consolidation ends by its energy criterion (kinetic energy below
// 1e-4 of the strain energy, not before min_duration), well before its 0.3 s; a stage's
// conditions act only in it, on a clock that starts with it: the driven floor has moved
// 0.2 m/s x (stage time - 0.005 s) at the end, and the damping force is zero while shearing.
TEST(Scenario, StagesEndByTheirCriterionAndRunTheirConditionsOnTheirClock) {
  YAML::Node s = test::read_yaml("share/scenarios/examples/shear_box.yaml");
  s["stages"][1]["duration"] = 0.05;
  Registry registry;
  auto sim = test::load(s, "examples/shear_box.yaml", registry);
  auto& solver = test::as<2>(*sim).solver;
  double stage_change = -1.0, ratio_at_change = -1.0, worst_damping = 0.0;
  int last_stage = 0;
  test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
    std::size_t damping = 0, floor = 0;
    for (std::size_t c = 0; c < sv.conditions.size(); ++c) {
      if (sv.conditions[c].name == "damping") damping = c;
      if (sv.conditions[c].name == "lower_floor") floor = c;
    }
    (void)floor;
    if (sv.stage() == 0) {
      const auto q = global_quantities(sv.particles);
      ratio_at_change = q.kinetic_energy / q.internal_energy;  // the last step of stage 0
      stage_change = sv.time;
    }
    if (sv.stage() == 1 && sv.condition_active(damping)) worst_damping = 1.0;  // must not happen
    last_stage = sv.stage();
  });
  std::size_t floor = 0;
  for (std::size_t c = 0; c < solver.conditions.size(); ++c)
    if (solver.conditions[c].name == "lower_floor") floor = c;
  const double travel = solver.conditions[floor]->reactions()[4];
  std::printf(
      "consolidation settled at t = %.5f s (E_kin / E_strain = %.2e); shearing to t = "
      "%.5f s; floor moved %.6f m\n",
      stage_change, ratio_at_change, solver.time, travel);
  EXPECT_EQ(last_stage, 1);
  EXPECT_GE(stage_change, 0.06);
  EXPECT_LT(stage_change, 0.3);
  EXPECT_LT(ratio_at_change, 1e-4);
  EXPECT_NEAR(solver.time, stage_change + 0.05, 1e-12);
  EXPECT_NEAR(travel, 0.2 * (0.05 - 0.005), 1e-9);  // the table starts with the stage
  EXPECT_EQ(worst_damping, 0.0);
}

TEST(Scenario, StageErrorsNameTheirPlace) {
  YAML::Node s = test::read_yaml("share/scenarios/examples/shear_box.yaml");
  s["time"]["duration"] = 1.0;
  Registry registry;
  try {
    test::load(s, "examples/shear_box.yaml", registry);
    FAIL() << "time.duration with stages was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("each stage has its own duration"), std::string::npos)
        << e.what();
  }
  YAML::Node t = test::read_yaml("share/scenarios/examples/shear_box.yaml");
  t["stages"][1]["name"] = "consolidation";
  try {
    test::load(t, "examples/shear_box.yaml", registry);
    FAIL() << "a repeated stage name was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("used twice"), std::string::npos) << e.what();
  }
  YAML::Node u = test::read_yaml("share/scenarios/examples/shear_box.yaml");
  u["stages"][0]["energy_ratoi"] = 1e-3;
  try {
    test::load(u, "examples/shear_box.yaml", registry);
    FAIL() << "a misspelt stage key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("energy_ratio"), std::string::npos) << e.what();
  }
}

// A geostatic initial stress (bodies[].initial_stress) puts the elastic column in
// equilibrium with gravity applied at once: sigma_yy = -rho g (H - y), and the column stays
// at rest (with no initial stress the same column, loaded at once, swings to twice its
// static deflection). Without k0 the law gives K0: nu / (1 - nu) for linear_elastic (0 for
// the column's nu = 0, which keeps the lateral stress zero), 1 - sin(phi) for Drucker-Prager;
// a given k0 sets sigma_xx = sigma_zz = k0 sigma_yy.
TEST(Scenario, GeostaticInitialStress) {
  const double rho = 1000, g = 9.81, H = 1.0;
  auto run = [&](bool geostatic, double& worst, double& kinetic) {
    YAML::Node s = test::read_yaml("share/scenarios/verification/elastic_column.yaml");
    s["conditions"][3]["amplitude"]["half_cosine_ramp"] = 0.0;       // gravity at once
    s["time"]["duration"] = 0.1;                                     // 2.5 periods
    if (geostatic) s["bodies"][0]["initial_stress"]["surface"] = H;  // K0 from the law
    Registry registry;
    auto sim = test::load(s, "verification/elastic_column.yaml", registry);
    auto& solver = test::as<2>(*sim).solver;
    if (geostatic) {  // at t = 0, as asked
      const auto& P = solver.particles;
      for (Index q = 0; q < P.count; ++q) {
        const double y = P.position[2 * q + 1];
        EXPECT_DOUBLE_EQ(P.stress[q * kVoigt + YY], -rho * g * (H - y));
        EXPECT_EQ(P.stress[q * kVoigt + XX], 0.0);  // nu / (1 - nu) = 0
      }
    }
    kinetic = 0.0;
    test::as<2>(*sim).run(test::quiet_run(), [&](const Solver<2>& sv) {
      kinetic = std::max(kinetic, global_quantities(sv.particles).kinetic_energy);
    });
    worst = 0.0;
    const auto& P = solver.particles;
    for (Index q = 0; q < P.count; ++q)
      worst = std::max(worst, std::fabs(P.stress[q * kVoigt + YY] +
                                        rho * g * (H - P.reference_position[2 * q + 1])));
  };
  double worst_geo, kinetic_geo, worst_plain, kinetic_plain;
  run(true, worst_geo, kinetic_geo);
  run(false, worst_plain, kinetic_plain);
  std::printf(
      "gravity at once: with the geostatic stress max |sigma_yy error| %.3e of rho g H, "
      "peak kinetic energy %.3e J/m; without %.3e, %.3e J/m\n",
      worst_geo / (rho * g * H), kinetic_geo, worst_plain / (rho * g * H), kinetic_plain);
  EXPECT_LE(worst_geo, 0.03 * rho * g * H);
  EXPECT_LT(kinetic_geo, 1e-3 * kinetic_plain);

  // The law's K0 where the scenario gives none, and the scenario's where it does.
  const double jaky = 1 - std::sin(33 * 3.14159265358979323846 / 180);
  for (const double given : {-1.0, 0.45}) {
    YAML::Node s = test::read_yaml("share/scenarios/examples/sand_column_collapse.yaml");
    s["bodies"][0]["initial_stress"]["surface"] = 0.2;
    if (given >= 0) s["bodies"][0]["initial_stress"]["k0"] = given;
    Registry registry;
    auto sim = test::load(s, "examples/sand_column_collapse.yaml", registry);
    const auto& P = test::as<2>(*sim).solver.particles;
    EXPECT_DOUBLE_EQ(P.stress[XX], (given >= 0 ? given : jaky) * P.stress[YY]);
    EXPECT_NE(sim->resolved_yaml.find("k0:"), std::string::npos);
  }
  YAML::Node s = test::read_yaml("share/scenarios/verification/elastic_column.yaml");
  s["materials"][0]["poisson_ratio"] = 0.25;
  s["bodies"][0]["initial_stress"]["surface"] = H;
  Registry registry;
  auto sim = test::load(s, "verification/elastic_column.yaml", registry);
  const auto& P = test::as<2>(*sim).solver.particles;
  EXPECT_DOUBLE_EQ(P.stress[XX], 0.25 / 0.75 * P.stress[YY]);  // nu / (1 - nu)
}

}  // namespace

// The resolved scenario writes every real as the shortest text that reads back as the same
// double (issue 20: `check` printed 0.20000000000000001), and it reads back to itself.
TEST(Scenario, TheResolvedScenarioWritesShortestRealsThatReadBackExactly) {
  const std::string text = std::string("tsuchi: 1\ntitle: '0.30000000000000004'\ndimension: 2\n") +
                           "grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}\n"
                           "shape_function: linear\n" +
                           test::kBlockOnFloor;
  const std::string with_ratio = test::replace(
      text, "time: {duration: 0.01}", "time: {duration: 0.2, courant: 0.30000000000000004}");
  Registry registry;
  const auto sim = load_scenario_text(with_ratio, "case.yaml", registry, {.build = false});
  const std::string& r = sim->resolved_yaml;
  EXPECT_NE(r.find("duration: 0.2\n"), std::string::npos) << r;
  EXPECT_NE(r.find("courant: 0.30000000000000004\n"), std::string::npos) << r;  // 0.1 + 0.2
  EXPECT_EQ(sim->title, "0.30000000000000004");  // a string, as given
  EXPECT_EQ(r.find("0000000001"), std::string::npos) << r;
  Registry again;
  const auto reread = load_scenario_text(r, "case.yaml", again, {.build = false});
  EXPECT_EQ(reread->resolved_yaml, r);
  EXPECT_EQ(reread->time.courant, 0.1 + 0.2);
  EXPECT_EQ(reread->title, "0.30000000000000004");
}
