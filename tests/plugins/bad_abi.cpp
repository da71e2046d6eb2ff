// A plugin built with TSUCHI_PLUGIN_ABI_VERSION=999: the loader must refuse it before it
// registers anything.
#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

TSUCHI_PLUGIN("test_bad_abi", registry) {
  (void)registry;
}
