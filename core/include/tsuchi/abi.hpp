#pragma once
// The plugin ABI: a plugin is a shared library with one extern "C" entry point,
// `tsuchi_plugin_entry`, returning a plain-C descriptor. The loader reads the ABI version and
// the build mode from it before it calls anything else, and refuses a mismatch.
#include <cstdint>

// Bump whenever an interface in core/include/tsuchi changes in a way that breaks plugins.
#define TSUCHI_ABI_VERSION 1u

#ifndef TSUCHI_PLUGIN_ABI_VERSION  // overridable only to build the ABI-mismatch test plugin
#define TSUCHI_PLUGIN_ABI_VERSION TSUCHI_ABI_VERSION
#endif

#ifdef NDEBUG
#define TSUCHI_BUILD_MODE "release"
#else
#define TSUCHI_BUILD_MODE "debug"
#endif

extern "C" {
struct tsuchi_plugin_descriptor {
  std::uint32_t abi_version;                // TSUCHI_ABI_VERSION the plugin was built against
  const char* build_mode;                   // "release" or "debug"
  const char* name;                         // the plugin library's name, for messages
  void (*register_plugin)(void* registry);  // called with a tsuchi::Registry*
};
}

namespace tsuchi {
class Registry;
}

// Defines the entry point; the body that follows registers the plugin's implementations:
//   TSUCHI_PLUGIN("linear_elastic", registry) { registry.add_law<LinearElastic>(...); }
#define TSUCHI_PLUGIN(plugin_name, registry_var)                                                   \
  static void tsuchi_register_plugin_impl(::tsuchi::Registry& registry_var);                       \
  static void tsuchi_register_plugin_c(void* r) {                                                  \
    tsuchi_register_plugin_impl(*static_cast<::tsuchi::Registry*>(r));                             \
  }                                                                                                \
  extern "C" __attribute__((visibility("default"))) const tsuchi_plugin_descriptor*                \
  tsuchi_plugin_entry() {                                                                          \
    static const tsuchi_plugin_descriptor descriptor{TSUCHI_PLUGIN_ABI_VERSION, TSUCHI_BUILD_MODE, \
                                                     plugin_name, &tsuchi_register_plugin_c};      \
    return &descriptor;                                                                            \
  }                                                                                                \
  static void tsuchi_register_plugin_impl(::tsuchi::Registry& registry_var)
