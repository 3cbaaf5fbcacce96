#include "aimpc/config/yaml_config.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace aimpc::config {

namespace detail {

struct DocumentState {
  std::string file;
  YAML::Node root;
  std::unordered_set<std::string> used;  // key paths read
  // Keys each map (by key path) was asked for, in first-request order; for "did you mean".
  std::unordered_map<std::string, std::vector<std::string>> requested;
  ConfigWriter effective;
};

}  // namespace detail

namespace {

constexpr int kMaxDepth = 64;
constexpr double kInf = std::numeric_limits<double>::infinity();

int lineOf(const YAML::Node& node) {
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : 0;
}

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string describe(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a sequence";
  return "null";
}

std::string formatBound(double x) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, result.ptr);
}

// YAML / C number syntax; non-finite values are returned (and rejected by the caller).
std::optional<double> parseNumber(std::string_view text) {
  if (text == ".nan" || text == ".NaN" || text == ".NAN")
    return std::numeric_limits<double>::quiet_NaN();
  bool negative = false;
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
    negative = text.front() == '-';
    text.remove_prefix(1);
  }
  if (text == ".inf" || text == ".Inf" || text == ".INF") return negative ? -kInf : kInf;
  if (text.empty() || text.front() == '+' || text.front() == '-') return std::nullopt;
  double x = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (end != text.data() + text.size()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) {
    x = std::strtod(std::string(text).c_str(), nullptr);  // +-HUGE_VAL or the denormal / zero
  } else if (ec != std::errc()) {
    return std::nullopt;
  }
  return negative ? -x : x;
}

enum class IntegerParse { kOk, kNotInteger, kOverflow };

IntegerParse parseInteger(std::string_view text, long long& x) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty() || text.front() == '+') return IntegerParse::kNotInteger;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (end != text.data() + text.size()) return IntegerParse::kNotInteger;
  if (ec == std::errc::result_out_of_range) return IntegerParse::kOverflow;
  return ec == std::errc() ? IntegerParse::kOk : IntegerParse::kNotInteger;
}

// Optimal string alignment distance (Levenshtein plus adjacent transpositions).
int editDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<int>> d(a.size() + 1, std::vector<int>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i)
    d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= b.size(); ++j)
    d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// Where a value sits, for error messages.
struct Where {
  const std::string& file;
  std::string path;
  int line;

  [[noreturn]] void fail(const std::string& message) const {
    throw ConfigError(file, line, path, message);
  }
  Where element(const YAML::Node& item, std::size_t i) const {
    const int item_line = lineOf(item);
    return {file, indexed(path, i), item_line > 0 ? item_line : line};
  }
};

double toNumber(const YAML::Node& value, const Where& where, const Range& range) {
  const std::optional<double> x =
      value.IsScalar() ? parseNumber(value.Scalar()) : std::optional<double>();
  if (!x) where.fail("expected a number, got " + describe(value));
  if (!std::isfinite(*x)) where.fail("must be finite");
  if (!range.contains(*x)) where.fail("must be " + range.describe() + ", got " + value.Scalar());
  return *x;
}

int toInteger(const YAML::Node& value, const Where& where, int min, int max) {
  long long x = 0;
  const IntegerParse parse =
      value.IsScalar() ? parseInteger(value.Scalar(), x) : IntegerParse::kNotInteger;
  if (parse == IntegerParse::kNotInteger) where.fail("expected an integer, got " + describe(value));
  if (parse == IntegerParse::kOverflow || x < min || x > max) {
    Range range{.min = min == INT_MIN ? -kInf : min, .max = max == INT_MAX ? kInf : max};
    if (std::isinf(range.min) && std::isinf(range.max)) range = inRange(INT_MIN, INT_MAX);
    where.fail("must be " + range.describe() + ", got " + value.Scalar());
  }
  return static_cast<int>(x);
}

