#include "yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

namespace tsuchi {

SourceLocation location_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark mark = node.Mark();
  SourceLocation loc;
  loc.file = file;
  if (mark.line >= 0) {
    loc.line = mark.line + 1;
    loc.column = mark.column + 1;
  }
  return loc;
}

namespace {
std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "an undefined value";
  }
}

// A finite real number (inf and nan are refused: no scenario value needs them).
bool parse_real(const YAML::Node& node, double& out) {
  if (!node.IsScalar()) return false;
  const std::string& text = node.Scalar();
  try {
    std::size_t used = 0;
    out = std::stod(text, &used);
    return used == text.size() && std::isfinite(out);
  } catch (...) {
    return false;
  }
}

bool parse_integer(const YAML::Node& node, long& out) {
  if (!node.IsScalar()) return false;
  try {
    std::size_t used = 0;
    out = std::stol(node.Scalar(), &used);
    return used == node.Scalar().size();
  } catch (...) {
    return false;
  }
}

bool parse_bool(const YAML::Node& node, bool& out) {
  if (!node.IsScalar()) return false;
  const std::string& t = node.Scalar();
  if (t == "true" || t == "True" || t == "yes" || t == "on") {
    out = true;
    return true;
  }
  if (t == "false" || t == "False" || t == "no" || t == "off") {
    out = false;
    return true;
  }
  return false;
}
}  // namespace

double as_real(const YAML::Node& node, const std::string& file, const std::string& what) {
  double v = 0.0;
  if (!parse_real(node, v))
    throw InputError(location_of(node, file),
                     what + ": expected a finite real number, got " + describe(node));
  return v;
}

MapReader::MapReader(const YAML::Node& node, std::string file, std::string context)
    : node_(node), file_(std::move(file)), context_(std::move(context)) {
  if (!node_.IsMap())
    throw InputError(location_of(node_, file_),
                     context_ + ": expected a mapping (key: value lines), got " + describe(node_));
  std::set<std::string> keys;  // yaml-cpp keeps duplicate keys and reads the first: refuse them
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar())
      throw InputError(location_of(kv.first, file_), context_ + ": keys must be plain names");
    if (!keys.insert(kv.first.Scalar()).second)
      throw InputError(location_of(kv.first, file_),
                       context_ + ": key '" + kv.first.Scalar() + "' is given twice");
  }
  resolved_ = YAML::Node(YAML::NodeType::Map);
}

bool MapReader::has(const std::string& key) const {
  const YAML::Node& map = node_;
  return static_cast<bool>(map[key]);
}

SourceLocation MapReader::where(const std::string& key) const {
  if (node_.IsMap())
    for (const auto& kv : node_) {
      if (!kv.first.IsScalar() || kv.first.Scalar() != key) continue;
      // An alias (*name) is the node of its anchor, whose mark lies before the key that uses
      // it: then the key is where the value was written.
      const YAML::Mark k = kv.first.Mark(), v = kv.second.Mark();
      const bool aliased = v.line < k.line || (v.line == k.line && v.column < k.column);
      return location_of(aliased ? kv.first : kv.second, file_);
    }
  return where();
}

void MapReader::fail(const std::string& key, const std::string& message) const {
  throw InputError(where(key), context_ + "." + key + ": " + message);
}

YAML::Node MapReader::value(const std::string& key) {
  used_.insert(key);
  const YAML::Node& map = node_;  // const look-up: never inserts the key
  return map[key];
}

void MapReader::missing(const std::string& key, const std::string& hint) const {
  // A key near the missing one, not read as anything else, is its misspelling: say so there.
  if (node_.IsMap())
    for (const auto& kv : node_) {
      const std::string given = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
      if (given.empty() || used_.count(given) || nearest_name(given, {key}).empty()) continue;
      throw InputError(location_of(kv.first, file_), context_ + ": unknown key '" + excerpt(given) +
                                                         "'; did you mean '" + key +
                                                         "'? (it is required)");
    }
  throw InputError(where(), context_ + ": missing required key '" + key + "'" +
                                (hint.empty() ? "" : ": " + hint));
}

