// The bad-input corpus (tests/bad_input/, issue 17): broken, careless and hostile inputs, each
// a file whose leading comments say what it is and what must happen:
//
//   # bad input: what the user did
//   # command: check | run | element-test      (default: check)
//   # exit: 2                                  (2 bad input, 3 the run failed, 0 accepted)
//   # message: {file}:3:7: grid.cell_size      (a fragment the output must hold; {file} is the
//   # message: must be positive                 case's path; every message line must appear)
//
// Every case runs the built `tsuchi` on the file and must end with its exit code, print its
// fragments, and fail cleanly: one "tsuchi: error:" (exit 2) or "tsuchi: run failed:" (exit 3)
// line first, and no crash, abort or uncaught exception.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support.hpp"

namespace {

namespace fs = std::filesystem;

struct Case {
  std::string path;
  std::string command = "check";
  int exit_code = -1;
  std::vector<std::string> messages;
};

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at))
    text.replace(at, from.size(), to), at += to.size();
  return text;
}

Case read_case(const fs::path& path) {
  Case c;
  c.path = path.string();
  std::ifstream in(path);
  std::string line;
  auto value = [&](const std::string& key, std::string& out) {
    const std::string prefix = "# " + key + ":";
    if (line.rfind(prefix, 0) != 0) return false;
    out = line.substr(prefix.size());
    out.erase(0, out.find_first_not_of(' '));
    return true;
  };
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
    std::string v;
    if (value("command", v)) c.command = v;
    if (value("exit", v)) c.exit_code = std::stoi(v);
    if (value("message", v)) c.messages.push_back(replace_all(v, "{file}", c.path));
  }
  return c;
}

std::vector<std::string> case_files() {
  std::vector<std::string> files;
  for (const auto& e :
       fs::recursive_directory_iterator(tsuchi::test::source_path("tests/bad_input")))
    if (e.is_regular_file() && e.path().extension() == ".yaml" &&
        e.path().parent_path().filename() != "data" &&
        e.path().parent_path().filename() != "pending")
      files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

class BadInput : public testing::TestWithParam<std::string> {};

TEST_P(BadInput, EndsInItsExpectedMessage) {
  const Case c = read_case(GetParam());
  ASSERT_GE(c.exit_code, 0) << c.path << ": no '# exit:' line";
  ASSERT_TRUE(c.exit_code == 0 || !c.messages.empty()) << c.path << ": no '# message:' line";
  const std::string out =
      tsuchi::test::temporary_directory("bad_input/" + fs::path(c.path).stem().string());
  std::string arguments = c.command + " '" + c.path + "'";
  if (c.command.rfind("run", 0) == 0) arguments += " --quiet --out '" + out + "/out'";
  if (c.command.rfind("element-test", 0) == 0) arguments += " --no-plot --out '" + out + "/out'";
  const auto r = tsuchi::test::run_app(
      arguments, "cd '" + out + "' && " + tsuchi::test::binary_path("bin/tsuchi"));
  EXPECT_EQ(r.exit_code, c.exit_code) << c.path << "\n" << r.output;
  for (const std::string& m : c.messages)
    EXPECT_NE(r.output.find(m), std::string::npos) << c.path << ": no '" << m << "' in\n"
                                                   << r.output;
  if (c.exit_code == 2) {
    EXPECT_EQ(r.output.rfind("tsuchi: error: ", 0), 0u) << r.output;
  } else if (c.exit_code == 3) {
    EXPECT_EQ(r.output.rfind("tsuchi: run failed: ", 0), 0u) << r.output;
  }
  for (const char* crash : {"terminate called", "Segmentation", "Aborted", "core dumped",
                            "AddressSanitizer", "runtime error:"})
    EXPECT_EQ(r.output.find(crash), std::string::npos) << c.path << "\n" << r.output;
}

std::string case_name(const testing::TestParamInfo<std::string>& info) {
  std::string name = fs::path(info.param).stem().string();
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, testing::ValuesIn(case_files()), case_name);

}  // namespace
