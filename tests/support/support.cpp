#include "support.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace tsuchi::test {

namespace fs = std::filesystem;

std::string source_path(const std::string& relative) {
  return (fs::path(TSUCHI_SOURCE_DIR) / relative).string();
}
std::string binary_path(const std::string& relative) {
  return (fs::path(TSUCHI_BINARY_DIR) / relative).string();
}
std::string temporary_directory(const std::string& name) {
  const fs::path dir = fs::path(TSUCHI_BINARY_DIR) / "test-output" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string error_of(const std::string& text) {
  Registry registry;
  try {
    load_scenario_text(text, "case.yaml", registry);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

RunOptions quiet_run(const std::string& directory) {
  RunOptions options;
  options.progress = false;
  options.write_output = !directory.empty();
  options.output_directory = directory;
  return options;
}

YAML::Node read_yaml(const std::string& relative) {
  return YAML::LoadFile(source_path(relative));
}

std::unique_ptr<Simulation> load(const YAML::Node& scenario, const std::string& name,
                                 Registry& registry) {
  YAML::Emitter out;
  out << scenario;
  return load_scenario_text(out.c_str(), source_path("share/scenarios/" + name), registry);
}

AppResult run_app(const std::string& arguments, const std::string& program) {
  const std::string exe = program.empty() ? binary_path("bin/tsuchi") : program;
  const std::string command = exe + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  AppResult result;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace tsuchi::test