YAML::Node MapReader::node(const std::string& key) {
  YAML::Node v = value(key);
  if (!v) missing(key);
  return v;
}

YAML::Node MapReader::optional_node(const std::string& key) {
  return value(key);
}

double MapReader::real(const std::string& key) {
  const YAML::Node v = node(key);
  double out = 0.0;
  if (!parse_real(v, out)) fail(key, "expected a finite real number, got " + describe(v));
  resolved_[key] = real_node(out);
  return out;
}

double MapReader::real(const std::string& key, double fallback) {
  return has(key) ? real(key) : (used_.insert(key), resolved_[key] = real_node(fallback), fallback);
}

long MapReader::integer(const std::string& key) {
  const YAML::Node v = node(key);
  long out = 0;
  if (!parse_integer(v, out)) fail(key, "expected an integer, got " + describe(v));
  // Every integer of a scenario is held in an int (counts, steps, sizes): refused here
  // rather than cut to its low 32 bits (4294967297 would become 1 and pass a range check).
  if (out < std::numeric_limits<int>::min() || out > std::numeric_limits<int>::max())
    fail(key, "is " + v.Scalar() + ", out of range: integers here lie within " +
                  std::to_string(std::numeric_limits<int>::min()) + " and " +
                  std::to_string(std::numeric_limits<int>::max()));
  resolved_[key] = out;
  return out;
}

long MapReader::integer(const std::string& key, long fallback) {
  return has(key) ? integer(key) : (used_.insert(key), resolved_[key] = fallback, fallback);
}

bool MapReader::boolean(const std::string& key, bool fallback) {
  if (!has(key)) return used_.insert(key), resolved_[key] = fallback, fallback;
  const YAML::Node v = node(key);
  if (v.IsScalar() && (v.Scalar() == "true" || v.Scalar() == "false")) {
    resolved_[key] = v.Scalar() == "true";
    return v.Scalar() == "true";
  }
  fail(key, "expected true or false, got " + describe(v));
}

std::string MapReader::string(const std::string& key) {
  const YAML::Node v = node(key);
  if (!v.IsScalar()) fail(key, "expected a string, got " + describe(v));
  resolved_[key] = v.Scalar();
  return v.Scalar();
}

std::string MapReader::string(const std::string& key, const std::string& fallback) {
  return has(key) ? string(key) : (used_.insert(key), resolved_[key] = fallback, fallback);
}

namespace {
// What is wrong with `name` as a name, or "".
std::string name_problem(const std::string& name) {
  constexpr std::size_t kLongest = 100;
  if (name.empty()) return "a name must not be empty";
  if (name.size() > kLongest)
    return "a name of " + std::to_string(name.size()) + " characters ('" + name.substr(0, 20) +
           "...'); give at most " + std::to_string(kLongest);
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (c == ',' || c == '"' || u < 0x20 || u == 0x7f)
      return "the name '" + (u < 0x20 || u == 0x7f ? std::string("...") : name) + "' has a " +
             (c == ','   ? std::string("comma")
              : c == '"' ? "double quote"
                         : "control character") +
             ", which would break the column names of reactions.csv; use letters, digits, "
             "'_', '-' or '.'";
  }
  if (name.front() == ' ' || name.back() == ' ')
    return "the name '" + name + "' starts or ends with a space; remove it";
  return "";
}
}  // namespace