bool toBoolean(const YAML::Node& value, const Where& where) {
  if (value.IsScalar() && value.Scalar() == "true") return true;
  if (value.IsScalar() && value.Scalar() == "false") return false;
  where.fail("expected true or false, got " + describe(value));
}

std::string toString(const YAML::Node& value, const Where& where) {
  if (!value.IsScalar()) where.fail("expected a string, got " + describe(value));
  return value.Scalar();
}

std::string toChoice(const YAML::Node& value, const Where& where,
                     const std::vector<std::string>& options) {
  std::string text = toString(value, where);
  if (std::find(options.begin(), options.end(), text) != options.end()) return text;
  std::string list;
  for (const std::string& option : options)
    list += (list.empty() ? "" : ", ") + option;
  where.fail("must be one of " + list + ", got '" + text + "'");
}

template <class T, class Element>
std::vector<T> toSequence(const YAML::Node& value, const Where& where, int size,
                          const std::string& noun, Element element) {
  if (!value.IsSequence()) where.fail("expected a sequence, got " + describe(value));
  if (size >= 0 && value.size() != static_cast<std::size_t>(size))
    where.fail("expected " + std::to_string(size) + " " + noun + (size == 1 ? "" : "s") + ", got " +
               std::to_string(value.size()));
  std::vector<T> out;
  std::size_t i = 0;
  for (const YAML::Node& item : value)
    out.push_back(element(item, where.element(item, i++)));
  return out;
}

void checkKey(std::string_view key) {
  if (key.empty() || key.find_first_of(".[]") != std::string_view::npos)
    throw std::invalid_argument("YamlNode: invalid key '" + std::string(key) +
                                "' (must be non-empty, without '.', '[' or ']')");
}

// Structural checks of the loaded tree (unique scalar keys, bounded depth).
void validate(const std::string& file, const YAML::Node& node, const std::string& path, int line,
              int depth) {
  if (depth > kMaxDepth)
    throw ConfigError(file, line, path, "nesting deeper than 64 levels (recursive alias?)");
  if (node.IsMap()) {
    std::unordered_map<std::string, int> seen;  // key -> line
    for (const auto& entry : node) {
      const int key_line = lineOf(entry.first);
      if (!entry.first.IsScalar())
        throw ConfigError(file, key_line, path,
                          "expected a scalar key, got " + describe(entry.first));
      const std::string& key = entry.first.Scalar();
      if (key.empty()) throw ConfigError(file, key_line, path, "empty key");
      const std::string key_path = join(path, key);
      if (key.find_first_of(".[]") != std::string::npos)
        throw ConfigError(file, key_line, key_path, "key must not contain '.', '[' or ']'");
      const auto [first, inserted] = seen.emplace(key, key_line);
      if (!inserted)
        throw ConfigError(file, key_line, key_path,
                          "duplicate key (first at line " + std::to_string(first->second) + ")");
      validate(file, entry.second, key_path, key_line, depth + 1);
    }
  } else if (node.IsSequence()) {
    std::size_t i = 0;
    for (const YAML::Node& item : node) {
      const int item_line = lineOf(item);
      validate(file, item, indexed(path, i++), item_line > 0 ? item_line : line, depth + 1);
    }
  }
}

void checkUnknown(const detail::DocumentState& state, const YAML::Node& map,
                  const std::string& path) {
  for (const auto& entry : map) {
    const std::string& key = entry.first.Scalar();
    const std::string key_path = join(path, key);
    if (!state.used.contains(key_path)) {
      std::string message = "unknown key";
      if (const auto it = state.requested.find(path); it != state.requested.end()) {
        int best = 3;
        for (const std::string& candidate : it->second) {
          const int distance = editDistance(key, candidate);
          if (distance > 0 && distance < best) {
            best = distance;
            message = "unknown key (did you mean '" + candidate + "'?)";
          }
        }
      }
      throw ConfigError(state.file, lineOf(entry.first), key_path, message);
    }
    if (entry.second.IsMap()) {
      checkUnknown(state, entry.second, key_path);
    } else if (entry.second.IsSequence()) {
      std::size_t i = 0;
      for (const YAML::Node& item : entry.second) {
        if (item.IsMap()) checkUnknown(state, item, indexed(key_path, i));
        ++i;
      }
    }
  }
}

}  // namespace

