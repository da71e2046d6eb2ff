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

// Whether this build runs under AddressSanitizer (TSUCHI_SANITIZE): it reserves terabytes of
// address space, so tests that limit it (ulimit -v) or measure memory skip themselves.
constexpr bool address_sanitizer() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

// Load a scenario file from share/scenarios, after `edit` changed its YAML (may be null).
YAML::Node read_yaml(const std::string& relative);
std::unique_ptr<Simulation> load(const YAML::Node& scenario, const std::string& name,
                                 Registry& registry);

// The rest of a small 2-D scenario after its grid: an elastic block on a floor, 0.01 s.
inline constexpr const char* kBlockOnFloor = R"(materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
conditions:
  - {type: velocity, face: y_min, velocity_y: 0}
time: {duration: 0.01}
)";

// tests/scenarios/leaving_the_grid.yaml: a body thrown out of the grid (removed as it leaves,
// a traction on it) and one that stays (Drucker-Prager, with state variables), 0.1 s.
inline YAML::Node body_leaving_the_grid() {
  return read_yaml("tests/scenarios/leaving_the_grid.yaml");
}

// The message of the InputError that loading scenario `text` (as "case.yaml") raises, or
// "(no error)".
std::string error_of(const std::string& text);
// `text` with the first `from` replaced by `to` (a test failure where there is none).
std::string replace(std::string text, const std::string& from, const std::string& to);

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