std::string read_input_file(const std::string& file, const std::string& what) {
  namespace fs = std::filesystem;
  constexpr std::uintmax_t kLargest = 16u << 20;  // 16 MB
  std::error_code ec;
  if (fs::is_directory(file, ec)) {
    std::vector<std::string> yaml;
    for (const auto& e : fs::directory_iterator(file, ec))
      if (e.path().extension() == ".yaml" || e.path().extension() == ".yml")
        yaml.push_back(e.path().filename().string());
    std::sort(yaml.begin(), yaml.end());
    std::string listed;
    for (std::size_t i = 0; i < yaml.size() && i < 5; ++i) listed += (i ? ", " : "") + yaml[i];
    if (yaml.size() > 5) listed += ", ...";
    throw InputError(file + " is a folder, not " + what + " file; give the YAML file itself" +
                     (yaml.empty() ? std::string(" (this folder holds none)")
                                   : " (this folder holds " + listed + ")"));
  }
  if (!fs::exists(file, ec))
    throw InputError("no such file: " + file + " (" + what + " file was expected); check the path");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (!ec && size > kLargest)
    throw InputError(file + " has " + std::to_string(size) + " bytes; " + what +
                     " files are at most 16 MB (is it the right file?)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot open " + what + " file " + file + " (check its permissions)");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

namespace {
// Where a YAML text that failed to parse went wrong in ways yaml-cpp's messages do not say:
// a tab in a line's indentation, or a bracket of a flow collection that is never closed or is
// closed by the other kind (quoted strings and comments skipped). Empty when none is found.
std::string yaml_diagnosis(const std::string& text, const std::string& file) {
  int line = 1, column = 1;
  bool line_start = true;
  struct Open {
    char bracket;
    int line, column;
  };
  std::vector<Open> open;
  auto at = [&](int l, int c) {
    return SourceLocation{file, l, c}.str() + ": this is not valid YAML: ";
  };
  for (std::size_t i = 0; i < text.size(); ++i, ++column) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      column = 0;
      line_start = true;
      continue;
    }
    if (line_start && c == '\t')
      return at(line, column) + "a tab in this line's indentation: YAML indents with spaces only";
    if (c != ' ') line_start = false;
    if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) {  // a comment
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i, ++column;
    } else if (c == '"' || c == '\'') {  // a quoted scalar (on one line, as scenarios write them)
      while (i + 1 < text.size() && text[i + 1] != c && text[i + 1] != '\n') {
        if (c == '"' && text[i + 1] == '\\') ++i, ++column;
        ++i, ++column;
      }
      if (i + 1 < text.size() && text[i + 1] == c) ++i, ++column;
    } else if (c == '[' || c == '{') {
      open.push_back({c, line, column});
    } else if (c == ']' || c == '}') {
      const char want = c == ']' ? '[' : '{';
      if (open.empty())
        return at(line, column) + "a '" + std::string(1, c) + "' that closes nothing";
      if (open.back().bracket != want)
        return at(open.back().line, open.back().column) + "the '" +
               std::string(1, open.back().bracket) + "' opened here is closed by a '" +
               std::string(1, c) + "' at line " + std::to_string(line) + ", column " +
               std::to_string(column) + ": a '" + (open.back().bracket == '[' ? "]" : "}") +
               "' is missing";
      open.pop_back();
    }
  }
  if (!open.empty())
    return at(open.back().line, open.back().column) + "the '" +
           std::string(1, open.back().bracket) + "' opened here is never closed with a '" +
           (open.back().bracket == '[' ? "]" : "}") + "'";
  return "";
}
}  // namespace

