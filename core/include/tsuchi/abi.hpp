#pragma once
// The plugin ABI: a plugin is a shared library with one extern "C" entry point,
// `tsuchi_plugin_entry`, returning a plain-C descriptor. The loader reads the ABI version and
// the build mode (and a layout fingerprint) from it before it calls anything else, and
// refuses a mismatch.
#include <cstdint>
#include <string>

#include "tsuchi/condition.hpp"
#include "tsuchi/law.hpp"
#include "tsuchi/schema.hpp"
#include "tsuchi/shape.hpp"

// Bump whenever an interface in core/include/tsuchi changes in a way that breaks plugins.
#define TSUCHI_ABI_VERSION 20u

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
  std::uint64_t layout;                     // tsuchi::layout_fingerprint() of the plugin
};
}

namespace tsuchi {
class Registry;

// A fingerprint of what crosses the plugin boundary as compiled: the sizes of the interface
// structures and of the standard-library types in them, the libstdc++ string ABI and the
// compiler's major version. A plugin built with an incompatible compiler or library differs.
constexpr std::uint64_t layout_fingerprint() {
  const std::uint64_t parts[] = {
      sizeof(MaterialPointBatch),
      sizeof(ShapeBatch<2>),
      sizeof(ShapeBatch<3>),
      sizeof(StencilTable<2>),
      sizeof(Particles<2>),
      sizeof(Particles<3>),
      sizeof(Grid<2>),
      sizeof(Grid<3>),
      sizeof(LoadView<2>),
      sizeof(ConstraintRows<2>::Contact),
      sizeof(ConstraintRows<3>::Contact),
      sizeof(StepView<2>),
      sizeof(ParameterSet),
      sizeof(Schema),
      sizeof(std::string),
#ifdef _GLIBCXX_USE_CXX11_ABI
      _GLIBCXX_USE_CXX11_ABI + 1,
#endif
#ifdef __GNUC__
      __GNUC__,
#endif
  };
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the parts
  for (std::uint64_t p : parts) h = (h ^ p) * 1099511628211ull;
  return h;
}
}  // namespace tsuchi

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
                                                     plugin_name, &tsuchi_register_plugin_c,       \
                                                     ::tsuchi::layout_fingerprint()};              \
    return &descriptor;                                                                            \
  }                                                                                                \
  static void tsuchi_register_plugin_impl(::tsuchi::Registry& registry_var)
