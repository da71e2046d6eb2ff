#pragma once
// Helpers shared by the tests: paths, scenario files with overrides, and running the app.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>

#include "tsuchi/registry.hpp"
#include "tsuchi/scenario.hpp"

namespace tsuchi::test {

std::string source_path(const std::string& relative);      // under the source tree
std::string binary_path(const std::string& relative);      // under the build tree
std::string temporary_directory(const std::string& name);  // fresh, under the build tree

// Load a scenario file from share/scenarios, after `edit` changed its YAML (may be null).
YAML::Node read_yaml(const std::string& relative);
std::unique_ptr<Simulation> load(const YAML::Node& scenario, const std::string& name,
                                 Registry& registry);

// Run options for tests: no progress line; output into `directory`, or none when empty.
RunOptions quiet_run(const std::string& directory = "");

template <int Dim>
SimulationOf<Dim>& as(Simulation& sim) {
  return dynamic_cast<SimulationOf<Dim>&>(sim);
}

struct AppResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};
// Run the built `tsuchi` (or `program`) with arguments through the shell.
AppResult run_app(const std::string& arguments, const std::string& program = "");

}  // namespace tsuchi::test