namespace {
// Counts the documents of a YAML stream and keeps where the second begins; builds nothing.
class DocumentCounter : public YAML::EventHandler {
 public:
  int count = 0;
  YAML::Mark second;
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++count == 2) second = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};
}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::string& file) {
  try {
    // At most two documents are read, not YAML::LoadAll: yaml-cpp 0.7 (Debian 12's) loops in
    // LoadAll on some broken input, adding empty documents until memory runs out (a 6.6 kB
    // file took 24 GB; found by the fuzzer; the loop is jbeder/yaml-cpp pull request 1319).
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter documents;
    for (int k = 0; k < 2 && parser.HandleNextDocument(documents); ++k) {
    }
    if (documents.count > 1) {
      const bool marked = text.find("\n---") != std::string::npos || text.rfind("---", 0) == 0;
      throw InputError(
          SourceLocation{file, documents.second.line + 1, documents.second.column + 1},
          marked ? "a second YAML document begins here, at '---'; a file holds one "
                   "document: remove the '---' line or put the second in a file of its own"
                 : "this is not valid YAML: the parser cannot go on from here (check the "
                   "brackets, quotes and indentation before this point)");
    }
    return documents.count == 0 ? YAML::Node() : YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {  // yaml-cpp says only "bad file"
    throw InputError(SourceLocation{file, e.mark.line + 1, e.mark.column + 1},
                     "this YAML is nested more than " + std::to_string(e.depth()) +
                         " levels deep; a scenario needs a few");
  } catch (const YAML::Exception& e) {
    const std::string diagnosis = yaml_diagnosis(text, file);
    if (!diagnosis.empty()) throw InputError(diagnosis);
    std::string hint;
    if (e.msg.find("end of map not found") != std::string::npos)
      hint = " (check the indentation: the keys of one mapping start in one column)";
    else if (e.msg.find("illegal map value") != std::string::npos)
      hint =
          " (a ':' where no value may start, or a key longer than 1024 characters, which YAML "
          "does not allow)";
    throw InputError(SourceLocation{file, e.mark.line + 1, e.mark.column + 1},
                     "this is not valid YAML: " + e.msg + hint);
  }
}

std::string MapReader::name(const std::string& key) {
  const std::string v = string(key);
  const std::string problem = name_problem(v);
  if (!problem.empty()) fail(key, problem);
  return v;
}

std::string MapReader::choice(const std::string& key, const std::vector<std::string>& allowed,
                              const std::string& fallback) {
  const std::string v = string(key, fallback);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (std::size_t i = 0; i < allowed.size(); ++i) list += (i ? ", " : "") + allowed[i];
  const std::string nearest = nearest_name(v, allowed);
  fail(key, "'" + excerpt(v) + "' is not allowed; expected one of: " + list +
                (nearest.empty() ? "" : " (did you mean '" + nearest + "'?)"));
}

std::vector<double> MapReader::reals(const std::string& key, std::size_t length) {
  const YAML::Node v = node(key);
  if (!v.IsSequence()) fail(key, "expected a list of numbers such as [0, 1], got " + describe(v));
  std::vector<double> out;
  for (const auto& item : v) {
    double x = 0.0;
    if (!parse_real(item, x))
      throw InputError(
          location_of(item, file_),
          context_ + "." + key + ": expected a finite real number, got " + describe(item));
    out.push_back(x);
  }
  if (length && out.size() != length)
    fail(key, "expected " + std::to_string(length) + " numbers, got " + std::to_string(out.size()));
  YAML::Node r(YAML::NodeType::Sequence);
  for (double x : out) r.push_back(real_node(x));
  r.SetStyle(YAML::EmitterStyle::Flow);
  resolved_[key] = r;
  return out;
}

namespace {
const char* const kTimeFunctionForms =
    "a time function is a number, an expression in t such as \"0.002 * sin(2 * pi * 5 * t)\", "
    "a table {time: [0, 1], value: [0, 1]} or a ramp {half_cosine_ramp: 0.02, value: 1}";

TimeFunction read_time_function(const YAML::Node& v, const std::string& file,
                                const std::string& what) {
  if (v.IsScalar()) {
    double x = 0.0;
    if (parse_real(v, x)) return TimeFunction::constant(x);
    TimeFunction f;
    try {
      f = TimeFunction::expression(v.Scalar());
    } catch (const std::invalid_argument& e) {
      throw InputError(location_of(v, file),
                       what + ": " + e.what() + " (" + kTimeFunctionForms + ")");
    }
    if (!std::isfinite(f.value(0.0)))
      throw InputError(location_of(v, file),
                       what + ": the expression is " + shortest_real(f.value(0.0)) +
                           " at t = 0; it must be finite there (a value that is not finite "
                           "later stops the run at that step)");
    return f;
  }
  if (!v.IsMap())
    throw InputError(location_of(v, file), what + ": expected a time function, got " + describe(v) +
                                               "; " + kTimeFunctionForms);
  MapReader m(v, file, what);
  if (m.has("half_cosine_ramp")) {
    m.only({"half_cosine_ramp", "value"});
    const double duration = m.real("half_cosine_ramp");
    if (!(duration >= 0.0))
      m.fail("half_cosine_ramp", "the ramp's duration must be 0 (at once) or positive [s]");
    return TimeFunction::half_cosine_ramp(duration, m.real("value", 1.0));
  }
  if (m.has("time")) {
    m.only({"time", "value"});
    const std::vector<double> time = m.reals("time", 0);
    const std::string wrong = TimeTable::check_times(time);
    if (!wrong.empty()) m.fail("time", wrong);
    if (!m.has("value")) m.missing("value", "one value per time");
    const std::vector<double> value = m.reals("value", 0);
    if (value.size() != time.size())
      m.fail("value", "needs one value per entry of time (" + std::to_string(time.size()) +
                          "), got " + std::to_string(value.size()));
    return TimeFunction::table(time, value);
  }
  throw InputError(location_of(v, file), what + ": this mapping has neither time nor " +
                                             "half_cosine_ramp; " + kTimeFunctionForms);
}

YAML::Node time_function_node(const std::string& text) {
  YAML::Node n = YAML::Load(text);
  if (n.IsMap() || n.IsSequence()) n.SetStyle(YAML::EmitterStyle::Flow);  // and what it holds
  return n;
}
}  // namespace

TimeFunction MapReader::time_function(const std::string& key) {
  const TimeFunction f = read_time_function(node(key), file_, context_ + "." + key);
  resolved_[key] = time_function_node(format_time_function(f));
  return f;
}

std::vector<TimeFunction> MapReader::time_functions(const std::string& key, std::size_t length) {
  const YAML::Node v = node(key);
  if (!v.IsSequence())
    fail(key,
         "expected a list of time functions, one per component, such as [0, \"0.01 * t\"]; "
         "got " +
             describe(v));
  std::vector<TimeFunction> out;
  for (std::size_t k = 0; k < v.size(); ++k)
    out.push_back(
        read_time_function(v[k], file_, context_ + "." + key + "[" + std::to_string(k) + "]"));
  if (length && out.size() != length)
    fail(key, "expected " + std::to_string(length) + " time functions, got " +
                  std::to_string(out.size()));
  resolved_[key] = time_function_node(format_value(out));
  return out;
}

std::vector<std::string> MapReader::strings(const std::string& key) {
  const YAML::Node v = optional_node(key);
  std::vector<std::string> out;
  if (!v) {
    resolved_[key] = YAML::Node(YAML::NodeType::Sequence);
    return out;
  }
  if (v.IsScalar()) {
    out.push_back(v.Scalar());
  } else if (v.IsSequence()) {
    for (const auto& item : v) {
      if (!item.IsScalar())
        throw InputError(location_of(item, file_), context_ + "." + key + ": expected a string");
      out.push_back(item.Scalar());
    }
  } else {
    fail(key, "expected a list of strings, got " + describe(v));
  }
  YAML::Node r(YAML::NodeType::Sequence);
  for (const auto& s : out) r.push_back(s);
  r.SetStyle(YAML::EmitterStyle::Flow);
  resolved_[key] = r;
  return out;
}

std::vector<std::string> MapReader::unused_keys() const {
  std::vector<std::string> keys;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!used_.count(key)) keys.push_back(key);
  }
  return keys;
}

