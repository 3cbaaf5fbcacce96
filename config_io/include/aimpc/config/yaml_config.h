// Strict YAML settings: every value is read through a typed, range-checked accessor, every key in
// the file must be read by someone, and every error names the file, the 1-based line and the full
// key path of the offending entry.
//
// Usage:
//   const YamlDocument doc = loadYamlFile("config/mpc.yaml");
//   const YamlNode solver = doc.root().child("solver");
//   const int iterations = solver.integer("max_iterations", 1, 1000);
//   const double min_step = solver.child("line_search").numberOr("min_step", 1e-4, positive());
//   for (const YamlNode& cost : doc.root().list("costs")) cost.number("weight", nonNegative());
//   doc.finish();  // throws on the first key that nobody read
//   log << effectiveYaml(doc);  // every value read, defaults applied
//
// Every error of a file at once: within an ErrorCollector (what readScenario, readMpcSettings,
// readController and readRobotSpec use) the readers record their errors and go on with a
// placeholder value, finish() records every unknown key, and check() throws one ConfigError
// listing them all, one "<file>:<line>: <key.path>: <message>" a line (unknown keys first, as
// a misspelled key explains the "missing key" of the right one; then in file order; the first
// 100, then "<file>: and N more errors"):
//   const ErrorCollector errors(node);
//   const double horizon = node.number("horizon", positive());  // records, returns e.g. 1.0
//   ...
//   node.finish();
//   errors.check();  // throws if anything was recorded
//
// Errors are ConfigError, what() = "<file>:<line>: <key.path>: <message>"; the line is left out
// when unknown ("<file>: <key.path>: <message>") and the key path when empty (document level).
// Key paths join map keys with '.' and list items with "[i]": "solver.line_search.min_step",
// "costs[2].weight". Errors about a value carry the line of its key (of the element for sequence
// elements), "missing key" the line of the enclosing map's key (none at the document root).
//
// Accepted input: one YAML document whose top level is a map (an empty file is an empty map).
// Map keys must be unique, non-empty scalars without '.', '[' or ']'; nesting is limited to
// kMaxYamlDepth (64) levels, a document to kMaxYamlNodes (100000) nodes counted with every alias
// expanded (an "alias bomb" of nested anchors is refused while it is parsed, before anything
// walks the tree) and kMaxYamlAliases (1000) aliases. Numbers are decimal floats or integers
// ("1", "-2.5e-3", "+.5"); YAML's ".nan" / ".inf" and "nan" / "inf" parse but are rejected as
// non-finite. Integers are decimal without a fraction. Booleans are exactly "true" or "false". A
// quoted scalar ("9.0", '9') or one tagged !!str is a string: never a number, an integer or a
// boolean. Strings are any scalar. A null value ("key:" or "key: ~") is not a value of any
// type; the *Or readers treat only an absent key as "use the default".
//
// Reading: each reader marks its key as used and records the value it returns (the default when
// the key is absent) in the document's effective configuration, in the order read. has() marks
// nothing. finish() walks the node's subtree in file order and throws "unknown key" on the first
// key not read (within an ErrorCollector: records every one), adding "(did you mean 'x'?)" for
// the closest key this map was asked for within edit distance max(2, length / 3) (insert,
// delete, substitute, swap adjacent). Maps and lists are only descended into when their key was
// read (child, optionalChild, list).
//
// YamlNode and YamlDocument are cheap handles sharing one document state (also kept alive by
// nodes); they are not thread-safe. No units are implied: values are returned as written.
#pragma once

#include <yaml-cpp/yaml.h>

#include <climits>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "aimpc/config/config_writer.h"

namespace aimpc::config {

// Limits of a loaded document (see above).
inline constexpr int kMaxYamlDepth = 64;
inline constexpr int kMaxYamlNodes = 100000;
inline constexpr int kMaxYamlAliases = 1000;

class ConfigError : public std::runtime_error {
 public:
  // line: 1-based, 0 = unknown. key_path: "" = the document itself.
  ConfigError(std::string file, int line, std::string key_path, std::string message);
  // Several errors as one: what() lists every what() in the given order, one a line; file(),
  // line(), keyPath() and message() are the first one's. `errors` must not be empty.
  explicit ConfigError(std::vector<ConfigError> errors);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& keyPath() const { return key_path_; }
  const std::string& message() const { return message_; }
  // The single errors: this one alone, or the list it was built from.
  std::vector<ConfigError> errors() const;

