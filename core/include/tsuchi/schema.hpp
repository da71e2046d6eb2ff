#pragma once
// Parameter schemas: every plugin declares its parameters (name, type, unit, default, allowed
// range, one-line doc) in one place. The scenario reader validates a block against the schema
// and hands the plugin a ParameterSet; `tsuchi plugins` and `tsuchi check` print the schemas.
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "tsuchi/error.hpp"
#include "tsuchi/expression.hpp"
#include "tsuchi/time_function.hpp"

namespace tsuchi {

// time_function: f(t) as a number, a table, a half-cosine ramp or an expression in t
// (tsuchi/time_function.hpp); time_function_list: one per component, like a real_list.
// The scenario's own blocks (tsuchi/scenario_schema.hpp) also use:
//   string_list      a list of strings (one string alone: a list of one)
//   expression_list  Dim numbers or expressions of x, y, z (tsuchi/expression.hpp)
//   rotation         2-D: a real (about z); 3-D: a list of 3 reals
//   points           a list of [x, y] points (held flat: x0, y0, x1, y1, ...)
//   block            a mapping with keys of its own (`nested`), read by its owner
//   block_list       a list of such mappings
//   plugin           a plugin's block: its name alone, or a mapping with `plugin_key` naming it,
//                    the keys of `nested` that every such block has, and the plugin's own
//   plugin_list      a list of plugin blocks
enum class ParamType {
  real,
  integer,
  boolean,
  string,
  real_list,
  time_function,
  time_function_list,
  string_list,
  expression_list,
  rotation,
  points,
  block,
  block_list,
  plugin,
  plugin_list
};
const char* to_string(ParamType type);

using ParamValue =
    std::variant<double, long, bool, std::string, std::vector<double>, TimeFunction,
                 std::vector<TimeFunction>, std::vector<std::string>, std::vector<Expression>>;

class Schema;

// A parameter's name with the C++ type of its value, kept from its declaration: the schema's
// builders convert to it, and a ParameterSet reads by it, so that a plugin writes each name
// once:
//   const Parameter<double> E = schema.real("youngs_modulus", "Pa", "Young's modulus").above(0);
//   ... youngs_modulus_(p[E]) ...
// double for real, long for integer, bool, std::string, std::vector<double> for real_list,
// TimeFunction, std::vector<TimeFunction>, std::vector<std::string> for string_list.
template <class T>
struct Parameter {
  std::string name;
};

struct ParameterSpec {
  std::string name;
  ParamType type = ParamType::real;
  std::string unit;  // SI unit ("Pa", "m/s", "1" for dimensionless, "" for none)
  std::string doc;   // one line
  std::optional<ParamValue> default_value;  // none = required, unless optional
  bool optional = false;                    // may be left out (no default; has() is false)
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;
  std::vector<std::string> choices;  // allowed strings (empty = any)
  int list_length = 0;      // required length of a real_list or time_function_list (0 = any,
                            // -1 = dimension)
  bool loads_code = false;  // a library the plugin loads and runs (a UMAT's): refused where the
                            // scenario's own libraries are (--no-scenario-plugins)
  bool names_something = false;  // a string that names something (is_name())
  int dimension = 0;             // 2 or 3: the key exists in that dimension only (0: in both)
  std::shared_ptr<const Schema> nested;  // block(_list): its keys; plugin(_list): the common keys
  std::string plugin_kind;  // plugin(_list): key_of(PluginKind): "law", "shape", "condition"
  std::string plugin_key;   // plugin(_list): the key that names the plugin

  std::string range_str() const;  // "[0, inf)", "one of: a, b", ...
};

// Fluent builder used by plugins:  schema.real("youngs_modulus", "Pa", "...").above(0);
class Schema {
 public:
  class Entry {
   public:
    Entry(std::vector<ParameterSpec>& specs, std::size_t index) : specs_(specs), index_(index) {}
    Entry& at_least(double v);
    Entry& above(double v);
    Entry& at_most(double v);
    Entry& below(double v);
    Entry& fallback(ParamValue v);  // the default value
    Entry& one_of(std::vector<std::string> choices);
    Entry& length(int n);  // for a list (of reals, time functions, strings or expressions); -1 =
                           // the problem's dimension
    Entry& optional();     // may be left out, with no default
    Entry& loads_code();   // names a library whose code the plugin runs (see ParameterSpec)
    Entry& is_name();      // a name: 1 to 100 characters, no comma, double quote or control
                           // character, no space at either end
    Entry& only_in(int dimension);  // the key exists in 2-D or in 3-D only
    // The handle of the parameter (a std::logic_error, at registration, where T is not the
    // type of its value).
    template <class T>
    operator Parameter<T>() const {
      return {checked_name(ParamValue(std::in_place_type<T>).index())};
    }

   private:
    const std::string& checked_name(std::size_t value_index) const;
    ParameterSpec& spec() { return specs_[index_]; }
    std::vector<ParameterSpec>& specs_;  // by index: stays valid when more are added
    std::size_t index_;
  };

  Entry real(const std::string& name, const std::string& unit, const std::string& doc);
  Entry integer(const std::string& name, const std::string& doc);
  Entry boolean(const std::string& name, const std::string& doc);
  Entry string(const std::string& name, const std::string& doc);
  Entry real_list(const std::string& name, const std::string& unit, const std::string& doc);
  // `unit`: of the function's values (a velocity's m/s, "1" for an amplitude).
  Entry time_function(const std::string& name, const std::string& unit, const std::string& doc);
  Entry time_function_list(const std::string& name, const std::string& unit,
                           const std::string& doc);