void MapReader::only(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) unknown(kv.first, allowed);
  }
}

void MapReader::unknown(const YAML::Node& key_node, const std::vector<std::string>& allowed) const {
  const std::string key = key_node.IsScalar() ? key_node.Scalar() : std::string();
  std::string list;
  for (std::size_t i = 0; i < allowed.size(); ++i) list += (i ? ", " : "") + allowed[i];
  const std::string nearest = nearest_name(key, allowed);
  throw InputError(location_of(key_node, file_),
                   context_ + ": unknown key '" + excerpt(key) + "'" +
                       (nearest.empty() ? "." : "; did you mean '" + nearest + "'?") +
                       " Allowed keys: " + list);
}

void MapReader::finish(const std::vector<std::string>& allowed_in) const {
  std::vector<std::string> allowed = allowed_in;
  if (allowed.empty()) allowed.assign(used_.begin(), used_.end());
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!used_.count(key)) unknown(kv.first, allowed);
  }
}

namespace {

bool exists_in(const ParameterSpec& spec, int dimension) {
  return spec.dimension == 0 || dimension == 0 || spec.dimension == dimension;
}

// The keys of `block` that the schema does not name (or names for the other dimension): an
// error naming the nearest key, before anything is read, so that a misspelt key is never
// reported as a missing one.
void refuse_unknown_keys(MapReader& block, const Schema& schema, const BlockReading& how) {
  std::vector<std::string> names;
  for (const auto& s : schema.specs())
    if (exists_in(s, how.dimension)) names.push_back(s.name);
  for (const std::string& key : block.unused_keys()) {
    const ParameterSpec* spec = schema.find(key);
    if (spec && !exists_in(*spec, how.dimension))
      block.fail(key, "exists in " + std::to_string(spec->dimension) + "-D only; this is a " +
                          std::to_string(how.dimension) + "-D scenario");
    if (spec || how.other_keys) continue;
    // keys of earlier versions, with what replaced them
    static const std::pair<const char*, const char*> replaced[] = {
        {"ramp_time", "amplitude: {half_cosine_ramp: T}"},
        {"table_time", "velocity: [{time: [...], value: [...]}, 0] (one time function per axis)"},
        {"table_velocity_x", "velocity: [{time: [...], value: [...]}, 0]"},
        {"table_velocity_y", "velocity: [0, {time: [...], value: [...]}]"},
        {"table_velocity_z", "velocity: [0, 0, {time: [...], value: [...]}]"},
        {"table", "drive: {velocity_x: {time: [...], value: [...]}, ...}"}};
    for (const auto& [old_key, now] : replaced)
      if (key == old_key &&
          (schema.find("amplitude") || schema.find("velocity") || schema.find("drive")))
        block.fail(key, std::string("was replaced by ") + now +
                            " (docs/scenario-reference.md, \"Time functions\")");
    if (how.plugin.empty()) block.only(names);  // at the key, with the nearest and the list
    const std::string nearest = nearest_name(key, names);
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i) list += (i ? ", " : "") + names[i];
    throw InputError(block.where(key),
                     block.context() + ": " + how.plugin + " has no parameter '" + key + "'" +
                         (nearest.empty() ? "" : "; did you mean '" + nearest + "'?") +
                         " Its parameters: " + (list.empty() ? "none" : list) +
                         " (see `tsuchi plugins`)");
  }
}