 private:
  std::string file_;
  int line_;
  std::string key_path_;
  std::string message_;
  std::vector<ConfigError> errors_;  // empty for a single error
};

// Accepted interval of a number; infinite bounds mean "unbounded on that side".
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;

  bool contains(double x) const;
  // "in [0, 1]", "in (0, 1]", "> 0", ">= 0", "< 5", "<= 5", or "finite" when unbounded.
  std::string describe() const;
};

inline Range any() {
  return {};
}
inline Range positive() {
  return {.min = 0.0, .min_inclusive = false};
}
inline Range nonNegative() {
  return {.min = 0.0};
}
inline Range atLeast(double min) {
  return {.min = min};
}
inline Range greaterThan(double min) {
  return {.min = min, .min_inclusive = false};
}
inline Range inRange(double min, double max) {  // closed interval [min, max]
  return {.min = min, .max = max};
}

namespace detail {
struct DocumentState;
}

// A YAML map at a known key path. All readers take a key of this map.
class YamlNode {
 public:
  const std::string& file() const;
  const std::string& keyPath() const { return path_; }  // "" for the document root
  int line() const { return line_; }                    // 1-based line of its key, 0 = unknown

  bool has(std::string_view key) const;
  // The keys of this map in file order (for maps whose keys are names, e.g. dof -> value);
  // reading none of them: each still has to be read for finish() to accept it.
  std::vector<std::string> keys() const;

  // Within an ErrorCollector a reader that records an error returns a placeholder: the fallback
  // of an *Or reader, else a value inside the range (a number: the middle of a bounded range,
  // min + 1 / max - 1 of a half-bounded one, 0 unbounded; an integer: 0 clamped into [min, max]),
  // false, "", the first option, `size` such numbers / strings, an empty list, a quiet map.
  //
  // Finite number in `range`. Errors: "missing key", "expected a number, got '<text>'" (or "got a
  // map" / "a sequence" / "null" / "the quoted string \"9.0\""), "must be finite", "must be in
  // [a, b], got <text>".
  double number(std::string_view key, const Range& range = any()) const;
  double numberOr(std::string_view key, double fallback, const Range& range = any()) const;
  // Integer in [min, max]. Errors: "expected an integer, got '2.5'", "must be >= 1, got 0".
  int integer(std::string_view key, int min = INT_MIN, int max = INT_MAX) const;
  int integerOr(std::string_view key, int fallback, int min = INT_MIN, int max = INT_MAX) const;
  // true / false. Error: "expected true or false, got 'yes'".
  bool boolean(std::string_view key) const;
  bool booleanOr(std::string_view key, bool fallback) const;
  // Any scalar. Error: "expected a string, got a map".
  std::string string(std::string_view key) const;
  std::string stringOr(std::string_view key, std::string fallback) const;
  // One of `options`. Error: "must be one of a, b, got 'c'".
  std::string choice(std::string_view key, const std::vector<std::string>& options) const;
  std::string choiceOr(std::string_view key, std::string fallback,
                       const std::vector<std::string>& options) const;
  // Sequence of numbers, each in `range`; size < 0 accepts any length. Errors: "expected a
  // sequence, got ...", "expected 3 numbers, got 2", element errors at "key[i]".
  std::vector<double> numbers(std::string_view key, int size = -1,
                              const Range& range = any()) const;
  std::vector<double> numbersOr(std::string_view key, std::vector<double> fallback, int size = -1,
                                const Range& range = any()) const;
  // Sequence of scalars; size < 0 accepts any length.
  std::vector<std::string> strings(std::string_view key, int size = -1) const;

  // The map at `key`. Error: "expected a map, got ...".
  YamlNode child(std::string_view key) const;
  // The map at `key`, or an empty map when absent (its readers then return their defaults).
  YamlNode optionalChild(std::string_view key) const;
  // The sequence of maps at `key`; item i has key path "key[i]". An absent key is an error.
  std::vector<YamlNode> list(std::string_view key) const;

  // True when `key` is present and its value is a map (marks nothing).
  bool isMap(std::string_view key) const;