// ---- ConfigError, Range ----

ConfigError::ConfigError(std::string file, int line, std::string key_path, std::string message)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         (key_path.empty() ? std::string() : key_path + ": ") + message),
      file_(std::move(file)),
      line_(line),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

bool Range::contains(double x) const {
  return (min_inclusive ? x >= min : x > min) && (max_inclusive ? x <= max : x < max);
}

std::string Range::describe() const {
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max)
    return std::string("in ") + (min_inclusive ? "[" : "(") + formatBound(min) + ", " +
           formatBound(max) + (max_inclusive ? "]" : ")");
  if (has_min) return (min_inclusive ? ">= " : "> ") + formatBound(min);
  if (has_max) return (max_inclusive ? "<= " : "< ") + formatBound(max);
  return "finite";
}

// ---- YamlNode ----

YamlNode::YamlNode(std::shared_ptr<detail::DocumentState> state, YAML::Node map, std::string path,
                   int line)
    : state_(std::move(state)), map_(std::move(map)), path_(std::move(path)), line_(line) {}

const std::string& YamlNode::file() const {
  return state_->file;
}

std::string YamlNode::pathOf(std::string_view key) const {
  return join(path_, key);
}

std::optional<YamlNode::Entry> YamlNode::find(std::string_view key) const {
  checkKey(key);
  std::vector<std::string>& requested = state_->requested[path_];
  if (std::find(requested.begin(), requested.end(), key) == requested.end())
    requested.emplace_back(key);
  for (const auto& entry : map_)
    if (entry.first.Scalar() == key) return Entry{entry.first, entry.second};
  return std::nullopt;
}

std::optional<YamlNode::Entry> YamlNode::lookup(std::string_view key) const {
  std::optional<Entry> entry = find(key);
  if (entry) state_->used.insert(pathOf(key));
  return entry;
}

YamlNode::Entry YamlNode::require(std::string_view key) const {
  std::optional<Entry> entry = lookup(key);
  if (!entry) throw ConfigError(state_->file, line_, pathOf(key), "missing key");
  return *entry;
}

bool YamlNode::has(std::string_view key) const {
  return find(key).has_value();
}

std::vector<std::string> YamlNode::keys() const {
  std::vector<std::string> out;
  for (const auto& entry : map_)
    out.push_back(entry.first.Scalar());
  return out;
}

double YamlNode::number(std::string_view key, const Range& range) const {
  const Entry entry = require(key);
  const Where where{state_->file, pathOf(key), lineOf(entry.first)};
  const double x = toNumber(entry.second, where, range);
  state_->effective.setNumber(where.path, x);
  return x;
}

double YamlNode::numberOr(std::string_view key, double fallback, const Range& range) const {
  const std::optional<Entry> entry = lookup(key);
  const Where where{state_->file, pathOf(key), entry ? lineOf(entry->first) : line_};
  const double x = entry ? toNumber(entry->second, where, range) : fallback;
  state_->effective.setNumber(where.path, x);
  return x;
}

int YamlNode::integer(std::string_view key, int min, int max) const {
  const Entry entry = require(key);
  const Where where{state_->file, pathOf(key), lineOf(entry.first)};
  const int x = toInteger(entry.second, where, min, max);
  state_->effective.setInteger(where.path, x);
  return x;
}

int YamlNode::integerOr(std::string_view key, int fallback, int min, int max) const {
  const std::optional<Entry> entry = lookup(key);
  const Where where{state_->file, pathOf(key), entry ? lineOf(entry->first) : line_};
  const int x = entry ? toInteger(entry->second, where, min, max) : fallback;
  state_->effective.setInteger(where.path, x);
  return x;
}

