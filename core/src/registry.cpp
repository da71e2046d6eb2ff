// Plugin registry and loader.
#include "tsuchi/registry.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "tsuchi/shared_library.hpp"

namespace tsuchi {

namespace fs = std::filesystem;

const char* to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::law:
      return "constitutive law";
    case PluginKind::shape:
      return "shape function";
    case PluginKind::condition:
      return "boundary condition";
  }
  return "?";
}

const char* key_of(PluginKind kind) {
  switch (kind) {
    case PluginKind::law:
      return "law";
    case PluginKind::shape:
      return "shape";
    case PluginKind::condition:
      return "condition";
  }
  return "?";
}

namespace {

// Why `file` cannot be a plugin, read as a file only; "" when it may be one (dlopen and the
// descriptor decide the rest).
std::string plugin_file_refusal(const std::string& file) {
  const LibraryInspection look = inspect_shared_library(file, "tsuchi_plugin_entry");
  switch (look.problem) {
    case LibraryProblem::none:
    case LibraryProblem::no_symbols:  // not readable as a file: dlsym will tell
      return "";
    case LibraryProblem::no_symbol:
      return "file " + file +
             " is not a Tsuchi plugin: it has no tsuchi_plugin_entry symbol (define it with "
             "TSUCHI_PLUGIN from tsuchi/abi.hpp)";
    default:
      return "plugin file " + file + " " + look.text +
             ": remove it from the plugin directory, or build the plugin there again";
  }
}

}  // namespace

PluginEntry Registry::entry(PluginKind kind, const std::string& name, const std::string& doc,
                            Schema schema) const {
  PluginEntry e;
  e.kind = kind;
  e.name = name;
  e.doc = doc;
  e.file = loading_.empty() ? "(built in)" : loading_;
  e.schema = std::move(schema);
  return e;
}

void Registry::add(PluginEntry e) {
  for (const PluginEntry& other : entries_)
    if (other.kind == e.kind && other.name == e.name)
      throw InputError(std::string(to_string(e.kind)) + " '" + e.name +
                       "' is registered twice: by " + other.file + " and by " + e.file +
                       "; remove one of the two files from the plugin search path");
  if (e.kind == PluginKind::law && e.make_law) {
    // Every law made through the registry states a stiffness the first time step can use: a
    // zero, negative or infinite modulus would set the step wrongly (NaN: known at the run
    // only, for a law whose code `check` does not call).
    e.make_law = [make = std::move(e.make_law), name = e.name](const ParameterSet& p) {
      std::unique_ptr<ConstitutiveLaw> law = make(p);
      const double modulus = law->initial_wave_modulus();
      if (!(modulus > 0.0 && std::isfinite(modulus)) && !(std::isnan(modulus) && !p.run_code)) {
        std::ostringstream msg;
        msg << "constitutive law '" << name << "'"
            << (p.owner.empty() ? "" : " of material '" + p.owner + "'")
            << " gives an initial wave modulus of " << modulus
            << " Pa: its initial_wave_modulus() must return the p-wave modulus K + 4G/3 > 0 "
               "[Pa] (a bug in the law, or parameters that give it no stiffness)";
        throw InputError(p.block_location, msg.str());
      }
      return law;
    };
  }
  entries_.push_back(std::move(e));
}

void Registry::load_library(const std::string& file) {
  std::error_code ec;
  const std::string canonical = fs::weakly_canonical(fs::path(file), ec).string();
  if (!loaded_files_.insert(ec ? file : canonical).second) return;  // already loaded
  // Read as a file first: a file that is no plugin (a text file, a download page saved as .so,
  // a library without the entry point) is refused before dlopen runs any of its code.
  const std::string refusal = plugin_file_refusal(file);
  if (!refusal.empty()) throw InputError(refusal);
  // RTLD_LOCAL: a plugin's own symbols never satisfy another plugin's references. Loading runs
  // the library's static initialisers before the descriptor can be read: a limit of dlopen.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw InputError("cannot load plugin file " + file + ": " + (why ? why : "unknown error") +
                     " (a plugin built against another Tsuchi or missing a library?)");
  }
  struct Closer {  // a refused library is closed again
    void* handle;
    bool keep = false;
    ~Closer() {
      if (!keep) dlclose(handle);
    }
  } closer{handle};
  using Entry = const tsuchi_plugin_descriptor* (*)();
  auto entry_point = reinterpret_cast<Entry>(dlsym(handle, "tsuchi_plugin_entry"));
  if (!entry_point)
    throw InputError("file " + file +
                     " is not a Tsuchi plugin: it has no tsuchi_plugin_entry symbol (define it "
                     "with TSUCHI_PLUGIN from tsuchi/abi.hpp)");
  const tsuchi_plugin_descriptor* d = entry_point();
  if (!d) throw InputError("plugin file " + file + " returned no descriptor");
  if (d->abi_version != TSUCHI_ABI_VERSION) {
    std::ostringstream msg;
    msg << "plugin file " << file << " was built against Tsuchi plugin ABI " << d->abi_version
        << ", but this Tsuchi uses ABI " << TSUCHI_ABI_VERSION
        << ": rebuild the plugin against this Tsuchi (find_package(Tsuchi)) or remove it "
           "from the plugin search path";
    throw InputError(msg.str());
  }
  const std::string mode = d->build_mode ? d->build_mode : "?";
  if (mode != TSUCHI_BUILD_MODE)
    throw InputError("plugin file " + file + " is a " + mode + " build, but this Tsuchi is a " +
                     TSUCHI_BUILD_MODE + " build: rebuild the plugin with the same " +
                     "CMAKE_BUILD_TYPE as Tsuchi");
  if (d->layout != layout_fingerprint())
    throw InputError("plugin file " + file +
                     " was built with a compiler or standard library whose interface layout "
                     "differs from this Tsuchi's: rebuild it with the compiler Tsuchi was "
                     "built with");
  closer.keep = true;  // never closed: objects and factories from the plugin live until exit
  libraries_.push_back({file, d->name ? d->name : "?", d->abi_version, mode});
  loading_ = file;
  try {
    d->register_plugin(this);
  } catch (const InputError&) {
    loading_.clear();
    throw;
  } catch (const std::exception& e) {  // a plugin bug (a handle of the wrong type, ...)
    loading_.clear();
    throw InputError("plugin file " + file + " failed to register its plugins: " + e.what() +
                     " (a bug in the plugin: rebuild it fixed, or remove it)");
  }
  loading_.clear();
}