  Entry string_list(const std::string& name, const std::string& doc);
  Entry expression_list(const std::string& name, const std::string& unit, const std::string& doc);
  Entry rotation(const std::string& name, const std::string& unit, const std::string& doc);
  Entry points(const std::string& name, const std::string& unit, const std::string& doc);
  Entry block(const std::string& name, Schema keys, const std::string& doc);
  Entry block_list(const std::string& name, Schema keys, const std::string& doc);
  // `kind`: key_of(PluginKind) ("law", "shape", "condition"); `key` names the plugin in its
  // block.
  Entry plugin(const std::string& name, const std::string& kind, const std::string& key,
               Schema common, const std::string& doc);
  Entry plugin_list(const std::string& name, const std::string& kind, const std::string& key,
                    Schema common, const std::string& doc);

  // Keys of which a block gives exactly one (`required`) or at most one: the region of a body,
  // a time step given as dt or courant. Each name is a key of this schema.
  struct KeyGroup {
    std::vector<std::string> names;
    bool required = false;
    std::string doc;  // what the keys are, for the message: "the region to fill"
  };
  void exactly_one_of(std::vector<std::string> names, const std::string& doc);
  void at_most_one_of(std::vector<std::string> names, const std::string& doc);

  const std::vector<ParameterSpec>& specs() const { return specs_; }
  const std::vector<KeyGroup>& groups() const { return groups_; }
  const ParameterSpec* find(const std::string& name) const;

 private:
  Entry add(ParameterSpec spec);
  std::vector<ParameterSpec> specs_;
  std::vector<KeyGroup> groups_;
};

// Validated parameter values for one plugin instance. Look-ups by name happen when objects are
// created, never inside the time step.
class ParameterSet {
 public:
  void set(const std::string& name, ParamValue value, SourceLocation where);

  double real(const std::string& name) const;
  long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& string(const std::string& name) const;
  const std::vector<double>& real_list(const std::string& name) const;
  const TimeFunction& time_function(const std::string& name) const;
  const std::vector<TimeFunction>& time_function_list(const std::string& name) const;
  const std::vector<std::string>& string_list(const std::string& name) const;
  const std::vector<Expression>& expression_list(const std::string& name) const;
  bool has(const std::string& name) const { return values_.count(name) != 0; }

  // By the handles a schema's builders give (Parameter above): the same as by name.
  double operator[](const Parameter<double>& p) const { return real(p.name); }
  long operator[](const Parameter<long>& p) const { return integer(p.name); }
  bool operator[](const Parameter<bool>& p) const { return boolean(p.name); }
  const std::string& operator[](const Parameter<std::string>& p) const { return string(p.name); }
  const std::vector<double>& operator[](const Parameter<std::vector<double>>& p) const {
    return real_list(p.name);
  }
  const TimeFunction& operator[](const Parameter<TimeFunction>& p) const {
    return time_function(p.name);
  }
  const std::vector<TimeFunction>& operator[](const Parameter<std::vector<TimeFunction>>& p) const {
    return time_function_list(p.name);
  }
  const std::vector<std::string>& operator[](const Parameter<std::vector<std::string>>& p) const {
    return string_list(p.name);
  }
  template <class T>
  bool has(const Parameter<T>& p) const {
    return has(p.name);
  }
  template <class T>
  [[noreturn]] void fail(const Parameter<T>& p, const std::string& message) const {
    fail(p.name, message);
  }

  // Location of the value (or of the block, for defaults): for errors raised by plugins.
  const SourceLocation& where(const std::string& name) const;
  // Throw an InputError at the value's location (used by plugins for cross-checks).
  [[noreturn]] void fail(const std::string& name, const std::string& message) const;

  const std::map<std::string, ParamValue>& values() const { return values_; }
  SourceLocation block_location;  // where the plugin's block starts
  std::string owner;  // the name of what the parameters configure (a material's name), or ""
  int dimension = 0;  // of the problem: 2 or 3; 0 when not fixed (element tests: either)
  // false (tsuchi check): a parameter declared loads_code() names a library to inspect as a
  // file (tsuchi/shared_library.hpp), never to load or call; what only calling it would tell
  // is left to the run.
  bool run_code = true;

 private:
  const ParamValue& get(const std::string& name) const;
  // The value of `name` as a T, or an error saying it is not `what` ("a list of reals").
  template <class T>
  const T& get_as(const std::string& name, const char* what) const;
  std::map<std::string, ParamValue> values_;
  std::map<std::string, SourceLocation> where_;
};

std::string format_value(const ParamValue& value);  // YAML/JSON-compatible text
// A time function as the scenario writes it: 0.001, {"time": [...], "value": [...]},
// {"half_cosine_ramp": 0.02, "value": 1}, "0.002 * sin(t)"; YAML/JSON-compatible text.
std::string format_time_function(const TimeFunction& f);
// The shortest decimal text that reads back as exactly `value` (0.2, not 0.20000000000000001).
std::string shortest_real(double value);
std::string json_escape(const std::string& text);
std::string schema_to_json(const Schema& schema, int indent);
// A Markdown table of the parameters (name, type, unit, default, allowed values, meaning).
std::string schema_to_markdown(const Schema& schema);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
// The nearest of `names` to `name` (empty when nothing is reasonably close).
std::string nearest_name(const std::string& name, const std::vector<std::string>& names);

}  // namespace tsuchi