// A key group given wrongly: none of an exactly-one group, or two of any.
void check_groups(MapReader& block, const Schema& schema, int dimension) {
  for (const Schema::KeyGroup& g : schema.groups()) {
    std::vector<std::string> valid, given;
    for (const std::string& name : g.names) {
      const ParameterSpec* spec = schema.find(name);
      if (spec && !exists_in(*spec, dimension)) continue;
      valid.push_back(name);
      if (block.has(name)) given.push_back(name);
    }
    std::string list;
    for (std::size_t k = 0; k < valid.size(); ++k)
      list += (k == 0 ? "" : k + 1 == valid.size() ? " or " : ", ") + valid[k];
    if (g.required && given.empty())
      throw InputError(block.where(),
                       block.context() + ": give one of " + list + " (" + g.doc + ")");
    if (given.size() > 1)
      block.fail(given[1], (valid.size() == 2 ? "give either " + list + ", not both"
                                              : "give only one of " + list + ", not both " +
                                                    given[0] + " and " + given[1]) +
                               " (" + g.doc + ")");
  }
}

// Dim numbers or expressions of x, y, z, as given.
std::vector<Expression> read_expressions(MapReader& block, const ParameterSpec& spec,
                                         std::size_t length) {
  const YAML::Node v = block.node(spec.name);
  const std::string unit = spec.unit.empty() ? "" : " [" + spec.unit + "]";
  if (!v.IsSequence() || (length && v.size() != length))
    block.fail(spec.name, "expected " + std::to_string(length) +
                              " components, numbers or expressions of x, y, z" + unit);
  std::vector<Expression> out;
  YAML::Node resolved(YAML::NodeType::Sequence);
  resolved.SetStyle(YAML::EmitterStyle::Flow);
  for (const auto& c : v) {
    if (!c.IsScalar())
      throw InputError(location_of(c, block.file()),
                       block.context() + "." + spec.name + ": expected a number or an expression");
    try {
      out.push_back(Expression::parse(c.Scalar()));
    } catch (const std::invalid_argument& e) {
      throw InputError(location_of(c, block.file()),
                       block.context() + "." + spec.name + ": " + e.what());
    }
    double x = 0.0;
    if (parse_real(c, x))
      resolved.push_back(real_node(x));
    else
      resolved.push_back(c.Scalar());
  }
  block.resolved()[spec.name] = resolved;
  return out;
}

