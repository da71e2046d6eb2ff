#pragma once
// The registry of plugin implementations (constitutive laws, shape functions, boundary
// conditions) and the loader that fills it from plugin shared libraries.
#include <filesystem>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "tsuchi/abi.hpp"
#include "tsuchi/condition.hpp"
#include "tsuchi/law.hpp"
#include "tsuchi/schema.hpp"
#include "tsuchi/shape.hpp"

namespace tsuchi {

enum class PluginKind { law, shape, condition };
const char* to_string(PluginKind kind);  // "constitutive law", ...
const char* key_of(PluginKind kind);     // "law", "shape", "condition"

template <int Dim>
using ShapeFactory = std::function<std::unique_ptr<ShapeFunction<Dim>>(const ParameterSet&)>;
template <int Dim>
using ConditionFactory = std::function<std::unique_ptr<Condition<Dim>>(const ParameterSet&)>;

struct PluginEntry {
  PluginKind kind = PluginKind::law;
  std::string name;  // what a scenario writes
  std::string doc;   // one line
  std::string file;  // the shared library it came from
  Schema schema;
  std::vector<StateVariable> state_variables;  // a law's, as declared (listed by `plugins`)
  std::function<std::unique_ptr<ConstitutiveLaw>(const ParameterSet&)> make_law;
  ShapeFactory<2> make_shape_2d;
  ShapeFactory<3> make_shape_3d;
  ConditionFactory<2> make_condition_2d;
  ConditionFactory<3> make_condition_3d;

  template <int Dim>
  const ShapeFactory<Dim>& shape_factory() const {
    if constexpr (Dim == 2)
      return make_shape_2d;
    else
      return make_shape_3d;
  }
  template <int Dim>
  const ConditionFactory<Dim>& condition_factory() const {
    if constexpr (Dim == 2)
      return make_condition_2d;
    else
      return make_condition_3d;
  }
};

struct LoadedLibrary {
  std::string file;
  std::string name;
  std::uint32_t abi_version = 0;
  std::string build_mode;
};

class Registry {
 public:
  // --- Called by plugins from their entry point ---
  // Law: a class constructible from a ParameterSet.
  // `state_variables`: the law's, for `tsuchi plugins` (the law's state_variables() returns
  // the same list; a law whose list depends on its parameters, as a UMAT's, declares none).
  template <class Law>
  void add_law(const std::string& name, const std::string& doc, Schema schema,
               std::vector<StateVariable> state_variables = {}) {
    PluginEntry e = entry(PluginKind::law, name, doc, std::move(schema));
    e.state_variables = std::move(state_variables);
    e.make_law = [](const ParameterSet& p) { return std::make_unique<Law>(p); };
    add(std::move(e));
  }
  // Shape function / condition: a class template on the dimension.
  template <template <int> class Shape>
  void add_shape(const std::string& name, const std::string& doc, Schema schema) {
    PluginEntry e = entry(PluginKind::shape, name, doc, std::move(schema));
    e.make_shape_2d = [](const ParameterSet& p) { return std::make_unique<Shape<2>>(p); };
    e.make_shape_3d = [](const ParameterSet& p) { return std::make_unique<Shape<3>>(p); };
    add(std::move(e));
  }
  // Condition: a class template on the dimension deriving from Load, Constraint or Probe.
  template <template <int> class Kind>
  void add_condition(const std::string& name, const std::string& doc, Schema schema) {
    PluginEntry e = entry(PluginKind::condition, name, doc, std::move(schema));
    e.make_condition_2d = [](const ParameterSet& p) { return std::make_unique<Kind<2>>(p); };
    e.make_condition_3d = [](const ParameterSet& p) { return std::make_unique<Kind<3>>(p); };
    add(std::move(e));
  }

  // --- Loading ---
  // Load one plugin library: checks the ABI version and build mode first, opens with
  // RTLD_LOCAL. Throws InputError naming the file on any failure.
  void load_library(const std::string& file);
  // Load every plugin library (libtsuchi_*.so) in the directories, in order. A file name
  // found in an earlier directory shadows the same name in later ones, also across calls on
  // one registry; a file already loaded is not loaded again. A file refused throws, unless
  // `refused` is given: its message is added there and the others load (`tsuchi plugins`).
  void load_directories(const std::vector<std::string>& directories,
                        std::vector<std::string>* refused = nullptr);
  // Read the plugin libraries of the directories as files only (tsuchi check of a scenario's
  // plugin_path): each must be a shared library exporting tsuchi_plugin_entry, and none is
  // loaded; they shadow same-named files of later directories as loaded ones do. Their
  // plugins are not registered: inspected() lists the files.
  void inspect_directories(const std::vector<std::string>& directories);
  const std::vector<std::string>& inspected() const { return inspected_; }
  // The default search path: TSUCHI_PLUGIN_PATH entries, then the build tree or install
  // prefix's plugin directory.
  static std::vector<std::string> default_search_path();

  // --- Look-up ---
  // The entry of that kind and name, or an InputError at `where` that lists the registered
  // names, the nearest match and the directories searched.
  const PluginEntry& find(PluginKind kind, const std::string& name,
                          const SourceLocation& where) const;
  std::vector<const PluginEntry*> entries(PluginKind kind) const;
  const std::vector<PluginEntry>& all() const { return entries_; }
  const std::vector<LoadedLibrary>& libraries() const { return libraries_; }
  const std::vector<std::string>& searched() const { return searched_; }

 private:
  PluginEntry entry(PluginKind kind, const std::string& name, const std::string& doc,
                    Schema schema) const;
  void add(PluginEntry e);
  // The libtsuchi_*.so files of `dir` in name order, less those shadowed by a file of the same
  // name in a directory listed before (which they then shadow in later ones).
  std::vector<std::filesystem::path> plugin_files(const std::string& dir);
  std::vector<PluginEntry> entries_;
  std::vector<LoadedLibrary> libraries_;
  std::vector<std::string> searched_;
  std::vector<std::string> inspected_;  // files read but not loaded (inspect_directories)
  std::set<std::string> loaded_files_;  // canonical paths: a file is loaded once
  std::set<std::string> seen_names_;    // file names: the first directory's file wins
  std::string loading_;                 // file being registered
};

}  // namespace tsuchi
