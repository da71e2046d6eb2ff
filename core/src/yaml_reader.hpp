#pragma once
// Strict reading of YAML mappings: every key read is recorded; finish() turns any key left
// over into an error naming file:line:column, the allowed keys and the nearest one. Every
// value read (or defaulted) is copied into resolved(), which `tsuchi check` prints.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tsuchi/error.hpp"
#include "tsuchi/schema.hpp"

namespace tsuchi {

SourceLocation location_of(const YAML::Node& node, const std::string& file);

class MapReader {
 public:
  // `context` names the block in messages ("grid", "materials[0]").
  MapReader(const YAML::Node& node, std::string file, std::string context);

  bool has(const std::string& key) const;
  SourceLocation where() const { return location_of(node_, file_); }
  SourceLocation where(const std::string& key) const;
  const std::string& context() const { return context_; }
  const std::string& file() const { return file_; }

  double real(const std::string& key);
  double real(const std::string& key, double fallback);
  long integer(const std::string& key);
  long integer(const std::string& key, long fallback);
  bool boolean(const std::string& key, bool fallback);  // true or false
  std::string string(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback);
  // A name (of a material, body, condition, stage or velocity field): 1 to 100 characters,
  // none of them a comma, a double quote or a control character (names head the columns of
  // reactions.csv and appear in messages), no space at either end.
  std::string name(const std::string& key);
  std::vector<double> reals(const std::string& key, std::size_t length);  // 0 = any
  std::vector<std::string> strings(const std::string& key);               // optional, [] default
  // A time function (tsuchi/time_function.hpp): a number, an expression in t, a table
  // {time, value} or a ramp {half_cosine_ramp, value}; a list of them, `length` long (0 = any).
  TimeFunction time_function(const std::string& key);
  std::vector<TimeFunction> time_functions(const std::string& key, std::size_t length);
  YAML::Node node(const std::string& key);           // required
  YAML::Node optional_node(const std::string& key);  // undefined (false) when absent

  // Keys read so far and those to allow without reading (for plugin blocks).
  void mark_used(const std::string& key) { used_.insert(key); }
  std::vector<std::string> unused_keys() const;
  // Error on any key not read: lists `allowed` (or the keys read) and the nearest.
  void finish(const std::vector<std::string>& allowed = {}) const;
  // Error on any key not in `allowed`, before anything is read (so that a key given in place
  // of a required one is reported as unknown, not the required one as missing).
  void only(const std::vector<std::string>& allowed) const;

  YAML::Node& resolved() { return resolved_; }
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  // A required key is not given: its misspelling where there is one (a key near it not read
  // as anything else), else "missing required key" with `hint`.
  [[noreturn]] void missing(const std::string& key, const std::string& hint = "") const;

 private:
  YAML::Node value(const std::string& key);
  // "unknown key" at key_node, with the nearest of `allowed` and the list.
  [[noreturn]] void unknown(const YAML::Node& key_node,
                            const std::vector<std::string>& allowed) const;
  const YAML::Node node_;  // const: look-ups never insert keys into the user's document
  std::string file_, context_;
  std::set<std::string> used_;
  std::vector<std::string> read_order_;
  YAML::Node resolved_;
};

// How read_block reads a block: the problem's dimension (0: either; lists of length -1 and
// keys of one dimension), `plugin` (its description, "constitutive law 'x'", for messages and
// --no-scenario-plugins; "" for the scenario's own blocks), `other_keys` (leave keys the schema
// does not name to a later reading: a plugin block's common keys are read before the
// plugin's own), `allow_code` (false: a parameter that names a library to run is refused).
struct BlockReading {
  int dimension = 0;
  std::string plugin;
  bool other_keys = false;
  bool allow_code = true;
};

// Validate the unread keys of `block` against `schema`: unknown keys first (with the nearest
// name), keys of the other dimension, key groups, then each value's type and range; fills in
// defaults, all recorded in block.resolved(). Nested blocks (block, block_list, plugin,
// plugin_list) are left to the caller, who reads them with their own schema.
ParameterSet read_block(MapReader& block, const Schema& schema, const BlockReading& how);

// Validate the unread keys of `block` against a plugin's schema; fill in defaults. Records
// the resolved values in block.resolved(). `dimension` resolves lists of length "dimension".
// `allow_code` false: a parameter that names a library to run (loads_code) is refused.
ParameterSet read_parameters(MapReader& block, const Schema& schema, int dimension,
                             const std::string& plugin_description, bool allow_code = true);

// The text of a scenario or element-test file (`what` names which in messages): an InputError
// that says what is wrong where the path is a folder (and which YAML files it holds), is
// missing or unreadable, or is larger than 16 MB.
std::string read_input_file(const std::string& file, const std::string& what);

// `text` parsed as YAML; its errors as an InputError at file:line:column, with a hint for
// yaml-cpp's terser messages.
YAML::Node parse_yaml(const std::string& text, const std::string& file);

// A real for the resolved scenario: the shortest text that reads back as the same double (0.2;
// yaml-cpp writes a double with 17 digits, 0.20000000000000001).
inline YAML::Node real_node(double value) {
  return YAML::Node(shortest_real(value));
}

// Scalar conversion with a clear message.
double as_real(const YAML::Node& node, const std::string& file, const std::string& what);

}  // namespace tsuchi
