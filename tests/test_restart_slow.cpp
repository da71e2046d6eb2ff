// Restart on every verification case shipped (docs/validation.md): each run stopped after 37 %
// of its steps and after 71 %, and continued from its checkpoints, ends with the same CSV bytes
// and field datasets as the run that never stopped. The footing's grid-convergence study (about
// 8 min) is left out; its coarser grids are the other footing files.
#include <filesystem>

#include "restart_checks.hpp"

using namespace tsuchi;

class RestartEveryCase : public ::testing::TestWithParam<const char*> {};

TEST_P(RestartEveryCase, ContinuesBitForBit) {
  const std::string file = std::string("verification/") + GetParam() + ".yaml";
  test::expect_seamless_at(
      test::read_yaml("share/scenarios/" + file), file,
      [](Index steps) {
        return std::vector<Index>{steps * 37 / 100 + 1, steps * 71 / 100 + 1};
      },
      std::string("every/") + GetParam());
}

INSTANTIATE_TEST_SUITE_P(Verification, RestartEveryCase,
                         ::testing::Values("block_on_incline", "block_on_incline_across",
                                           "colliding_disks", "elastic_column",
                                           "rigid_disk_rolling", "rigid_plate_drag",
                                           "rigid_plate_drag_dp", "sliding_block", "strip_footing",
                                           "pile_pullout", "strip_footing_rigid", "vibrating_bar",
                                           "wall_compression"));

// Every verification file is in the list above (or is the study left out).
TEST(RestartEveryCase, CoversEveryVerificationFile) {
  std::size_t files = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(test::source_path("share/scenarios/verification")))
    files += e.path().extension() == ".yaml";
  EXPECT_EQ(files, 14u) << "a verification case was added: list it in test_restart_slow.cpp";
}
