// A plugin whose library writes a file the moment it is loaded (a static constructor runs
// before anything is registered or checked): `tsuchi check` must never load it, `tsuchi run`
// does (issue 17). The file is $TSUCHI_TEST_LOAD_MARKER.
#include <cstdio>
#include <cstdlib>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

namespace {

struct MarkOnLoad {
  MarkOnLoad() {
    const char* file = std::getenv("TSUCHI_TEST_LOAD_MARKER");
    if (!file) return;
    if (std::FILE* f = std::fopen(file, "w")) {
      std::fputs("loaded\n", f);
      std::fclose(f);
    }
  }
} mark_on_load;

}  // namespace

TSUCHI_PLUGIN("test_load_marker", registry) {
  (void)registry;
}
