// Parameter schemas and validated parameter sets.
#include "tsuchi/schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace tsuchi {

InputError::~InputError() = default;
RunError::~RunError() = default;

std::string SourceLocation::str() const {
  if (line <= 0) return file.empty() ? std::string("<input>") : file;
  return (file.empty() ? std::string("<input>") : file) + ":" + std::to_string(line) + ":" +
         std::to_string(column);
}

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::real:
      return "real";
    case ParamType::integer:
      return "integer";
    case ParamType::boolean:
      return "boolean";
    case ParamType::string:
      return "string";
    case ParamType::real_list:
      return "list of reals";
    case ParamType::time_function:
      return "time function";
    case ParamType::time_function_list:
      return "list of time functions";
    case ParamType::string_list:
      return "list of strings";
    case ParamType::expression_list:
      return "list of numbers or expressions";
    case ParamType::rotation:
      return "rotation";
    case ParamType::points:
      return "list of points";
    case ParamType::block:
      return "mapping";
    case ParamType::block_list:
      return "list of mappings";
    case ParamType::plugin:
      return "plugin";
    case ParamType::plugin_list:
      return "list of plugins";
  }
  return "?";
}

namespace {
std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return shortest_real(v);
}
}  // namespace

std::string shortest_real(double value) {
  char text[64];
  const bool whole = value == std::floor(value) && std::fabs(value) < 1e16;  // 1000000, not 1e+06
  const auto [end, error] =
      whole ? std::to_chars(text, text + sizeof text, value, std::chars_format::fixed)
            : std::to_chars(text, text + sizeof text, value);
  std::string out = error == std::errc() ? std::string(text, end) : std::to_string(value);
  // 1e-05 as 1.0e-05: a YAML 1.1 reader (PyYAML) takes a real only with its point
  if (const auto e = out.find('e'); e != std::string::npos && out.find('.') == std::string::npos)
    out.insert(e, ".0");
  return out;
}

std::string ParameterSpec::range_str() const {
  if (!choices.empty()) {
    std::string s = "one of: ";
    for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
    return s;
  }
  if (type == ParamType::boolean || type == ParamType::string) return "";
  if (std::isinf(min) && std::isinf(max)) return "";
  return std::string(min_inclusive && !std::isinf(min) ? "[" : "(") + number(min) + ", " +
         number(max) + (max_inclusive && !std::isinf(max) ? "]" : ")");
}

Schema::Entry& Schema::Entry::at_least(double v) {
  spec().min = v;
  spec().min_inclusive = true;
  return *this;
}
Schema::Entry& Schema::Entry::above(double v) {
  spec().min = v;
  spec().min_inclusive = false;
  return *this;
}
Schema::Entry& Schema::Entry::at_most(double v) {
  spec().max = v;
  spec().max_inclusive = true;
  return *this;
}
Schema::Entry& Schema::Entry::below(double v) {
  spec().max = v;
  spec().max_inclusive = false;
  return *this;
}
Schema::Entry& Schema::Entry::fallback(ParamValue v) {
  spec().default_value = std::move(v);
  return *this;
}
Schema::Entry& Schema::Entry::one_of(std::vector<std::string> c) {
  spec().choices = std::move(c);
  return *this;
}
Schema::Entry& Schema::Entry::length(int n) {
  spec().list_length = n;
  return *this;
}
Schema::Entry& Schema::Entry::optional() {
  spec().optional = true;
  return *this;
}

Schema::Entry& Schema::Entry::loads_code() {
  spec().loads_code = true;
  return *this;
}

Schema::Entry& Schema::Entry::is_name() {
  spec().names_something = true;
  return *this;
}

Schema::Entry& Schema::Entry::only_in(int dimension) {
  spec().dimension = dimension;
  return *this;
}

const std::string& Schema::Entry::checked_name(std::size_t value_index) const {
  const ParameterSpec& s = specs_[index_];
  std::size_t expected = std::variant_npos;  // ParamValue's alternative of each type
  switch (s.type) {
    case ParamType::real:
      expected = ParamValue(std::in_place_type<double>).index();
      break;
    case ParamType::integer:
      expected = ParamValue(std::in_place_type<long>).index();
      break;
    case ParamType::boolean:
      expected = ParamValue(std::in_place_type<bool>).index();
      break;
    case ParamType::string:
      expected = ParamValue(std::in_place_type<std::string>).index();
      break;
    case ParamType::real_list:
      expected = ParamValue(std::in_place_type<std::vector<double>>).index();
      break;
    case ParamType::time_function:
      expected = ParamValue(std::in_place_type<TimeFunction>).index();
      break;
    case ParamType::time_function_list:
      expected = ParamValue(std::in_place_type<std::vector<TimeFunction>>).index();
      break;
    case ParamType::string_list:
      expected = ParamValue(std::in_place_type<std::vector<std::string>>).index();
      break;
    default:  // the core's own kinds: read by name
      break;
  }
  if (value_index != expected)
    throw std::logic_error("parameter '" + s.name + "' is declared as " + to_string(s.type) +
                           " but its handle holds another type (a plugin bug)");
  return s.name;
}