void Registry::load_directories(const std::vector<std::string>& directories,
                                std::vector<std::string>* refused) {
  for (const std::string& dir : directories)
    for (const fs::path& f : plugin_files(dir)) {
      if (!refused) {
        load_library(f.string());
        continue;
      }
      try {
        load_library(f.string());
      } catch (const InputError& e) {
        refused->push_back(e.what());
      }
    }
}

void Registry::inspect_directories(const std::vector<std::string>& directories) {
  for (const std::string& dir : directories)
    for (const fs::path& f : plugin_files(dir)) {
      const std::string refusal = plugin_file_refusal(f.string());
      if (!refusal.empty()) throw InputError(refusal);
      inspected_.push_back(f.string());
    }
}

std::vector<fs::path> Registry::plugin_files(const std::string& dir) {
  if (std::find(searched_.begin(), searched_.end(), dir) == searched_.end())
    searched_.push_back(dir);
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& item : fs::directory_iterator(dir, ec)) {
    const std::string name = item.path().filename().string();
    if (name.rfind("libtsuchi_", 0) == 0 && item.path().extension() == ".so")
      files.push_back(item.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<fs::path> unshadowed;
  for (const fs::path& f : files)
    if (seen_names_.insert(f.filename().string()).second) unshadowed.push_back(f);
  return unshadowed;
}

std::vector<std::string> Registry::default_search_path() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("TSUCHI_PLUGIN_PATH")) {
    std::stringstream list(env);
    std::string item;
    while (std::getline(list, item, ':'))
      if (!item.empty()) dirs.push_back(item);
  }
  // Plugins live in <libdir>/tsuchi/plugins beside libtsuchi.so, in the build tree and in an
  // installed tree alike.
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&Registry::default_search_path), &info) && info.dli_fname) {
    const fs::path lib = fs::absolute(fs::path(info.dli_fname)).parent_path();
    dirs.push_back((lib / "tsuchi" / "plugins").lexically_normal().string());
  }
  return dirs;
}

std::vector<const PluginEntry*> Registry::entries(PluginKind kind) const {
  std::vector<const PluginEntry*> list;
  for (const PluginEntry& e : entries_)
    if (e.kind == kind) list.push_back(&e);
  std::sort(list.begin(), list.end(),
            [](const PluginEntry* a, const PluginEntry* b) { return a->name < b->name; });
  return list;
}

const PluginEntry& Registry::find(PluginKind kind, const std::string& name,
                                  const SourceLocation& where) const {
  std::vector<std::string> names;
  for (const PluginEntry* e : entries(kind)) {
    if (e->name == name) return *e;
    names.push_back(e->name);
  }
  std::ostringstream msg;
  msg << "unknown " << to_string(kind) << " '" << excerpt(name) << "'";
  const std::string nearest = nearest_name(name, names);
  if (!nearest.empty()) msg << "; did you mean '" << nearest << "'?";
  msg << " Registered " << to_string(kind) << "s: ";
  if (names.empty()) msg << "none";
  for (std::size_t i = 0; i < names.size(); ++i) msg << (i ? ", " : "") << names[i];
  msg << ". Plugin directories searched: ";
  if (searched_.empty()) msg << "none";
  for (std::size_t i = 0; i < searched_.size(); ++i) msg << (i ? ", " : "") << searched_[i];
  msg << " (add a directory with the scenario's plugin_path or TSUCHI_PLUGIN_PATH).";
  throw InputError(where, msg.str());
}

}  // namespace tsuchi