// A list of [x, y] points, held flat.
std::vector<double> read_points(MapReader& block, const ParameterSpec& spec) {
  const YAML::Node vs = block.node(spec.name);
  if (!vs.IsSequence() || vs.size() < 3)
    block.fail(spec.name, "expected a list of at least three [x, y] points");
  std::vector<double> out;
  YAML::Node resolved(YAML::NodeType::Sequence);
  const std::string what = block.context() + "." + spec.name;
  for (const auto& v : vs) {
    if (!v.IsSequence() || v.size() != 2)
      throw InputError(location_of(v, block.file()), what + ": expected [x, y]");
    YAML::Node point(YAML::NodeType::Sequence);
    for (int d = 0; d < 2; ++d) {
      out.push_back(as_real(v[d], block.file(), what));
      point.push_back(real_node(out.back()));
    }
    point.SetStyle(YAML::EmitterStyle::Flow);
    resolved.push_back(point);
  }
  block.resolved()[spec.name] = resolved;
  return out;
}

}  // namespace

ParameterSet read_block(MapReader& block, const Schema& schema, const BlockReading& how) {
  ParameterSet set;
  set.block_location = block.where();
  set.dimension = how.dimension;
  const int dimension = how.dimension;
  refuse_unknown_keys(block, schema, how);
  check_groups(block, schema, dimension);
  for (const ParameterSpec& spec : schema.specs()) {
    if (!exists_in(spec, dimension)) continue;
    const std::string unit = spec.unit.empty() || spec.unit == "1" ? "" : " [" + spec.unit + "]";
    if (spec.loads_code && !how.allow_code && block.has(spec.name))
      throw InputError(block.where(spec.name),
                       block.context() + ": " + how.plugin +
                           " would load and run the library that '" + spec.name +
                           "' names; --no-scenario-plugins refuses the code a scenario brings "
                           "(leave the option out to run it, once you trust the library)");
    const bool nested = spec.type == ParamType::block || spec.type == ParamType::block_list ||
                        spec.type == ParamType::plugin || spec.type == ParamType::plugin_list;
    if (!block.has(spec.name)) {
      if (spec.optional || nested) continue;  // a nested block: the owner's to fill or ask for
      if (!spec.default_value) {
        if (how.plugin.empty()) block.missing(spec.name, spec.doc + unit);
        throw InputError(block.where(), block.context() + ": " + how.plugin + " needs parameter '" +
                                            spec.name + "'" + unit + ": " + spec.doc);
      }
      ParamValue v = *spec.default_value;
      if (auto* functions = std::get_if<std::vector<TimeFunction>>(&v))
        if (spec.list_length < 0 && functions->size() == 1)
          functions->assign(dimension, functions->front());
      if (auto* list = std::get_if<std::vector<double>>(&v)) {
        if (spec.list_length < 0 && list->size() == 1) list->assign(dimension, list->front());
        const std::size_t want = spec.list_length < 0 ? dimension : spec.list_length;
        if (spec.list_length != 0 && list->size() != want)
          throw InputError(block.where(), how.plugin + ": the default of '" + spec.name +
                                              "' has the wrong length (a bug in the plugin)");
      }
      set.set(spec.name, v, block.where());
      block.mark_used(spec.name);
      block.resolved()[spec.name] = time_function_node(format_value(v));
      continue;
    }
    if (nested) {  // read by the block's owner, with spec.nested
      block.mark_used(spec.name);
      continue;
    }
    const std::string range = spec.range_str();
    auto check_range = [&](double x) {
      const bool low = spec.min_inclusive ? x >= spec.min : x > spec.min;
      const bool high = spec.max_inclusive ? x <= spec.max : x < spec.max;
      if (!low || !high || std::isnan(x)) {
        std::ostringstream m;
        m.precision(15);
        m << "value " << x << " is out of range; " << spec.name << unit << " must be in " << range
          << " (" << spec.doc << ")";
        block.fail(spec.name, m.str());
      }
    };
    // a number, a table's values or a ramp's final value (an expression is not checked)
    auto check_time_function_range = [&](const TimeFunction& f) {
      if (f.kind() == TimeFunction::Kind::table)
        for (double x : f.table_value()) check_range(x);
      else if (f.kind() != TimeFunction::Kind::expression)
        check_range(f.constant_value());
    };
    // of a list: -1 is the problem's dimension, 0 any
    const std::size_t length = spec.list_length < 0 ? static_cast<std::size_t>(dimension)
                                                    : static_cast<std::size_t>(spec.list_length);
    switch (spec.type) {
      case ParamType::real: {
        const double x = block.real(spec.name);
        check_range(x);
        set.set(spec.name, x, block.where(spec.name));
        break;
      }
      case ParamType::integer: {
        const long x = block.integer(spec.name);
        check_range(static_cast<double>(x));
        set.set(spec.name, x, block.where(spec.name));
        break;
      }
      case ParamType::boolean: {
        const YAML::Node v = block.node(spec.name);
        bool b = false;
        if (!parse_bool(v, b)) block.fail(spec.name, "expected true or false, got " + describe(v));
        block.resolved()[spec.name] = b;
        set.set(spec.name, b, block.where(spec.name));
        break;
      }
      case ParamType::string: {
        std::string s;
        if (!spec.choices.empty())
          s = block.choice(
              spec.name, spec.choices,
              std::get<std::string>(spec.default_value.value_or(ParamValue(spec.choices.front()))));
        else if (spec.names_something)
          s = block.name(spec.name);
        else
          s = block.string(spec.name);
        set.set(spec.name, s, block.where(spec.name));
        break;
      }
      case ParamType::real_list: {
        const std::vector<double> list = block.reals(spec.name, length);
        for (double x : list) check_range(x);
        set.set(spec.name, list, block.where(spec.name));
        break;
      }
      case ParamType::time_function: {
        const TimeFunction f = block.time_function(spec.name);
        check_time_function_range(f);
        set.set(spec.name, f, block.where(spec.name));
        break;
      }
      case ParamType::time_function_list: {
        const std::vector<TimeFunction> list = block.time_functions(spec.name, length);
        for (const TimeFunction& f : list) check_time_function_range(f);
        set.set(spec.name, list, block.where(spec.name));
        break;
      }
      case ParamType::string_list: {
        const std::vector<std::string> list = block.strings(spec.name);
        if (length && list.size() != length)
          block.fail(spec.name, "expected " + std::to_string(length) + " names, got " +
                                    std::to_string(list.size()) + " (" + spec.doc + ")");
        set.set(spec.name, list, block.where(spec.name));
        break;
      }
      case ParamType::expression_list:
        set.set(spec.name, read_expressions(block, spec, length), block.where(spec.name));
        break;
      case ParamType::rotation: {
        // 2-D: about z, a number; 3-D: a vector
        const std::vector<double> w =
            dimension == 2 ? std::vector<double>{block.real(spec.name)} : block.reals(spec.name, 3);
        for (double x : w) check_range(x);
        set.set(spec.name, w, block.where(spec.name));
        break;
      }
      case ParamType::points:
        set.set(spec.name, read_points(block, spec), block.where(spec.name));
        break;
      case ParamType::block:
      case ParamType::block_list:
      case ParamType::plugin:
      case ParamType::plugin_list:
        break;  // read by the owner (above)
    }
  }
  return set;
}

ParameterSet read_parameters(MapReader& block, const Schema& schema, int dimension,
                             const std::string& plugin, bool allow_code) {
  BlockReading how;
  how.dimension = dimension;
  how.plugin = plugin;
  how.allow_code = allow_code;
  return read_block(block, schema, how);
}

}  // namespace tsuchi
