#include "aimpc/config/yaml_config.h"

#include <yaml-cpp/eventhandler.h>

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

constexpr int kMaxListedErrors = 100;

struct DocumentState {
  std::string file;
  YAML::Node root;
  std::unordered_set<std::string> used;  // key paths read
  // Keys each map (by key path) was asked for, in first-request order; for "did you mean".
  std::unordered_map<std::string, std::vector<std::string>> requested;
  ConfigWriter effective;
  int collecting = 0;                     // ErrorCollectors alive
  std::vector<ConfigError> errors;        // recorded while collecting
  std::unordered_set<std::string> texts;  // their what()
  int unlisted = 0;                       // errors beyond kMaxListedErrors

  // Outside a collector: throws `error`. Inside: records it (once; the same text again, e.g. an
  // unknown key seen by the finish() of a map and of its parent, is dropped).
  void report(const ConfigError& error) {
    if (collecting == 0) throw error;
    if (!texts.insert(error.what()).second) return;
    if (static_cast<int>(errors.size()) < kMaxListedErrors) {
      errors.push_back(error);
    } else {
      ++unlisted;
    }
  }
  void clearErrors() {
    errors.clear();
    texts.clear();
    unlisted = 0;
  }
  // Every error recorded, the ones beyond the limit counted in a last line.
  std::vector<ConfigError> recorded() const {
    std::vector<ConfigError> out = errors;
    if (unlisted > 0)
      out.emplace_back(file, 0, "", "and " + std::to_string(unlisted) + " more errors");
    return out;
  }
};

}  // namespace detail