  // Throws ConfigError on the first key (in file order) of this subtree that was not read;
  // within an ErrorCollector records every such key instead.
  void finish() const;
  // Throws ConfigError(message) at `key` (its line when present), e.g. for cross-field checks;
  // an empty key blames this node itself. Within an ErrorCollector it is recorded and the
  // exception lists every error recorded so far.
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  // As fail, but within an ErrorCollector only records the error (and returns); marks `key` used.
  void reject(std::string_view key, const std::string& message) const;
  // Errors recorded so far in this document's ErrorCollector (0 outside one): a cross-field
  // check is only meaningful when the values it combines were read without error.
  int errorCount() const;

  // Within an ErrorCollector, the readers of a node that could not be read (a missing or
  // mistyped map, already reported) return their defaults or placeholders and record nothing.

 private:
  friend class YamlDocument;
  friend class ErrorCollector;
  using Entry = std::pair<YAML::Node, YAML::Node>;  // key node, value node

  YamlNode(std::shared_ptr<detail::DocumentState> state, YAML::Node map, std::string path, int line,
           bool quiet = false);
  std::optional<Entry> find(std::string_view key) const;    // marks the key requested
  std::optional<Entry> lookup(std::string_view key) const;  // find, and mark it used if present
  std::string pathOf(std::string_view key) const;
  ConfigError errorAt(std::string_view key, const std::string& message) const;
  // numbers() (fallback absent: the key is required) and numbersOr().
  std::vector<double> readNumbers(std::string_view key, std::optional<std::vector<double>> fallback,
                                  std::vector<double> placeholder, int size,
                                  const Range& range) const;
  // The reader behind number(), integer(), ...: `fallback` = nullopt for a required key;
  // `placeholder` is returned after a recorded error (fallback when there is one).
  template <class T, class Convert, class Record>
  T read(std::string_view key, std::optional<T> fallback, T placeholder, Convert convert,
         Record record) const;

  std::shared_ptr<detail::DocumentState> state_;
  YAML::Node map_;
  std::string path_;
  int line_ = 0;
  bool quiet_ = false;  // a map that could not be read: its errors are not reported
};

// While one exists, the readers of `node`'s document record their errors instead of throwing
// (see the top of this file). Collectors nest: only the outermost one's check() throws, and the
// record is cleared when the outermost one is made and when it ends.
class ErrorCollector {
 public:
  explicit ErrorCollector(const YamlNode& node);
  ~ErrorCollector();
  ErrorCollector(const ErrorCollector&) = delete;
  ErrorCollector& operator=(const ErrorCollector&) = delete;

  // Outermost collector: throws one ConfigError listing every error recorded (unknown keys
  // first, then by line; errors without a line last), if any. Nested: does nothing.
  void check() const;

 private:
  std::shared_ptr<detail::DocumentState> state_;
};

// A loaded settings file: its root map plus the record of what was read.
class YamlDocument {
 public:
  YamlNode root() const;
  const std::string& file() const;
  void finish() const { root().finish(); }
  // Every value read so far, defaults applied, nested as in the file.
  const ConfigWriter& effective() const;

 private:
  friend YamlDocument loadYamlString(const std::string& text, const std::string& file_name);
  friend YamlDocument loadYamlFile(const std::string& path,
                                   const std::vector<std::string>& assignments);
  explicit YamlDocument(std::shared_ptr<detail::DocumentState> state);
  std::shared_ptr<detail::DocumentState> state_;
};

// Errors: "<path>: cannot open file", "<path>:<line>: invalid YAML: <parser message>", the
// limits ("more than 100000 nodes with aliases expanded (an alias bomb?)", "more than 1000
// aliases", "nesting deeper than 64 levels") and the structural checks above ("duplicate key
// (first at line 3)", "expected a map at the top level"); every structural error of the file
// at once.
YamlDocument loadYamlFile(const std::string& path);
// As loadYamlFile, with `file_name` used in error messages.
YamlDocument loadYamlString(const std::string& text, const std::string& file_name);
// As loadYamlFile, then each assignment "key.path=value" (e.g. "door.position_weight=1e3",
// "initial.elbow=0.5", "interaction.direction=[0, 1, 0]") sets that key, creating missing maps;
// the value is parsed as YAML. The readers then check it as if it were in the file (an unknown
// key is reported by finish()). Errors (ConfigError at the file, key path "--set"): "expected
// key.path=value, got '...'", "'<path>' is not a map", an unparsable value.
YamlDocument loadYamlFile(const std::string& path, const std::vector<std::string>& assignments);

// The effective configuration as YAML text (doc.effective().toYaml()).
std::string effectiveYaml(const YamlDocument& doc);

}  // namespace aimpc::config
