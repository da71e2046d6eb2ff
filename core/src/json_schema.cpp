// The scenario as a JSON Schema (draft-07, what the YAML language server reads): the scenario's
// blocks (scenario_schema.cpp) and the parameters of the plugins a registry has loaded, so that
// an editor completes and checks a scenario file as it is typed (tsuchi/scenario_schema.hpp).
// What only the reader checks stays with it: values against each other (a table's one value
// per time, a body inside the grid), names that refer to others, the lengths that depend on
// the dimension (2 or 3 here, either way).
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tsuchi/registry.hpp"
#include "tsuchi/scenario_schema.hpp"

namespace tsuchi {

namespace {

// A JSON value that keeps an object's members in the order they are set: the output is the
// same on every run.
struct Json {
  enum class Kind { scalar, array, object } kind = Kind::scalar;
  std::string text;               // a scalar's JSON text: 0.5, true, "a string"
  std::vector<std::string> keys;  // an object's
  std::vector<Json> items;        // an array's items, an object's values

  static Json raw(std::string json) {
    Json j;
    j.text = std::move(json);
    return j;
  }
  static Json str(const std::string& s) { return raw("\"" + json_escape(s) + "\""); }
  static Json number(double v) { return raw(shortest_real(v)); }
  static Json boolean(bool b) { return raw(b ? "true" : "false"); }
  static Json array(std::vector<Json> items = {}) {
    Json j;
    j.kind = Kind::array;
    j.items = std::move(items);
    return j;
  }
  static Json strings(const std::vector<std::string>& list) {
    Json j = array();
    for (const std::string& s : list) j.items.push_back(str(s));
    return j;
  }
  static Json object() {
    Json j;
    j.kind = Kind::object;
    return j;
  }
  // An object's member: replaced where the key is there already.
  Json& set(const std::string& key, Json value) {
    for (std::size_t k = 0; k < keys.size(); ++k)
      if (keys[k] == key) {
        items[k] = std::move(value);
        return *this;
      }
    keys.push_back(key);
    items.push_back(std::move(value));
    return *this;
  }
  Json& merge(const Json& other) {
    for (std::size_t k = 0; k < other.keys.size(); ++k) set(other.keys[k], other.items[k]);
    return *this;
  }
};

// Two spaces an indent; an array of scalars on one line.
void print(const Json& v, const std::string& pad, std::string& out) {
  if (v.kind == Json::Kind::scalar) {
    out += v.text;
    return;
  }
  const bool array = v.kind == Json::Kind::array;
  bool flat = array;
  for (const Json& item : v.items) flat = flat && item.kind == Json::Kind::scalar;
  out += array ? "[" : "{";
  for (std::size_t k = 0; k < v.items.size(); ++k) {
    if (flat)
      out += k ? ", " : "";
    else
      out += (k ? ",\n" : "\n") + pad + "  ";
    if (!array) out += "\"" + json_escape(v.keys[k]) + "\": ";
    print(v.items[k], pad + "  ", out);
  }
  if (!flat && !v.items.empty()) out += "\n" + pad;
  out += array ? "]" : "}";
}

Json type(const char* name) {
  return Json::object().set("type", Json::str(name));
}

// minimum, exclusiveMinimum, maximum, exclusiveMaximum: the spec's range (they constrain
// numbers only: on other values they are no check).
Json bounded(Json j, const ParameterSpec& s) {
  if (!std::isinf(s.min))
    j.set(s.min_inclusive ? "minimum" : "exclusiveMinimum", Json::number(s.min));
  if (!std::isinf(s.max))
    j.set(s.max_inclusive ? "maximum" : "exclusiveMaximum", Json::number(s.max));
  return j;
}

// A list of `length` items (0: any; -1: the problem's dimension, 2 or 3).
Json list_of(Json item, int length) {
  Json j = type("array").set("items", std::move(item));
  if (length != 0) {
    j.set("minItems", Json::number(length > 0 ? length : 2));
    j.set("maxItems", Json::number(length > 0 ? length : 3));
  }
  return j;
}

Json time_function_definition() {
  Json times = list_of(type("number").set("minimum", Json::number(0)), 0);
  Json values = list_of(type("number"), 0);
  Json table =
      type("object")
          .set("description", Json::str("a table: piecewise linear, held at its ends"))
          .set("properties",
               Json::object()
                   .set("time", times.set("minItems", Json::number(1))
                                    .set("description", Json::str("t [s]: from 0 on, increasing")))
                   .set("value", values.set("minItems", Json::number(1))
                                     .set("description", Json::str("one per time"))))
          .set("required", Json::strings({"time", "value"}))
          .set("additionalProperties", Json::boolean(false));
  Json ramp =
      type("object")
          .set("description", Json::str("a half-cosine ramp: value (1 - cos(pi t / T)) / 2 for "
                                        "t < T, then value"))
          .set("properties",
               Json::object()
                   .set("half_cosine_ramp", type("number")
                                                .set("minimum", Json::number(0))
                                                .set("description", Json::str("T [s]")))
                   .set("value", type("number").set("default", Json::number(1))))
          .set("required", Json::strings({"half_cosine_ramp"}))
          .set("additionalProperties", Json::boolean(false));
  Json expression = type("string").set(
      "description", Json::str("an expression in t [s], such as 0.002 * sin(2 * pi * 5 * t)"));
  return Json::object()
      .set("description",
           Json::str("f(t): a number, an expression in t, a table {time: [...], value: [...]} or "
                     "a ramp {half_cosine_ramp: T, value: v}"))
      .set("oneOf", Json::array({type("number"), expression, table, ramp}));
}

// A time function whose number, table values or ramp's value are in the spec's range.
Json time_function_schema(const ParameterSpec& s) {
  Json all = Json::array({Json::object().set("$ref", Json::str("#/definitions/time_function"))});
  if (!std::isinf(s.min) || !std::isinf(s.max)) {
    Json value = bounded(Json::object(), s).set("items", bounded(Json::object(), s));
    all.items.push_back(
        bounded(Json::object(), s).set("properties", Json::object().set("value", value)));
  }
  return Json::object().set("allOf", all);
}

Json string_schema(const ParameterSpec& s) {
  Json j = type("string");
  if (!s.choices.empty()) j.set("enum", Json::strings(s.choices));
  if (s.names_something)  // yaml_reader.cpp's name_problem, counting characters, not bytes
    j.set("minLength", Json::number(1))
        .set("maxLength", Json::number(100))
        .set("pattern",
             Json::str(R"(^[^ ,"\x00-\x1f\x7f]([^,"\x00-\x1f\x7f]*[^ ,"\x00-\x1f\x7f])?$)"))
        .set("patternErrorMessage",  // the YAML language server's message for `pattern`
             Json::str("a name: no comma, double quote or control character, no space at "
                       "either end"));
  return j;
}

Json object_schema(const Schema& schema, const Registry& registry);
Json plugin_schema(const ParameterSpec& s, const Registry& registry);

Json value_schema(const ParameterSpec& s, const Registry& registry) {
  switch (s.type) {
    case ParamType::real:
      return bounded(type("number"), s);
    case ParamType::integer: {  // of 32 bits, as the reader takes them
      Json j = bounded(type("integer"), s);
      if (std::isinf(s.min)) j.set("minimum", Json::number(-2147483648.0));
      if (std::isinf(s.max)) j.set("maximum", Json::number(2147483647.0));
      return j;
    }
    case ParamType::boolean:
      return type("boolean");
    case ParamType::string:
      return string_schema(s);
    case ParamType::real_list:
      return list_of(bounded(type("number"), s), s.list_length);
    case ParamType::time_function:
      return time_function_schema(s);
    case ParamType::time_function_list:
      return list_of(time_function_schema(s), s.list_length);
    case ParamType::string_list: {  // one string alone: a list of one, where that may be
      Json j = list_of(string_schema(s), s.list_length);
      if (s.list_length != 0 && s.list_length != 1) return j;
      return j.merge(string_schema(s)).set("type", Json::strings({"string", "array"}));
    }
    case ParamType::expression_list:
      return list_of(Json::object().set("type", Json::strings({"number", "string"})),
                     s.list_length);
    case ParamType::rotation:  // 2-D: a number; 3-D: a list of 3
      return list_of(bounded(type("number"), s), 3)
          .set("type", Json::strings({"number", "array"}))
          .merge(bounded(Json::object(), s));
    case ParamType::points:
      return type("array").set("items", list_of(type("number"), 2));
    case ParamType::block:
      return object_schema(*s.nested, registry);
    case ParamType::block_list:
      return type("array").set("items", object_schema(*s.nested, registry));
    case ParamType::plugin:
    case ParamType::plugin_list:
      return plugin_schema(s, registry);
  }
  return Json::object();
}

std::string description(const ParameterSpec& s) {
  std::string d = s.doc;
  if (!s.unit.empty() && s.unit != "1") d += " [" + s.unit + "]";
  if (s.dimension) d += " (" + std::to_string(s.dimension) + "-D only)";
  return d;
}

Json properties(const Schema& schema, const Registry& registry) {
  Json j = Json::object();
  for (const ParameterSpec& s : schema.specs()) {
    Json p = Json::object().set("description", Json::str(description(s)));
    p.merge(value_schema(s, registry));
    // a default of one value for every axis ([0] for a list of Dim) is the reader's to spread:
    // written as it is it would not validate
    const bool per_axis = s.list_length == -1;
    if (s.default_value && !per_axis) p.set("default", Json::raw(format_value(*s.default_value)));
    j.set(s.name, p);
  }
  return j;
}

std::vector<std::string> required(const Schema& schema) {
  std::vector<std::string> names;
  for (const ParameterSpec& s : schema.specs())
    if (!s.default_value && !s.optional) names.push_back(s.name);
  return names;
}

// Exactly one of the keys: one of them required, and only one; at most one: no two together.
std::vector<Json> groups(const Schema& schema) {
  std::vector<Json> out;
  for (const Schema::KeyGroup& g : schema.groups()) {
    std::string names;
    for (const std::string& n : g.names) names += (names.empty() ? "" : ", ") + n;
    Json j = Json::object().set(
        "description", Json::str(std::string(g.required ? "exactly" : "at most") + " one of " +
                                 names + ": " + g.doc));
    Json either = Json::array();
    if (g.required) {
      for (const std::string& n : g.names)
        either.items.push_back(Json::object().set("required", Json::strings({n})));
      out.push_back(j.set("oneOf", either));
      continue;
    }
    for (std::size_t a = 0; a < g.names.size(); ++a)
      for (std::size_t b = a + 1; b < g.names.size(); ++b)
        either.items.push_back(
            Json::object().set("required", Json::strings({g.names[a], g.names[b]})));
    out.push_back(j.set("not", Json::object().set("anyOf", either)));
  }
  return out;
}

// An object with the keys `props` (those of `schema`) and no others, and its groups' rules.
Json keys_only(Json props, const Schema& schema) {
  Json j = type("object").set("properties", std::move(props));
  if (const std::vector<std::string> names = required(schema); !names.empty())
    j.set("required", Json::strings(names));
  j.set("additionalProperties", Json::boolean(false));
  if (std::vector<Json> all = groups(schema); !all.empty())
    j.set("allOf", Json::array(std::move(all)));
  return j;
}

Json object_schema(const Schema& schema, const Registry& registry) {
  return keys_only(properties(schema, registry), schema);
}

PluginKind kind_of(const ParameterSpec& s) {
  for (PluginKind kind : {PluginKind::law, PluginKind::shape, PluginKind::condition})
    if (s.plugin_kind == key_of(kind)) return kind;
  throw std::invalid_argument("scenario key '" + s.name + "': no plugin kind '" + s.plugin_kind +
                              "'");
}

// A plugin's block: a mapping with the plugin key naming one of the registry's plugins of the
// kind, the common keys (`nested`) and, by that name (if/then), the plugin's own parameters.
// A plugin: also its name alone, where no common key is required; a plugin_list: a list.
Json plugin_schema(const ParameterSpec& s, const Registry& registry) {
  const PluginKind kind = kind_of(s);
  std::vector<std::string> names;
  for (const PluginEntry* e : registry.entries(kind)) names.push_back(e->name);
  Json name = type("string");
  if (!names.empty()) name.set("enum", Json::strings(names));
  Json common = Json::object().set(
      s.plugin_key, Json::object()
                        .set("description", Json::str(std::string("the ") + to_string(kind) +
                                                      " (`tsuchi plugins` lists them)"))
                        .merge(name));
  common.merge(properties(*s.nested, registry));

  // By the plugin's name: its own keys and, checked above already, the common ones ({}: any).
  Json any_common = Json::object();
  for (const std::string& key : common.keys) any_common.set(key, Json::object());
  std::vector<Json> cases;
  for (const PluginEntry* e : registry.entries(kind)) {
    Json props = any_common;
    props.merge(properties(e->schema, registry));
    Json own = Json::object().set("description", Json::str(e->doc));
    own.merge(keys_only(props, e->schema));
    Json when =
        Json::object()
            .set("properties",
                 Json::object().set(s.plugin_key, Json::object().set("const", Json::str(e->name))))
            .set("required", Json::strings({s.plugin_key}));
    cases.push_back(Json::object().set("if", when).set("then", own));
  }
  std::vector<std::string> needed = {s.plugin_key};
  for (const std::string& n : required(*s.nested)) needed.push_back(n);
  Json block = type("object").set("properties", common).set("required", Json::strings(needed));
  std::vector<Json> all = groups(*s.nested);
  for (Json& c : cases) all.push_back(std::move(c));
  if (!all.empty()) block.set("allOf", Json::array(std::move(all)));  // the own keys by case

  if (s.type == ParamType::plugin_list) return type("array").set("items", block);
  if (needed.size() > 1) return block;
  return Json::object().set("anyOf", Json::array({name, block}));
}

}  // namespace

std::string scenario_json_schema(const Registry& registry) {
  Json root =
      Json::object()
          .set("$schema", Json::str("http://json-schema.org/draft-07/schema#"))
          .set("title", Json::str("Tsuchi scenario"))
          .set("description",
               Json::str("A Tsuchi scenario file (docs/scenario-reference.md), with the "
                         "parameters of the plugins installed when it was exported "
                         "(tsuchi schema --json-schema)"))
          .set("definitions", Json::object().set("time_function", time_function_definition()));
  root.merge(object_schema(scenario_schema(), registry));
  std::string out;
  print(root, "", out);
  return out + "\n";
}

}  // namespace tsuchi