bool YamlNode::boolean(std::string_view key) const {
  const Entry entry = require(key);
  const Where where{state_->file, pathOf(key), lineOf(entry.first)};
  const bool x = toBoolean(entry.second, where);
  state_->effective.setBoolean(where.path, x);
  return x;
}

bool YamlNode::booleanOr(std::string_view key, bool fallback) const {
  const std::optional<Entry> entry = lookup(key);
  const Where where{state_->file, pathOf(key), entry ? lineOf(entry->first) : line_};
  const bool x = entry ? toBoolean(entry->second, where) : fallback;
  state_->effective.setBoolean(where.path, x);
  return x;
}

std::string YamlNode::string(std::string_view key) const {
  const Entry entry = require(key);
  const Where where{state_->file, pathOf(key), lineOf(entry.first)};
  std::string x = toString(entry.second, where);
  state_->effective.setString(where.path, x);
  return x;
}

std::string YamlNode::stringOr(std::string_view key, std::string fallback) const {
  const std::optional<Entry> entry = lookup(key);
  const Where where{state_->file, pathOf(key), entry ? lineOf(entry->first) : line_};
  std::string x = entry ? toString(entry->second, where) : std::move(fallback);
  state_->effective.setString(where.path, x);
  return x;
}

std::string YamlNode::choice(std::string_view key, const std::vector<std::string>& options) const {
  const Entry entry = require(key);
  const Where where{state_->file, pathOf(key), lineOf(entry.first)};
  std::string x = toChoice(entry.second, where, options);
  state_->effective.setString(where.path, x);
  return x;
}

std::string YamlNode::choiceOr(std::string_view key, std::string fallback,
                               const std::vector<std::string>& options) const {
  const std::optional<Entry> entry = lookup(key);
  const Where where{state_->file, pathOf(key), entry ? lineOf(entry->first) : line_};
  std::string x = entry ? toChoice(entry->second, where, options) : std::move(fallback);
  state_->effective.setString(where.path, x);
  return x;
}

std::vector<double> YamlNode::numbers(std::string_view key, int size, const Range& range) const {
  const Entry entry = require(key);
  const Where where{state_->file, pathOf(key), lineOf(entry.first)};
  std::vector<double> x = toSequence<double>(
      entry.second, where, size, "number",
      [&](const YAML::Node& item, const Where& at) { return toNumber(item, at, range); });
  state_->effective.setNumbers(where.path, x);
  return x;
}

std::vector<double> YamlNode::numbersOr(std::string_view key, std::vector<double> fallback,
                                        int size, const Range& range) const {
  if (has(key)) return numbers(key, size, range);
  state_->effective.setNumbers(pathOf(key), fallback);
  return fallback;
}

std::vector<std::string> YamlNode::strings(std::string_view key, int size) const {
  const Entry entry = require(key);
  const Where where{state_->file, pathOf(key), lineOf(entry.first)};
  std::vector<std::string> x =
      toSequence<std::string>(entry.second, where, size, "string", toString);
  state_->effective.setStrings(where.path, x);
  return x;
}

YamlNode YamlNode::child(std::string_view key) const {
  const Entry entry = require(key);
  const Where where{state_->file, pathOf(key), lineOf(entry.first)};
  if (!entry.second.IsMap()) where.fail("expected a map, got " + describe(entry.second));
  state_->effective.setMap(where.path);
  return YamlNode(state_, entry.second, where.path, where.line);
}

YamlNode YamlNode::optionalChild(std::string_view key) const {
  if (has(key)) return child(key);
  state_->effective.setMap(pathOf(key));
  return YamlNode(state_, YAML::Node(YAML::NodeType::Map), pathOf(key), line_);
}