namespace {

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

// A quoted scalar ("9.0", '9') has yaml-cpp's non-specific tag "!"; !!str is explicit.
bool isString(const YAML::Node& node) {
  return node.IsScalar() && (node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str");
}

// What a value is when it is not a number, an integer or a boolean.
std::string describeString(const YAML::Node& node) {
  return node.Tag() == "!" ? "the quoted string \"" + node.Scalar() + "\""
                           : "the string '" + node.Scalar() + "' (tagged !!str)";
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
  if (isString(value)) where.fail("expected a number, got " + describeString(value));
  const std::optional<double> x =
      value.IsScalar() ? parseNumber(value.Scalar()) : std::optional<double>();
  if (!x) where.fail("expected a number, got " + describe(value));
  if (!std::isfinite(*x)) where.fail("must be finite");
  if (!range.contains(*x)) where.fail("must be " + range.describe() + ", got " + value.Scalar());
  return *x;
}

int toInteger(const YAML::Node& value, const Where& where, int min, int max) {
  if (isString(value)) where.fail("expected an integer, got " + describeString(value));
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
  if (isString(value)) where.fail("expected true or false, got " + describeString(value));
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

// Placeholders returned after a recorded error: a value the range accepts.
double inside(const Range& r) {
  const bool has_min = std::isfinite(r.min), has_max = std::isfinite(r.max);
  if (has_min && has_max) return 0.5 * (r.min + r.max);
  if (has_min) return r.min + 1.0;
  if (has_max) return r.max - 1.0;
  return 0.0;
}

int inside(int min, int max) {
  return std::clamp(0, min, max);
}

// One ConfigError of several: unknown keys first (a misspelled key explains the "missing key"
// of the right one), then by line, errors without a line last; stable otherwise.
ConfigError combine(std::vector<ConfigError> errors) {
  const auto rank = [](const ConfigError& e) {
    return std::pair(e.message().starts_with("unknown key") ? 0 : 1,
                     e.line() > 0 ? e.line() : INT_MAX);
  };
  std::stable_sort(errors.begin(), errors.end(),
                   [&](const ConfigError& a, const ConfigError& b) { return rank(a) < rank(b); });
  if (errors.size() == 1) return errors.front();
  return ConfigError(std::move(errors));
}

// Counts the nodes of the text as it is parsed, each alias as the size of the node it repeats,
// so that an alias bomb (a: &a [x, x, ...], b: &b [*a, *a, ...], ... nine levels: 9^9 nodes in
// a few lines) is refused before anything walks the tree it expands to. An alias of a node still
// open (a recursive alias) counts 1; validate() refuses its infinite depth.
class LoadLimits : public YAML::EventHandler {
 public:
  explicit LoadLimits(const std::string& file) : file_(file) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string&) override {
    leaf(mark, anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (++aliases_ > kMaxYamlAliases)
      fail(mark, "more than " + std::to_string(kMaxYamlAliases) + " aliases");
    const auto it = sizes_.find(anchor);
    add(mark, it == sizes_.end() ? 1 : it->second);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    throw ConfigError(file_, mark.line >= 0 ? mark.line + 1 : 0, "", message);
  }
  void add(const YAML::Mark& mark, long long nodes) {
    total_ += nodes;
    if (total_ > kMaxYamlNodes)
      fail(mark, "more than " + std::to_string(kMaxYamlNodes) +
                     " nodes with aliases expanded (an alias bomb?)");
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    add(mark, 1);
    if (anchor != YAML::NullAnchor) sizes_[anchor] = 1;
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    add(mark, 1);
    open_.emplace_back(anchor, total_ - 1);
  }
  void close() {
    const auto [anchor, start] = open_.back();
    open_.pop_back();
    if (anchor != YAML::NullAnchor) sizes_[anchor] = total_ - start;
  }

  const std::string& file_;
  long long total_ = 0;
  int aliases_ = 0;
  std::vector<std::pair<YAML::anchor_t, long long>> open_;  // anchor, total_ before it
  std::unordered_map<YAML::anchor_t, long long> sizes_;     // anchor -> nodes, expanded
};

// Structural checks of the loaded tree (unique scalar keys, bounded depth and size), recording
// every key error in `errors`; the depth and size limits end the walk at once (throwing every
// error found so far).
struct Validation {
  const std::string& file;
  std::vector<ConfigError> errors;
  long long visited = 0;

  [[noreturn]] void stop(ConfigError error) {
    errors.push_back(std::move(error));
    throw combine(std::move(errors));
  }

  void walk(const YAML::Node& node, const std::string& path, int line, int depth) {
    if (depth > kMaxYamlDepth)
      stop(ConfigError(
          file, line, path,
          "nesting deeper than " + std::to_string(kMaxYamlDepth) + " levels (recursive alias?)"));
    if (++visited > kMaxYamlNodes)  // e.g. an alias bomb in a --set value
      stop(ConfigError(file, line, path,
                       "more than " + std::to_string(kMaxYamlNodes) +
                           " nodes with aliases expanded (an alias bomb?)"));
    if (node.IsMap()) {
      std::unordered_map<std::string, int> seen;  // key -> line
      for (const auto& entry : node) {
        const int key_line = lineOf(entry.first);
        if (!entry.first.IsScalar()) {
          errors.emplace_back(file, key_line, path,
                              "expected a scalar key, got " + describe(entry.first));
          continue;
        }
        const std::string& key = entry.first.Scalar();
        if (key.empty()) {
          errors.emplace_back(file, key_line, path, "empty key");
          continue;
        }
        const std::string key_path = join(path, key);
        if (key.find_first_of(".[]") != std::string::npos) {
          errors.emplace_back(file, key_line, key_path, "key must not contain '.', '[' or ']'");
          continue;
        }
        const auto [first, inserted] = seen.emplace(key, key_line);
        if (!inserted) {
          errors.emplace_back(
              file, key_line, key_path,
              "duplicate key (first at line " + std::to_string(first->second) + ")");
          continue;
        }
        walk(entry.second, key_path, key_line, depth + 1);
      }
    } else if (node.IsSequence()) {
      std::size_t i = 0;
      for (const YAML::Node& item : node) {
        const int item_line = lineOf(item);
        walk(item, indexed(path, i++), item_line > 0 ? item_line : line, depth + 1);
      }
    }
  }
};

void validate(const std::string& file, const YAML::Node& root) {
  Validation v{file, {}};
  v.walk(root, "", 0, 0);
  if (!v.errors.empty()) throw combine(std::move(v.errors));
}

// Every key of the subtree not read, in file order, with the closest key the map was asked for
// within edit distance max(2, length / 3).
void collectUnknown(const detail::DocumentState& state, const YAML::Node& map,
                    const std::string& path, std::vector<ConfigError>& out) {
  for (const auto& entry : map) {
    const std::string& key = entry.first.Scalar();
    const std::string key_path = join(path, key);
    if (!state.used.contains(key_path)) {
      std::string message = "unknown key";
      if (const auto it = state.requested.find(path); it != state.requested.end()) {
        int best = std::max(2, static_cast<int>(key.size()) / 3) + 1;
        for (const std::string& candidate : it->second) {
          const int length_difference =
              std::abs(static_cast<int>(key.size()) - static_cast<int>(candidate.size()));
          if (length_difference >= best) continue;  // a lower bound of the distance
          const int distance = editDistance(key, candidate);
          if (distance > 0 && distance < best) {
            best = distance;
            message = "unknown key (did you mean '" + candidate + "'?)";
          }
        }
      }
      out.emplace_back(state.file, lineOf(entry.first), key_path, message);
      continue;
    }
    if (entry.second.IsMap()) {
      collectUnknown(state, entry.second, key_path, out);
    } else if (entry.second.IsSequence()) {
      std::size_t i = 0;
      for (const YAML::Node& item : entry.second) {
        if (item.IsMap()) collectUnknown(state, item, indexed(key_path, i), out);
        ++i;
      }
    }
  }
}

std::string joinWhat(const std::vector<ConfigError>& errors) {
  if (errors.empty()) throw std::invalid_argument("ConfigError: no errors given");
  std::string what;
  for (const ConfigError& e : errors)
    what += (what.empty() ? "" : "\n") + std::string(e.what());
  return what;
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

ConfigError::ConfigError(std::vector<ConfigError> errors)
    : std::runtime_error(joinWhat(errors)),
      file_(errors.front().file_),
      line_(errors.front().line_),
      key_path_(errors.front().key_path_),
      message_(errors.front().message_),
      errors_(std::move(errors)) {}

std::vector<ConfigError> ConfigError::errors() const {
  if (errors_.empty()) return {*this};
  return errors_;
}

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
                   int line, bool quiet)
    : state_(std::move(state)),
      map_(std::move(map)),
      path_(std::move(path)),
      line_(line),
      quiet_(quiet) {}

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

ConfigError YamlNode::errorAt(std::string_view key, const std::string& message) const {
  if (key.empty()) return ConfigError(state_->file, line_, path_, message);
  const std::optional<Entry> entry = find(key);
  return ConfigError(state_->file, entry ? lineOf(entry->first) : line_, pathOf(key), message);
}

template <class T, class Convert, class Record>
T YamlNode::read(std::string_view key, std::optional<T> fallback, T placeholder, Convert convert,
                 Record record) const {
  const std::optional<Entry> entry = lookup(key);
  const std::string path = pathOf(key);
  if (!entry) {
    if (fallback) {
      if (!quiet_) record(path, *fallback);
      return std::move(*fallback);
    }
    if (!quiet_) state_->report(ConfigError(state_->file, line_, path, "missing key"));
    return placeholder;
  }
  const Where where{state_->file, path, lineOf(entry->first)};
  try {
    T x = convert(entry->second, where);
    record(path, x);
    return x;
  } catch (const ConfigError& e) {
    state_->report(e);  // throws outside an ErrorCollector
  }
  return fallback ? std::move(*fallback) : std::move(placeholder);
}

bool YamlNode::has(std::string_view key) const {
  return find(key).has_value();
}

bool YamlNode::isMap(std::string_view key) const {
  const std::optional<Entry> entry = find(key);
  return entry && entry->second.IsMap();
}

std::vector<std::string> YamlNode::keys() const {
  std::vector<std::string> out;
  for (const auto& entry : map_)
    out.push_back(entry.first.Scalar());
  return out;
}

double YamlNode::number(std::string_view key, const Range& range) const {
  return read<double>(
      key, std::nullopt, inside(range),
      [&](const YAML::Node& v, const Where& at) { return toNumber(v, at, range); },
      [&](const std::string& path, double x) { state_->effective.setNumber(path, x); });
}

double YamlNode::numberOr(std::string_view key, double fallback, const Range& range) const {
  return read<double>(
      key, fallback, fallback,
      [&](const YAML::Node& v, const Where& at) { return toNumber(v, at, range); },
      [&](const std::string& path, double x) { state_->effective.setNumber(path, x); });
}

int YamlNode::integer(std::string_view key, int min, int max) const {
  return read<int>(
      key, std::nullopt, inside(min, max),
      [&](const YAML::Node& v, const Where& at) { return toInteger(v, at, min, max); },
      [&](const std::string& path, int x) { state_->effective.setInteger(path, x); });
}

int YamlNode::integerOr(std::string_view key, int fallback, int min, int max) const {
  return read<int>(
      key, fallback, fallback,
      [&](const YAML::Node& v, const Where& at) { return toInteger(v, at, min, max); },
      [&](const std::string& path, int x) { state_->effective.setInteger(path, x); });
}

bool YamlNode::boolean(std::string_view key) const {
  return read<bool>(key, std::nullopt, false, toBoolean, [&](const std::string& path, bool x) {
    state_->effective.setBoolean(path, x);
  });
}

bool YamlNode::booleanOr(std::string_view key, bool fallback) const {
  return read<bool>(key, fallback, fallback, toBoolean, [&](const std::string& path, bool x) {
    state_->effective.setBoolean(path, x);
  });
}

std::string YamlNode::string(std::string_view key) const {
  return read<std::string>(
      key, std::nullopt, "", toString,
      [&](const std::string& path, const std::string& x) { state_->effective.setString(path, x); });
}

std::string YamlNode::stringOr(std::string_view key, std::string fallback) const {
  return read<std::string>(
      key, fallback, fallback, toString,
      [&](const std::string& path, const std::string& x) { state_->effective.setString(path, x); });
}

std::string YamlNode::choice(std::string_view key, const std::vector<std::string>& options) const {
  return read<std::string>(
      key, std::nullopt, options.empty() ? std::string() : options.front(),
      [&](const YAML::Node& v, const Where& at) { return toChoice(v, at, options); },
      [&](const std::string& path, const std::string& x) { state_->effective.setString(path, x); });
}

std::string YamlNode::choiceOr(std::string_view key, std::string fallback,
                               const std::vector<std::string>& options) const {
  return read<std::string>(
      key, fallback, fallback,
      [&](const YAML::Node& v, const Where& at) { return toChoice(v, at, options); },
      [&](const std::string& path, const std::string& x) { state_->effective.setString(path, x); });
}

std::vector<double> YamlNode::numbers(std::string_view key, int size, const Range& range) const {
  return readNumbers(key, std::nullopt, std::vector<double>(std::max(size, 0), inside(range)), size,
                     range);
}

std::vector<double> YamlNode::numbersOr(std::string_view key, std::vector<double> fallback,
                                        int size, const Range& range) const {
  return readNumbers(key, fallback, fallback, size, range);
}

std::vector<double> YamlNode::readNumbers(std::string_view key,
                                          std::optional<std::vector<double>> fallback,
                                          std::vector<double> placeholder, int size,
                                          const Range& range) const {
  return read<std::vector<double>>(
      key, std::move(fallback), std::move(placeholder),
      [&](const YAML::Node& v, const Where& at) {
        return toSequence<double>(v, at, size, "number",
                                  [&](const YAML::Node& item, const Where& item_at) {
                                    return toNumber(item, item_at, range);
                                  });
      },
      [&](const std::string& path, const std::vector<double>& x) {
        state_->effective.setNumbers(path, x);
      });
}

std::vector<std::string> YamlNode::strings(std::string_view key, int size) const {
  return read<std::vector<std::string>>(
      key, std::nullopt, std::vector<std::string>(std::max(size, 0)),
      [&](const YAML::Node& v, const Where& at) {
        return toSequence<std::string>(v, at, size, "string", toString);
      },
      [&](const std::string& path, const std::vector<std::string>& x) {
        state_->effective.setStrings(path, x);
      });
}

YamlNode YamlNode::child(std::string_view key) const {
  const std::optional<Entry> entry = lookup(key);
  const std::string path = pathOf(key);
  YamlNode failed(state_, YAML::Node(YAML::NodeType::Map), path, line_, true);
  if (!entry) {
    if (!quiet_) state_->report(ConfigError(state_->file, line_, path, "missing key"));
    return failed;
  }
  const int line = lineOf(entry->first);
  if (!entry->second.IsMap()) {
    state_->report(
        ConfigError(state_->file, line, path, "expected a map, got " + describe(entry->second)));
    failed.line_ = line;
    return failed;
  }
  state_->effective.setMap(path);
  return YamlNode(state_, entry->second, path, line);
}

YamlNode YamlNode::optionalChild(std::string_view key) const {
  if (has(key) || quiet_) return child(key);
  state_->effective.setMap(pathOf(key));
  return YamlNode(state_, YAML::Node(YAML::NodeType::Map), pathOf(key), line_);
}

std::vector<YamlNode> YamlNode::list(std::string_view key) const {
  const std::optional<Entry> entry = lookup(key);
  const std::string path = pathOf(key);
  if (!entry) {
    if (!quiet_) state_->report(ConfigError(state_->file, line_, path, "missing key"));
    return {};
  }
  const Where where{state_->file, path, lineOf(entry->first)};
  if (!entry->second.IsSequence()) {
    state_->report(ConfigError(state_->file, where.line, path,
                               "expected a sequence, got " + describe(entry->second)));
    return {};
  }
  std::vector<YamlNode> items;
  std::size_t i = 0;
  for (const YAML::Node& item : entry->second) {
    const Where at = where.element(item, i++);
    if (item.IsMap()) {
      items.push_back(YamlNode(state_, item, at.path, at.line));
    } else {
      state_->report(
          ConfigError(state_->file, at.line, at.path, "expected a map, got " + describe(item)));
      items.push_back(YamlNode(state_, YAML::Node(YAML::NodeType::Map), at.path, at.line, true));
    }
  }
  state_->effective.setList(path, static_cast<int>(items.size()));
  return items;
}

void YamlNode::finish() const {
  if (quiet_) return;
  std::vector<ConfigError> unknown;
  collectUnknown(*state_, map_, path_, unknown);
  for (const ConfigError& e : unknown)
    state_->report(e);  // outside an ErrorCollector: throws the first
}

void YamlNode::fail(std::string_view key, const std::string& message) const {
  const ConfigError error = errorAt(key, message);
  state_->report(error);  // throws outside an ErrorCollector
  throw combine(state_->recorded());
}

void YamlNode::reject(std::string_view key, const std::string& message) const {
  if (quiet_) return;  // a check of placeholders
  const ConfigError error = errorAt(key, message);
  if (!key.empty() && find(key)) state_->used.insert(pathOf(key));
  state_->report(error);
}

int YamlNode::errorCount() const {
  return static_cast<int>(state_->errors.size()) + state_->unlisted;
}

// ---- ErrorCollector ----

ErrorCollector::ErrorCollector(const YamlNode& node) : state_(node.state_) {
  if (state_->collecting++ == 0) state_->clearErrors();
}

ErrorCollector::~ErrorCollector() {
  if (--state_->collecting == 0) state_->clearErrors();
}

void ErrorCollector::check() const {
  if (state_->collecting == 1 && !state_->errors.empty()) throw combine(state_->recorded());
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
  validate(path, root);
  return doc;
}

YamlDocument loadYamlString(const std::string& text, const std::string& file_name) {
  std::vector<YAML::Node> documents;
  try {
    // First the limits, on the parser's events (nothing is built), then the tree.
    std::istringstream in(text);
    YAML::Parser parser(in);
    LoadLimits limits(file_name);
    while (parser.HandleNextDocument(limits)) {
    }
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
  validate(file_name, root);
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
