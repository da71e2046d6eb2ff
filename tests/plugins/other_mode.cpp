// A plugin built in the other build mode than Tsuchi: the loader must refuse it.
#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

TSUCHI_PLUGIN("test_other_mode", registry) {
  (void)registry;
}