std::vector<YamlNode> YamlNode::list(std::string_view key) const {
  const Entry entry = require(key);
  const Where where{state_->file, pathOf(key), lineOf(entry.first)};
  if (!entry.second.IsSequence()) where.fail("expected a sequence, got " + describe(entry.second));
  std::vector<YamlNode> items;
  std::size_t i = 0;
  for (const YAML::Node& item : entry.second) {
    const Where at = where.element(item, i++);
    if (!item.IsMap()) at.fail("expected a map, got " + describe(item));
    items.push_back(YamlNode(state_, item, at.path, at.line));
  }
  state_->effective.setList(where.path, static_cast<int>(items.size()));
  return items;
}

void YamlNode::finish() const {
  checkUnknown(*state_, map_, path_);
}

void YamlNode::fail(std::string_view key, const std::string& message) const {
  if (key.empty()) throw ConfigError(state_->file, line_, path_, message);
  const std::optional<Entry> entry = find(key);
  throw ConfigError(state_->file, entry ? lineOf(entry->first) : line_, pathOf(key), message);
}

// ---- YamlDocument, loading ----

YamlDocument::YamlDocument(std::shared_ptr<detail::DocumentState> state)
    : state_(std::move(state)) {}

YamlNode YamlDocument::root() const {
  return YamlNode(state_, state_->root, "", 0);
}

const std::string& YamlDocument::file() const {
  return state_->file;
}

const ConfigWriter& YamlDocument::effective() const {
  return state_->effective;
}

namespace {

void assign(YAML::Node root, const std::string& assignment, const std::string& file_name) {
  const auto fail = [&](const std::string& what) {
    throw ConfigError(file_name, 0, "--set", what);
  };
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size())
    fail("expected key.path=value, got '" + assignment + "'");
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    fail("'" + assignment + "': invalid YAML value: " + e.msg);
  }
  YAML::Node node = root;
  size_t start = 0;
  for (;;) {
    const size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
    if (key.empty()) fail("expected key.path=value, got '" + assignment + "'");
    if (dot == std::string::npos) {
      node.remove(key);  // a new key node: no line of the file's value is blamed for it
      node[key] = value;
      return;
    }
    if (!node[key]) node[key] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = node[key];
    if (!next.IsMap()) fail("'" + path.substr(0, dot) + "' is not a map");
    node.reset(next);
    start = dot + 1;
  }
}

}  // namespace

YamlDocument loadYamlFile(const std::string& path, const std::vector<std::string>& assignments) {
  const YamlDocument doc = loadYamlFile(path);
  YAML::Node root = doc.state_->root;
  for (const std::string& a : assignments)
    assign(root, a, path);
  validate(path, root, "", 0, 0);
  return doc;
}

YamlDocument loadYamlString(const std::string& text, const std::string& file_name) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                      "invalid YAML: " + e.msg);
  }
  if (documents.size() > 1)
    throw ConfigError(file_name, lineOf(documents[1]), "", "expected a single YAML document");
  YAML::Node root =
      documents.empty() || documents[0].IsNull() ? YAML::Node(YAML::NodeType::Map) : documents[0];
  if (!root.IsMap())
    throw ConfigError(file_name, lineOf(root), "",
                      "expected a map at the top level, got " + describe(root));
  validate(file_name, root, "", 0, 0);
  auto state = std::make_shared<detail::DocumentState>();
  state->file = file_name;
  state->root = root;
  return YamlDocument(std::move(state));
}

YamlDocument loadYamlFile(const std::string& path) {
  std::error_code error;
  std::ifstream in;
  if (std::filesystem::is_regular_file(path, error)) in.open(path, std::ios::binary);
  if (!in.is_open()) throw ConfigError(path, 0, "", "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path, 0, "", "cannot read file");
  return loadYamlString(text.str(), path);
}

std::string effectiveYaml(const YamlDocument& doc) {
  return doc.effective().toYaml();
}

}  // namespace aimpc::config
