// ConfigWriter: builds a YAML settings text from (key path -> value) entries, e.g. the effective
// configuration of a run (every value read, defaults applied) for logging next to the results.
//
// Key paths name nested map keys with '.', and list items with "[i]": "solver.max_iterations",
// "costs[2].weight". Each segment is a non-empty key (no '.', '[' or ']') with at most one index.
// Entries keep the order in which their path was first set; setting a path again replaces the
// value in place. Intermediate maps and lists are created as needed (list items that are never
// set are written as empty maps). Setting a value where a map or list already exists (or the
// reverse) throws std::invalid_argument, as does a malformed path.
//
// Output (toYaml): block-style nested maps, lists of maps as "- key: value" items, number and
// string sequences in flow style ("[1.0, 2.5]"), empty maps/lists as {} / []. Numbers are written
// in the shortest form that reads back to the same double (always with a '.' or exponent, so they
// stay numbers; non-finite values as .inf / -.inf / .nan); strings are always double-quoted.
// No units are implied: values are written as given.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace aimpc::config {

class ConfigWriter {
 public:
  void setNumber(std::string_view key_path, double value);
  void setInteger(std::string_view key_path, long long value);
  void setBoolean(std::string_view key_path, bool value);
  void setString(std::string_view key_path, std::string_view value);
  void setNumbers(std::string_view key_path, const std::vector<double>& values);
  void setStrings(std::string_view key_path, const std::vector<std::string>& values);
  // Ensures a map exists at key_path (written as {} while nothing is set below it).
  void setMap(std::string_view key_path);
  // Ensures a list of at least `size` map items exists at key_path (items are "key_path[i]").
  void setList(std::string_view key_path, int size);

  bool empty() const { return root_.keys.empty(); }
  std::string toYaml() const;

 private:
  struct Node {
    enum class Kind { kMap, kList, kScalar };
    Kind kind = Kind::kMap;
    std::vector<std::string> keys{};  // kMap: keys in insertion order, parallel to `children`
    std::vector<Node> children{};     // kMap: values; kList: items
    std::string text{};               // kScalar: the YAML text of the value
  };
  Node& at(std::string_view key_path, Node::Kind kind);
  void setScalar(std::string_view key_path, std::string text);
  void setScalarList(std::string_view key_path, std::vector<std::string> texts);

  Node root_;
};

// Shortest round-trip text of `value` as a YAML float ("0.1", "1.0", "1e-06", ".inf", ".nan").
std::string formatNumber(double value);

}  // namespace aimpc::config
