// compare_outputs A B: exit 0 when output folders A and B hold the same results (CSV and XDMF
// bytes, every field dataset bit for bit), else 1 with what differs (tests/test_restart_kill.sh).
#include <cstdio>

#include "output_compare.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: compare_outputs A B\n");
    return 2;
  }
  const auto differences = tsuchi::test::output_differences(argv[1], argv[2]);
  for (const auto& d : differences) std::printf("%s\n", d.c_str());
  if (differences.empty()) std::printf("the same: %s and %s\n", argv[1], argv[2]);
  return differences.empty() ? 0 : 1;
}