void Schema::exactly_one_of(std::vector<std::string> names, const std::string& doc) {
  groups_.push_back({std::move(names), true, doc});
}

void Schema::at_most_one_of(std::vector<std::string> names, const std::string& doc) {
  groups_.push_back({std::move(names), false, doc});
}

Schema::Entry Schema::add(ParameterSpec spec) {
  for (const auto& s : specs_)
    if (s.name == spec.name) throw InputError("parameter '" + spec.name + "' is declared twice");
  specs_.push_back(std::move(spec));
  return Entry(specs_, specs_.size() - 1);
}
namespace {
ParameterSpec spec_of(const std::string& name, ParamType type, const std::string& unit,
                      const std::string& doc) {
  ParameterSpec spec;
  spec.name = name;
  spec.type = type;
  spec.unit = unit;
  spec.doc = doc;
  return spec;
}
}  // namespace

Schema::Entry Schema::string_list(const std::string& name, const std::string& doc) {
  return add(spec_of(name, ParamType::string_list, "", doc));
}
Schema::Entry Schema::expression_list(const std::string& name, const std::string& unit,
                                      const std::string& doc) {
  return add(spec_of(name, ParamType::expression_list, unit, doc));
}
Schema::Entry Schema::rotation(const std::string& name, const std::string& unit,
                               const std::string& doc) {
  return add(spec_of(name, ParamType::rotation, unit, doc));
}
Schema::Entry Schema::points(const std::string& name, const std::string& unit,
                             const std::string& doc) {
  return add(spec_of(name, ParamType::points, unit, doc));
}
namespace {
ParameterSpec nested_spec(const std::string& name, ParamType type, Schema keys,
                          const std::string& doc) {
  ParameterSpec spec;
  spec.name = name;
  spec.type = type;
  spec.doc = doc;
  spec.nested = std::make_shared<const Schema>(std::move(keys));
  return spec;
}
}  // namespace
Schema::Entry Schema::block(const std::string& name, Schema keys, const std::string& doc) {
  return add(nested_spec(name, ParamType::block, std::move(keys), doc));
}
Schema::Entry Schema::block_list(const std::string& name, Schema keys, const std::string& doc) {
  return add(nested_spec(name, ParamType::block_list, std::move(keys), doc));
}
namespace {
ParameterSpec plugin_spec(const std::string& name, ParamType type, const std::string& kind,
                          const std::string& key, Schema common, const std::string& doc) {
  ParameterSpec spec = nested_spec(name, type, std::move(common), doc);
  spec.plugin_kind = kind;
  spec.plugin_key = key;
  return spec;
}
}  // namespace
Schema::Entry Schema::plugin(const std::string& name, const std::string& kind,
                             const std::string& key, Schema common, const std::string& doc) {
  return add(plugin_spec(name, ParamType::plugin, kind, key, std::move(common), doc));
}
Schema::Entry Schema::plugin_list(const std::string& name, const std::string& kind,
                                  const std::string& key, Schema common, const std::string& doc) {
  return add(plugin_spec(name, ParamType::plugin_list, kind, key, std::move(common), doc));
}

Schema::Entry Schema::time_function(const std::string& name, const std::string& unit,
                                    const std::string& doc) {
  return add(spec_of(name, ParamType::time_function, unit, doc));
}
Schema::Entry Schema::time_function_list(const std::string& name, const std::string& unit,
                                         const std::string& doc) {
  return add(spec_of(name, ParamType::time_function_list, unit, doc));
}

