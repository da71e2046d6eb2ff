// libFuzzer target (issue 17): scenario text in, `tsuchi check`'s validation out. The plugin
// registry is loaded once; nothing a scenario names is loaded (--no-scenario-plugins), no
// model is built and a condition copies at most 16 MB of particles to check itself. Every input
// must end in a parsed scenario or an InputError: any other exception, a crash, a sanitizer report,
// a leak, a timeout or more memory than -rss_limit_mb / -malloc_limit_mb allow is a finding. See
// docs/user-guide.md, "Fuzzing".
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tsuchi/error.hpp"
#include "tsuchi/registry.hpp"
#include "tsuchi/scenario.hpp"

namespace {

tsuchi::Registry& installed_plugins() {
  static tsuchi::Registry* registry = [] {
    auto* r = new tsuchi::Registry();  // lives to the end (plugins are never unloaded)
    r->load_directories(tsuchi::Registry::default_search_path());
    return r;
  }();
  return *registry;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tsuchi::LoadOptions options;
  options.scenario_plugins = false;
  options.build = false;
  options.check_memory = 16e6;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // A copy of the registry each time: loading a scenario adds nothing to it today, and a
    // later change that did would make inputs depend on each other.
    tsuchi::Registry registry = installed_plugins();
    tsuchi::load_scenario_text(text, "fuzz.yaml", registry, options);
  } catch (const tsuchi::InputError&) {
    // the expected answer to a bad file
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_scenario: not an InputError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