Schema::Entry Schema::real(const std::string& name, const std::string& unit,
                           const std::string& doc) {
  return add(spec_of(name, ParamType::real, unit, doc));
}
Schema::Entry Schema::integer(const std::string& name, const std::string& doc) {
  return add(spec_of(name, ParamType::integer, "1", doc));
}
Schema::Entry Schema::boolean(const std::string& name, const std::string& doc) {
  return add(spec_of(name, ParamType::boolean, "", doc));
}
Schema::Entry Schema::string(const std::string& name, const std::string& doc) {
  return add(spec_of(name, ParamType::string, "", doc));
}
Schema::Entry Schema::real_list(const std::string& name, const std::string& unit,
                                const std::string& doc) {
  return add(spec_of(name, ParamType::real_list, unit, doc));
}
const ParameterSpec* Schema::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

void ParameterSet::set(const std::string& name, ParamValue value, SourceLocation where) {
  values_[name] = std::move(value);
  where_[name] = std::move(where);
}

const ParamValue& ParameterSet::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw InputError(block_location,
                     "parameter '" + name +
                         "' is not set (a plugin asked for a "
                         "parameter its schema does not declare, or an optional one)");
  return it->second;
}
double ParameterSet::real(const std::string& name) const {
  const ParamValue& v = get(name);
  if (auto* d = std::get_if<double>(&v)) return *d;
  if (auto* i = std::get_if<long>(&v)) return static_cast<double>(*i);
  fail(name, "is not a real number");
}
template <class T>
const T& ParameterSet::get_as(const std::string& name, const char* what) const {
  if (auto* value = std::get_if<T>(&get(name))) return *value;
  fail(name, std::string("is not ") + what);
}
long ParameterSet::integer(const std::string& name) const {
  return get_as<long>(name, "an integer");
}
bool ParameterSet::boolean(const std::string& name) const {
  return get_as<bool>(name, "a boolean");
}
const std::string& ParameterSet::string(const std::string& name) const {
  return get_as<std::string>(name, "a string");
}
const std::vector<double>& ParameterSet::real_list(const std::string& name) const {
  return get_as<std::vector<double>>(name, "a list of reals");
}
const TimeFunction& ParameterSet::time_function(const std::string& name) const {
  return get_as<TimeFunction>(name, "a time function");
}
const std::vector<TimeFunction>& ParameterSet::time_function_list(const std::string& name) const {
  return get_as<std::vector<TimeFunction>>(name, "a list of time functions");
}
const std::vector<std::string>& ParameterSet::string_list(const std::string& name) const {
  return get_as<std::vector<std::string>>(name, "a list of strings");
}
const std::vector<Expression>& ParameterSet::expression_list(const std::string& name) const {
  return get_as<std::vector<Expression>>(name, "a list of expressions");
}
const SourceLocation& ParameterSet::where(const std::string& name) const {
  auto it = where_.find(name);
  return it == where_.end() ? block_location : it->second;
}
void ParameterSet::fail(const std::string& name, const std::string& message) const {
  throw InputError(where(name), "parameter '" + name + "' " + message);
}

std::string json_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {  // the other control characters
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned char>(c));
          out += escaped;
        } else {
          out += c;
        }
    }
  }
  return out;
}

namespace {
std::string real_text(double v) {
  if (std::isinf(v)) return v > 0 ? "\"inf\"" : "\"-inf\"";
  return number(v);
}
std::string reals_text(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + real_text(v[i]);
  return s + "]";
}
}  // namespace

std::string format_time_function(const TimeFunction& f) {
  switch (f.kind()) {
    case TimeFunction::Kind::constant:
      return real_text(f.constant_value());
    case TimeFunction::Kind::table:
      return "{\"time\": " + reals_text(f.table_time()) +
             ", \"value\": " + reals_text(f.table_value()) + "}";
    case TimeFunction::Kind::half_cosine_ramp:
      return "{\"half_cosine_ramp\": " + real_text(f.ramp_duration()) +
             ", \"value\": " + real_text(f.constant_value()) + "}";
    case TimeFunction::Kind::expression:
      return "\"" + json_escape(f.expression_text()) + "\"";
  }
  return "0";
}

std::string format_value(const ParamValue& value) {
  struct Visitor {
    std::string operator()(double v) const { return real_text(v); }
    std::string operator()(long v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return "\"" + json_escape(v) + "\""; }
    std::string operator()(const std::vector<double>& v) const { return reals_text(v); }
    std::string operator()(const TimeFunction& f) const { return format_time_function(f); }
    std::string operator()(const std::vector<std::string>& v) const {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i)
        s += (i ? ", \"" : "\"") + json_escape(v[i]) + "\"";
      return s + "]";
    }
    std::string operator()(const std::vector<Expression>& v) const {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i)
        s += (i ? ", " : "") + (v[i].text().empty() ? real_text(v[i](0.0, 0.0, 0.0))
                                                    : "\"" + json_escape(v[i].text()) + "\"");
      return s + "]";
    }
    std::string operator()(const std::vector<TimeFunction>& v) const {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_time_function(v[i]);
      return s + "]";
    }
  };
  return std::visit(Visitor{}, value);
}

std::string schema_to_json(const Schema& schema, int indent) {
  const std::string pad(indent, ' ');
  std::ostringstream out;
  out << "[";
  bool first = true;
  for (const ParameterSpec& s : schema.specs()) {
    out << (first ? "\n" : ",\n") << pad << "  {\"name\": \"" << json_escape(s.name)
        << "\", \"type\": \"" << to_string(s.type) << "\", \"unit\": \"" << json_escape(s.unit)
        << "\", \"default\": " << (s.default_value ? format_value(*s.default_value) : "null")
        << ", \"required\": " << (s.default_value || s.optional ? "false" : "true");
    if (!std::isinf(s.min))
      out << ", \"min\": " << number(s.min)
          << ", \"min_inclusive\": " << (s.min_inclusive ? "true" : "false");
    if (!std::isinf(s.max))
      out << ", \"max\": " << number(s.max)
          << ", \"max_inclusive\": " << (s.max_inclusive ? "true" : "false");
    if (!s.choices.empty()) {
      out << ", \"choices\": [";
      for (std::size_t i = 0; i < s.choices.size(); ++i)
        out << (i ? ", " : "") << "\"" << json_escape(s.choices[i]) << "\"";
      out << "]";
    }
    if ((s.type == ParamType::real_list || s.type == ParamType::time_function_list) &&
        s.list_length != 0)
      out << ", \"length\": "
          << (s.list_length < 0 ? "\"dimension\"" : std::to_string(s.list_length));
    out << ", \"doc\": \"" << json_escape(s.doc) << "\"}";
    first = false;
  }
  out << (first ? "]" : "\n" + pad + "]");
  return out.str();
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string nearest_name(const std::string& name, const std::vector<std::string>& names) {
  if (name.size() > 200) return "";  // no name is that long: nothing near (and no long search)
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const auto& n : names) {
    const std::size_t d = edit_distance(name, n);
    if (d < best_distance) {
      best_distance = d;
      best = n;
    }
  }
  // Suggest only when at most about a third of the letters differ.
  if (best.empty() || best_distance > std::max<std::size_t>(2, name.size() / 3)) return "";
  return best;
}

std::string schema_to_markdown(const Schema& schema) {
  if (schema.specs().empty()) return "No parameters.\n";
  std::ostringstream s;
  s << "| parameter | type | unit | default | allowed | meaning |\n"
    << "| --- | --- | --- | --- | --- | --- |\n";
  for (const ParameterSpec& p : schema.specs()) {
    const std::string fallback = p.default_value ? "`" + format_value(*p.default_value) + "`"
                                 : p.optional    ? "optional"
                                                 : "required";
    std::string type = to_string(p.type);
    if (p.names_something) type = "name";
    if (p.type == ParamType::plugin || p.type == ParamType::plugin_list)
      type += " (`" + p.plugin_key + "`)";
    const bool list = p.type == ParamType::real_list || p.type == ParamType::time_function_list ||
                      p.type == ParamType::string_list || p.type == ParamType::expression_list;
    if (list && p.list_length == -1) type += " of Dim";
    if (list && p.list_length > 0) type += " of " + std::to_string(p.list_length);
    if (p.dimension) type += ", " + std::to_string(p.dimension) + "-D only";
    // a '|' in a cell would end it
    auto cell = [](std::string text) {
      for (std::size_t k = 0; (k = text.find('|', k)) != std::string::npos; k += 2)
        text.replace(k, 1, "\\|");
      return text;
    };
    s << "| `" << p.name << "` | " << type << " | " << (p.unit.empty() ? "" : p.unit) << " | "
      << fallback << " | " << cell(p.range_str()) << " | " << cell(p.doc) << " |\n";
  }
  for (const Schema::KeyGroup& g : schema.groups()) {
    s << "\n" << (g.required ? "Exactly" : "At most") << " one of ";
    for (std::size_t k = 0; k < g.names.size(); ++k)
      s << (k ? ", " : "") << "`" << g.names[k] << "`";
    s << ": " << g.doc << ".\n";
  }
  return s.str();
}

}  // namespace tsuchi
