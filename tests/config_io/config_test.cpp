// aimpc::config: every error message checked verbatim (file, 1-based line, key path, text),
// unknown-key detection with suggestions, defaults, and the effective-configuration round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "aimpc/config/config_writer.h"
#include "aimpc/config/yaml_config.h"
#include "temp_dir.h"

namespace aimpc::config {
namespace {

// what() of the ConfigError thrown by f, or a marker when none is thrown.
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

YamlDocument load(const std::string& text) {
  return loadYamlString(text, "cfg.yaml");
}

TEST(ConfigError, FormatsFileLineKeyPathAndMessage) {
  const ConfigError with_line("a.yaml", 7, "solver.min_step", "must be > 0, got 0");
  EXPECT_STREQ(with_line.what(), "a.yaml:7: solver.min_step: must be > 0, got 0");
  EXPECT_EQ(with_line.file(), "a.yaml");
  EXPECT_EQ(with_line.line(), 7);
  EXPECT_EQ(with_line.keyPath(), "solver.min_step");
  EXPECT_EQ(with_line.message(), "must be > 0, got 0");
  EXPECT_STREQ(ConfigError("a.yaml", 0, "horizon", "missing key").what(),
               "a.yaml: horizon: missing key");
  EXPECT_STREQ(ConfigError("a.yaml", 3, "", "invalid YAML: x").what(), "a.yaml:3: invalid YAML: x");
}

TEST(YamlConfig, ReadsTypedValues) {
  const YamlDocument doc = load(
      "horizon: 2.5\n"
      "steps: 40\n"
      "offset: -3\n"
      "gain: +.5\n"
      "warm_start: true\n"
      "log: false\n"
      "name: ballbot\n"
      "mode: sqp\n"
      "weights: [1, 2.5, -1e-3]\n"
      "joints:\n"
      "  - a\n"
      "  - b\n");
  const YamlNode root = doc.root();
  EXPECT_EQ(root.number("horizon", positive()), 2.5);
  EXPECT_EQ(root.integer("steps", 1, 1000), 40);
  EXPECT_EQ(root.integer("offset"), -3);
  EXPECT_EQ(root.number("gain"), 0.5);
  EXPECT_TRUE(root.boolean("warm_start"));
  EXPECT_FALSE(root.boolean("log"));
  EXPECT_EQ(root.string("name"), "ballbot");
  EXPECT_EQ(root.choice("mode", {"sqp", "ddp"}), "sqp");
  EXPECT_EQ(root.numbers("weights", 3), (std::vector<double>{1.0, 2.5, -1e-3}));
  EXPECT_EQ(root.strings("joints"), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(root.has("mode"));
  EXPECT_FALSE(root.has("nothing"));
  EXPECT_NO_THROW(doc.finish());
}

TEST(YamlConfig, UnknownKeyWithSuggestion) {
  const YamlDocument doc = load(
      "solver:\n"
      "  max_iteratons: 5\n"
      "  tolerance: 1e-6\n");
  const YamlNode solver = doc.root().child("solver");
  EXPECT_EQ(solver.integerOr("max_iterations", 10, 1, 100), 10);
  EXPECT_EQ(solver.number("tolerance"), 1e-6);
  EXPECT_EQ(errorOf([&] { doc.finish(); }),
            "cfg.yaml:2: solver.max_iteratons: unknown key (did you mean 'max_iterations'?)");
  EXPECT_EQ(errorOf([&] { solver.finish(); }),
            "cfg.yaml:2: solver.max_iteratons: unknown key (did you mean 'max_iterations'?)");
}

TEST(YamlConfig, UnknownKeySuggestsOnlyWithinDistanceTwo) {
  const YamlDocument doc = load(
      "horizon: 1\n"
      "hroizon_steps: 3\n"  // adjacent swap: distance 1 to horizon_steps
      "verbose: true\n");
  const YamlNode root = doc.root();
  root.number("horizon");
  root.integerOr("horizon_steps", 10);
  EXPECT_EQ(errorOf([&] { doc.finish(); }),
            "cfg.yaml:2: hroizon_steps: unknown key (did you mean 'horizon_steps'?)");
  root.integer("hroizon_steps");  // now read: the next unknown key has no close candidate
  EXPECT_EQ(errorOf([&] { doc.finish(); }), "cfg.yaml:3: verbose: unknown key");
}

TEST(YamlConfig, UnknownKeyReportsFirstInFileOrder) {
  const YamlDocument doc = load(
      "b_unknown: 1\n"
      "used: 2\n"
      "a_unknown: 3\n");
  doc.root().number("used");
  EXPECT_EQ(errorOf([&] { doc.finish(); }), "cfg.yaml:1: b_unknown: unknown key");
}

TEST(YamlConfig, FinishOfNestedMaps) {
  const YamlDocument doc = load(
      "solver:\n"
      "  line_search:\n"
      "    min_step: 1e-4\n"
      "    max_stpe: 1\n"
      "  tolerance: 1e-6\n"
      "debug:\n"
      "  level: 2\n");
  const YamlNode solver = doc.root().child("solver");
  const YamlNode line_search = solver.child("line_search");
  line_search.number("min_step");
  line_search.numberOr("max_step", 1.0);
  // The child only checks its own subtree; the root also sees the unread "debug" map.
  EXPECT_EQ(errorOf([&] { line_search.finish(); }),
            "cfg.yaml:4: solver.line_search.max_stpe: unknown key (did you mean 'max_step'?)");
  line_search.number("max_stpe");
  EXPECT_NO_THROW(line_search.finish());
  EXPECT_EQ(errorOf([&] { solver.finish(); }), "cfg.yaml:5: solver.tolerance: unknown key");
  solver.number("tolerance");
  EXPECT_NO_THROW(solver.finish());
  EXPECT_EQ(errorOf([&] { doc.finish(); }), "cfg.yaml:6: debug: unknown key");
  // Reading the map is not reading its keys.
  const YamlNode debug = doc.root().child("debug");
  EXPECT_EQ(errorOf([&] { doc.finish(); }), "cfg.yaml:7: debug.level: unknown key");
  debug.integer("level");
  EXPECT_NO_THROW(doc.finish());
}

TEST(YamlConfig, HasDoesNotMarkUsed) {
  const YamlDocument doc = load("flag: true\n");
  EXPECT_TRUE(doc.root().has("flag"));
  EXPECT_EQ(errorOf([&] { doc.finish(); }), "cfg.yaml:1: flag: unknown key");
}

TEST(YamlConfig, MissingKey) {
  const YamlDocument doc = load(
      "# settings\n"
      "solver:\n"
      "  tolerance: 1e-6\n");
  EXPECT_EQ(errorOf([&] { doc.root().number("horizon"); }), "cfg.yaml: horizon: missing key");
  const YamlNode solver = doc.root().child("solver");
  EXPECT_EQ(errorOf([&] { solver.integer("max_iterations"); }),
            "cfg.yaml:2: solver.max_iterations: missing key");
  EXPECT_EQ(errorOf([&] { solver.child("line_search"); }),
            "cfg.yaml:2: solver.line_search: missing key");
  EXPECT_EQ(errorOf([&] { doc.root().list("costs"); }), "cfg.yaml: costs: missing key");
}

TEST(YamlConfig, MistypedValues) {
  const YamlDocument doc = load(
      "horizon: fast\n"
      "solver:\n"
      "  a: 1\n"
      "weights: [1, 2]\n"
      "empty:\n"
      "tilde: ~\n"
      "name: [a]\n"
      "costs: 3\n"
      "point: 1,5\n");
  const YamlNode root = doc.root();
  EXPECT_EQ(errorOf([&] { root.number("horizon"); }),
            "cfg.yaml:1: horizon: expected a number, got 'fast'");
  EXPECT_EQ(errorOf([&] { root.number("solver"); }),
            "cfg.yaml:2: solver: expected a number, got a map");
  EXPECT_EQ(errorOf([&] { root.number("weights"); }),
            "cfg.yaml:4: weights: expected a number, got a sequence");
  EXPECT_EQ(errorOf([&] { root.number("empty"); }),
            "cfg.yaml:5: empty: expected a number, got null");
  EXPECT_EQ(errorOf([&] { root.numberOr("tilde", 1.0); }),
            "cfg.yaml:6: tilde: expected a number, got null");
  EXPECT_EQ(errorOf([&] { root.number("point"); }),
            "cfg.yaml:9: point: expected a number, got '1,5'");
  EXPECT_EQ(errorOf([&] { root.string("name"); }),
            "cfg.yaml:7: name: expected a string, got a sequence");
  EXPECT_EQ(errorOf([&] { root.child("horizon"); }),
            "cfg.yaml:1: horizon: expected a map, got 'fast'");
  EXPECT_EQ(errorOf([&] { root.list("costs"); }),
            "cfg.yaml:8: costs: expected a sequence, got '3'");
  EXPECT_EQ(errorOf([&] { root.numbers("horizon"); }),
            "cfg.yaml:1: horizon: expected a sequence, got 'fast'");
}

TEST(YamlConfig, NonFiniteNumbers) {
  const YamlDocument doc = load(
      "a: .nan\n"
      "b: .inf\n"
      "c: -.inf\n"
      "d: nan\n"
      "e: inf\n"
      "f: 1e999\n"
      "g: [1, .NaN]\n");
  const YamlNode root = doc.root();
  EXPECT_EQ(errorOf([&] { root.number("a"); }), "cfg.yaml:1: a: must be finite");
  EXPECT_EQ(errorOf([&] { root.number("b"); }), "cfg.yaml:2: b: must be finite");
  EXPECT_EQ(errorOf([&] { root.numberOr("c", 0.0); }), "cfg.yaml:3: c: must be finite");
  EXPECT_EQ(errorOf([&] { root.number("d"); }), "cfg.yaml:4: d: must be finite");
  EXPECT_EQ(errorOf([&] { root.number("e"); }), "cfg.yaml:5: e: must be finite");
  EXPECT_EQ(errorOf([&] { root.number("f"); }), "cfg.yaml:6: f: must be finite");
  EXPECT_EQ(errorOf([&] { root.numbers("g"); }), "cfg.yaml:7: g[1]: must be finite");
}

TEST(YamlConfig, OutOfRange) {
  const YamlDocument doc = load(
      "zero: 0\n"
      "minus: -0.5\n"
      "big: 1.5\n"
      "one: 1\n"
      "ten: 10\n");
  const YamlNode root = doc.root();
  EXPECT_EQ(errorOf([&] { root.number("zero", positive()); }),
            "cfg.yaml:1: zero: must be > 0, got 0");
  EXPECT_EQ(root.number("zero", nonNegative()), 0.0);
  EXPECT_EQ(errorOf([&] { root.number("minus", nonNegative()); }),
            "cfg.yaml:2: minus: must be >= 0, got -0.5");
  EXPECT_EQ(errorOf([&] { root.number("big", inRange(0, 1)); }),
            "cfg.yaml:3: big: must be in [0, 1], got 1.5");
  EXPECT_EQ(errorOf([&] { root.number("minus", inRange(0, 1)); }),
            "cfg.yaml:2: minus: must be in [0, 1], got -0.5");
  // Inclusive bounds accept the bound, exclusive ones reject it.
  EXPECT_EQ(root.number("one", inRange(0, 1)), 1.0);
  EXPECT_EQ(root.number("zero", inRange(0, 1)), 0.0);
  const Range open{.min = 0, .max = 1, .min_inclusive = false, .max_inclusive = false};
  EXPECT_EQ(errorOf([&] { root.number("one", open); }),
            "cfg.yaml:4: one: must be in (0, 1), got 1");
  EXPECT_EQ(errorOf([&] { root.number("zero", open); }),
            "cfg.yaml:1: zero: must be in (0, 1), got 0");
  const Range half_open{.min = 0, .max = 1, .max_inclusive = false};
  EXPECT_EQ(errorOf([&] { root.number("one", half_open); }),
            "cfg.yaml:4: one: must be in [0, 1), got 1");
  EXPECT_EQ(errorOf([&] { root.number("ten", Range{.max = 10, .max_inclusive = false}); }),
            "cfg.yaml:5: ten: must be < 10, got 10");
  EXPECT_EQ(errorOf([&] { root.number("ten", Range{.max = 2.5}); }),
            "cfg.yaml:5: ten: must be <= 2.5, got 10");
  EXPECT_EQ(errorOf([&] { root.number("one", greaterThan(1)); }),
            "cfg.yaml:4: one: must be > 1, got 1");
  EXPECT_EQ(errorOf([&] { root.number("one", atLeast(1.25)); }),
            "cfg.yaml:4: one: must be >= 1.25, got 1");
}

TEST(YamlConfig, Integers) {
  const YamlDocument doc = load(
      "half: 2.5\n"
      "sci: 1e3\n"
      "zero: 0\n"
      "huge: 99999999999\n"
      "plus: +7\n"
      "word: many\n");
  const YamlNode root = doc.root();
  EXPECT_EQ(errorOf([&] { root.integer("half"); }),
            "cfg.yaml:1: half: expected an integer, got '2.5'");
  EXPECT_EQ(errorOf([&] { root.integer("sci"); }),
            "cfg.yaml:2: sci: expected an integer, got '1e3'");
  EXPECT_EQ(errorOf([&] { root.integerOr("word", 3); }),
            "cfg.yaml:6: word: expected an integer, got 'many'");
  EXPECT_EQ(errorOf([&] { root.integer("zero", 1, 100); }),
            "cfg.yaml:3: zero: must be in [1, 100], got 0");
  EXPECT_EQ(errorOf([&] { root.integer("zero", 1); }), "cfg.yaml:3: zero: must be >= 1, got 0");
  EXPECT_EQ(errorOf([&] { root.integer("plus", INT_MIN, 5); }),
            "cfg.yaml:5: plus: must be <= 5, got +7");
  EXPECT_EQ(errorOf([&] { root.integer("huge"); }),
            "cfg.yaml:4: huge: must be in [-2147483648, 2147483647], got 99999999999");
  EXPECT_EQ(root.integer("plus", 7, 7), 7);
  EXPECT_EQ(root.integer("zero"), 0);
}

TEST(YamlConfig, Booleans) {
  const YamlDocument doc = load(
      "a: yes\n"
      "b: True\n"
      "c: 1\n"
      "d: true\n");
  const YamlNode root = doc.root();
  EXPECT_EQ(errorOf([&] { root.boolean("a"); }),
            "cfg.yaml:1: a: expected true or false, got 'yes'");
  EXPECT_EQ(errorOf([&] { root.boolean("b"); }),
            "cfg.yaml:2: b: expected true or false, got 'True'");
  EXPECT_EQ(errorOf([&] { root.booleanOr("c", false); }),
            "cfg.yaml:3: c: expected true or false, got '1'");
  EXPECT_TRUE(root.boolean("d"));
}

TEST(YamlConfig, Choice) {
  const YamlDocument doc = load(
      "solver:\n"
      "  method: c\n");
  const YamlNode solver = doc.root().child("solver");
  EXPECT_EQ(errorOf([&] {
              solver.choice("method", {"a", "b"});
            }),
            "cfg.yaml:2: solver.method: must be one of a, b, got 'c'");
  EXPECT_EQ(errorOf([&] {
              solver.choiceOr("method", "a", {"a", "b"});
            }),
            "cfg.yaml:2: solver.method: must be one of a, b, got 'c'");
  EXPECT_EQ(solver.choiceOr("integrator", "rk4", {"euler", "rk4"}), "rk4");
}

TEST(YamlConfig, NestedKeyPathsAndListIndices) {
  const YamlDocument doc = load(
      "mpc:\n"
      "  costs:\n"
      "    - name: track\n"
      "      weight: 1\n"
      "    - name: effort\n"
      "      weight: -2\n"
      "      targets:\n"
      "        - 1.0\n"
      "        - oops\n"
      "    - {name: smooth, wieght: 3}\n"
      "  bad_items:\n"
      "    - 3\n"
      "  q0: [1, 2, 3]\n");
  const YamlNode mpc = doc.root().child("mpc");
  const std::vector<YamlNode> costs = mpc.list("costs");
  ASSERT_EQ(costs.size(), 3u);
  EXPECT_EQ(costs[1].keyPath(), "mpc.costs[1]");
  EXPECT_EQ(costs[1].line(), 5);
  EXPECT_EQ(costs[0].string("name"), "track");
  EXPECT_EQ(costs[0].number("weight", nonNegative()), 1.0);
  EXPECT_EQ(errorOf([&] { costs[1].number("weight", nonNegative()); }),
            "cfg.yaml:6: mpc.costs[1].weight: must be >= 0, got -2");
  EXPECT_EQ(errorOf([&] { costs[1].numbers("targets"); }),
            "cfg.yaml:9: mpc.costs[1].targets[1]: expected a number, got 'oops'");
  EXPECT_EQ(errorOf([&] { costs[2].number("weight"); }),
            "cfg.yaml:10: mpc.costs[2].weight: missing key");
  EXPECT_EQ(errorOf([&] { mpc.list("bad_items"); }),
            "cfg.yaml:12: mpc.bad_items[0]: expected a map, got '3'");
  EXPECT_EQ(errorOf([&] { mpc.numbers("q0", 2); }),
            "cfg.yaml:13: mpc.q0: expected 2 numbers, got 3");
  EXPECT_EQ(errorOf([&] { mpc.numbers("q0", 3, inRange(0, 2)); }),
            "cfg.yaml:13: mpc.q0[2]: must be in [0, 2], got 3");
  // Unknown keys inside list items carry the item index; items are checked in file order.
  costs[1].number("weight");
  // (targets was marked used by the failed read above)
  costs[2].string("name");
  costs[2].numberOr("weight", 1.0);
  mpc.numbers("q0");
  mpc.has("bad_items");
  EXPECT_EQ(errorOf([&] { mpc.finish(); }), "cfg.yaml:5: mpc.costs[1].name: unknown key");
  costs[1].string("name");
  EXPECT_EQ(errorOf([&] { mpc.finish(); }),
            "cfg.yaml:10: mpc.costs[2].wieght: unknown key (did you mean 'weight'?)");
}

TEST(YamlConfig, SyntaxErrorLine) {
  EXPECT_EQ(errorOf([] { load("a: 1\nb: [1, 2\nc: 3\n"); }),
            "cfg.yaml:3: invalid YAML: end of sequence flow not found");
  EXPECT_EQ(errorOf([] { load("a: 1\n b: 2\n"); }), "cfg.yaml:2: invalid YAML: illegal map value");
  const aimpc::testing::UniqueTempDir dir("config_test");
  const std::string file = dir.write("bad.yaml", "solver:\n  a: 1\n\tb: 2\n");
  EXPECT_EQ(errorOf([&] { loadYamlFile(file); }),
            file + ":3: invalid YAML: illegal tab when looking for indentation");
}

TEST(YamlConfig, MissingFile) {
  EXPECT_EQ(errorOf([] { loadYamlFile("/nonexistent/dir/mpc.yaml"); }),
            "/nonexistent/dir/mpc.yaml: cannot open file");
  const aimpc::testing::UniqueTempDir dir("config_missing_file");
  EXPECT_EQ(errorOf([&] { loadYamlFile(dir.path().string()); }),
            dir.path().string() + ": cannot open file");
}

// Assignments over a file (aimpc run --set): new and existing keys, nested maps created, the
// value checked by the readers as if it were in the file (without the file's line for it), and
// malformed assignments named.
TEST(YamlConfig, AssignmentsOverAFile) {
  const aimpc::testing::UniqueTempDir dir("config_test");
  const std::string file = dir.write("s.yaml", "door:\n  weight: 1.0e5\n  side: left\n");
  const YamlDocument doc =
      loadYamlFile(file, {"door.weight=1e3", "door.scene.yaw_deg=25", "extra=[1, 2]"});
  const YamlNode door = doc.root().child("door");
  EXPECT_EQ(door.number("weight"), 1e3);
  EXPECT_EQ(door.string("side"), "left");
  EXPECT_EQ(door.child("scene").number("yaw_deg"), 25.0);
  EXPECT_EQ(doc.root().numbers("extra", 2), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(errorOf([&] {
              loadYamlFile(file, {"door.weight=abc"}).root().child("door").number("weight");
            }),
            file + ": door.weight: expected a number, got 'abc'");
  EXPECT_EQ(errorOf([&] { loadYamlFile(file, {"door.weight"}); }),
            file + ": --set: expected key.path=value, got 'door.weight'");
  EXPECT_EQ(errorOf([&] { loadYamlFile(file, {"door.side.x=1"}); }),
            file + ": --set: 'door.side' is not a map");
  EXPECT_EQ(errorOf([&] { loadYamlFile(file, {"door..x=1"}); }),
            file + ": --set: expected key.path=value, got 'door..x=1'");
}

TEST(YamlConfig, LoadsFile) {
  const aimpc::testing::UniqueTempDir dir("config_test");
  const std::string file = dir.write("mpc.yaml", "horizon: 1.5\nsteps: 0\n");
  const YamlDocument doc = loadYamlFile(file);
  EXPECT_EQ(doc.file(), file);
  EXPECT_EQ(doc.root().number("horizon"), 1.5);
  EXPECT_EQ(errorOf([&] { doc.root().integer("steps", 1); }),
            file + ":2: steps: must be >= 1, got 0");
}

TEST(YamlConfig, StructuralChecks) {
  EXPECT_EQ(errorOf([] { load("a: 1\nb: 2\na: 3\n"); }),
            "cfg.yaml:3: a: duplicate key (first at line 1)");
  EXPECT_EQ(errorOf([] { load("s:\n  x: 1\n  x: 2\n"); }),
            "cfg.yaml:3: s.x: duplicate key (first at line 2)");
  EXPECT_EQ(errorOf([] { load("a: 1\n---\nb: 2\n"); }),
            "cfg.yaml:3: expected a single YAML document");
  EXPECT_EQ(errorOf([] { load("- 1\n- 2\n"); }),
            "cfg.yaml:1: expected a map at the top level, got a sequence");
  EXPECT_EQ(errorOf([] { load("just text\n"); }),
            "cfg.yaml:1: expected a map at the top level, got 'just text'");
  EXPECT_EQ(errorOf([] { load("s:\n  a.b: 1\n"); }),
            "cfg.yaml:2: s.a.b: key must not contain '.', '[' or ']'");
  EXPECT_EQ(errorOf([] { load("? [a, b]\n: 1\n"); }),
            "cfg.yaml:1: expected a scalar key, got a sequence");
  const std::string recursive = errorOf([] { load("a: &x\n  b: *x\n"); });
  EXPECT_EQ(recursive.substr(0, 18), "cfg.yaml:2: a.b.b.");
  EXPECT_TRUE(recursive.ends_with(": nesting deeper than 64 levels (recursive alias?)"))
      << recursive;
  // An empty or comment-only file is an empty map.
  EXPECT_NO_THROW(load("").finish());
  EXPECT_EQ(load("# nothing\n").root().numberOr("x", 2.0), 2.0);
}

// Finding: a 9-line "billion laughs" (each level an anchored list of nine aliases of the level
// before: 9^9 strings) hung the loader in its walk of the expanded tree. The parser's events are
// counted first, each alias as the size of what it repeats, and the load stops at the limit.
// Level i of a "billion laughs": an anchored list of nine aliases of level i - 1 (of "x" at 0).
std::string bombLevel(int level) {
  const char name = static_cast<char>('a' + level);
  std::string list;
  list.append("&").push_back(name);
  list.append(" [");
  for (int i = 0; i < 9; ++i) {
    if (i > 0) list.append(", ");
    if (level == 0) {
      list.append("\"x\"");
    } else {
      list.push_back('*');
      list.push_back(static_cast<char>(name - 1));
    }
  }
  list.append("]");
  return list;
}

TEST(YamlConfig, AliasBombIsRefusedQuickly) {
  std::string bomb;  // a: &a ["x", ...], b: &b [*a, ...], ..., i: &i [*h, ...]: 9^9 strings
  for (int level = 0; level < 9; ++level) {
    bomb.push_back(static_cast<char>('a' + level));
    bomb.append(": ").append(bombLevel(level)).append("\n");
  }
  try {
    load(bomb);
    FAIL() << "the alias bomb loaded";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("nodes with aliases expanded"), std::string::npos) << what;
    EXPECT_NE(what.find("alias bomb"), std::string::npos) << what;
    EXPECT_EQ(what.rfind("cfg.yaml:", 0), 0u) << what;
    EXPECT_GT(e.line(), 1);  // the alias that crossed the limit
    EXPECT_LE(e.line(), 9);
  }
  // The same bomb as a --set value (parsed apart from the file): the tree walk's budget.
  const aimpc::testing::UniqueTempDir dir("config_alias_bomb");
  const std::string file = dir.write("s.yaml", "a: 1\n");
  std::string value = "[";  // the same levels as one flow sequence
  for (int level = 0; level < 9; ++level)
    value.append(level > 0 ? ", " : "").append(bombLevel(level));
  value.append("]");
  const std::string set_error = errorOf([&] { loadYamlFile(file, {"bomb=" + value}); });
  EXPECT_NE(set_error.find("nodes with aliases expanded"), std::string::npos) << set_error;
  // More aliases than the limit, each small.
  std::string many = "a: &a 1\nb: [";
  for (int i = 0; i <= kMaxYamlAliases; ++i)
    many += (i ? ", " : "") + std::string("*a");
  many += "]\n";
  EXPECT_EQ(errorOf([&] { load(many); }), "cfg.yaml:2: more than 1000 aliases");
  // Honest anchors and aliases still load.
  const YamlDocument doc = load("gains: &g {k: 1.5, d: 0.5}\ncopy: *g\nlist: [*g, *g]\n");
  EXPECT_EQ(doc.root().child("copy").number("k"), 1.5);
  EXPECT_EQ(doc.root().list("list").size(), 2u);
}

// Finding: `duration: "9.0"` was read as the number 9. A quoted scalar (or one tagged !!str) is
// a string: an error where a number, an integer or a boolean is expected; a string reader takes it.
TEST(YamlConfig, QuotedNumberIsAString) {
  const YamlDocument doc = load(
      "duration: \"9.0\"\n"
      "steps: '3'\n"
      "flag: \"true\"\n"
      "tagged: !!str 5\n"
      "weights: [1, \"2\"]\n"
      "plain: 9.0\n"
      "name: \"ballbot\"\n");
  const YamlNode root = doc.root();
  EXPECT_EQ(errorOf([&] { root.number("duration"); }),
            "cfg.yaml:1: duration: expected a number, got the quoted string \"9.0\"");
  EXPECT_EQ(errorOf([&] { root.numberOr("duration", 1.0); }),
            "cfg.yaml:1: duration: expected a number, got the quoted string \"9.0\"");
  EXPECT_EQ(errorOf([&] { root.integer("steps"); }),
            "cfg.yaml:2: steps: expected an integer, got the quoted string \"3\"");
  EXPECT_EQ(errorOf([&] { root.boolean("flag"); }),
            "cfg.yaml:3: flag: expected true or false, got the quoted string \"true\"");
  EXPECT_EQ(errorOf([&] { root.number("tagged"); }),
            "cfg.yaml:4: tagged: expected a number, got the string '5' (tagged !!str)");
  EXPECT_EQ(errorOf([&] { root.numbers("weights"); }),
            "cfg.yaml:5: weights[1]: expected a number, got the quoted string \"2\"");
  EXPECT_EQ(root.number("plain"), 9.0);
  EXPECT_EQ(root.string("name"), "ballbot");
  EXPECT_EQ(root.string("duration"), "9.0");  // a string it is
}

// Finding: only the first error of a file was reported. Within an ErrorCollector every reader
// records its error and goes on (a mistyped map's keys are not reported again); check() throws
// one ConfigError listing all as file:line: key.path: message, unknown keys first, then by line.
TEST(YamlConfig, EveryErrorOfAFileIsReportedWithFileLineAndKey) {
  const aimpc::testing::UniqueTempDir dir("config_every_error");
  const std::string file = dir.write("settings.yaml",
                                     "horizon: fast\n"       // 1: not a number
                                     "solver:\n"             // 2: max_iterations missing
                                     "  tolerance: -1\n"     // 3: out of range
                                     "  line_search: 3\n"    // 4: not a map
                                     "  max_iteratons: 5\n"  // 5: unknown
                                     "weights: [1, x]\n"     // 6: element
                                     "steps: 4\n");          // 7: fine
  const YamlDocument doc = loadYamlFile(file);
  const YamlNode root = doc.root();
  std::string what;
  try {
    const ErrorCollector errors(root);
    EXPECT_EQ(root.number("horizon", inRange(0.5, 1.5)), 1.0);  // a placeholder in the range
    const YamlNode solver = root.child("solver");
    EXPECT_EQ(solver.number("tolerance", positive()), 1.0);
    const YamlNode line_search = solver.child("line_search");
    EXPECT_EQ(line_search.numberOr("min_step", 0.1), 0.1);  // quiet: the map is reported
    line_search.number("max_step");                         // not a second error
    EXPECT_EQ(solver.integer("max_iterations", 1, 100), 1);
    EXPECT_EQ(root.numbers("weights", 2), (std::vector<double>{0.0, 0.0}));
    EXPECT_EQ(root.integer("steps", 1, 10), 4);
    root.string("name");
    EXPECT_EQ(root.errorCount(), 6);
    doc.finish();
    errors.check();
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    what = e.what();
    EXPECT_EQ(e.errors().size(), 7u);
    EXPECT_EQ(e.line(), 5);  // the first one's
    EXPECT_EQ(e.keyPath(), "solver.max_iteratons");
  }
  EXPECT_EQ(what,
            file + ":5: solver.max_iteratons: unknown key (did you mean 'max_iterations'?)\n" +
                file + ":1: horizon: expected a number, got 'fast'\n" + file +
                ":2: solver.max_iterations: missing key\n" + file +
                ":3: solver.tolerance: must be > 0, got -1\n" + file +
                ":4: solver.line_search: expected a map, got '3'\n" + file +
                ":6: weights[1]: expected a number, got 'x'\n" + file + ": name: missing key");
  // Outside a collector (it has ended) the first error throws at once, alone.
  EXPECT_EQ(errorOf([&] { root.number("horizon"); }),
            file + ":1: horizon: expected a number, got 'fast'");
  // fail() within a collector throws everything recorded so far, itself included.
  try {
    const ErrorCollector errors(root);
    root.number("horizon");
    root.fail("steps", "inconsistent");
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), file + ":1: horizon: expected a number, got 'fast'\n" + file +
                                         ":7: steps: inconsistent");
  }
  // A hundred errors are listed, the others counted.
  std::string keys;
  for (int i = 0; i < 150; ++i)
    keys.append("unknown_").append(std::to_string(i)).append(": 1\n");
  const YamlDocument many = load(keys);
  try {
    const ErrorCollector errors(many.root());
    many.finish();
    errors.check();
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.errors().size(), 101u);
    EXPECT_EQ(std::string(e.errors()[99].what()), "cfg.yaml:100: unknown_99: unknown key");
    EXPECT_EQ(std::string(e.errors()[100].what()), "cfg.yaml: and 50 more errors");
  }
  // Structural errors of a file: all of them at load time.
  EXPECT_EQ(errorOf([] { load("a: 1\nb: 2\na: 3\nc.d: 4\nb: 5\n"); }),
            "cfg.yaml:3: a: duplicate key (first at line 1)\n"
            "cfg.yaml:4: c.d: key must not contain '.', '[' or ']'\n"
            "cfg.yaml:5: b: duplicate key (first at line 2)");
}

// Finding: a misspelled required key said only "duration: missing key". The unknown key comes
// first with the closest key the map was asked for (edit distance <= max(2, length / 3)).
TEST(YamlConfig, UnknownKeySuggestsTheClosestKnownKey) {
  const YamlDocument doc = load(
      "name: t\n"
      "durration: 9.0\n"
      "positon_weight: 1\n"
      "ofset_obsrver_gian: 5\n"
      "verbose: true\n");
  const YamlNode root = doc.root();
  std::string what;
  try {
    const ErrorCollector errors(root);
    root.string("name");
    root.number("duration", positive());
    root.numberOr("position_weight", 1.0);
    root.numberOr("orientation_weight", 1.0);
    root.numberOr("positions", 1.0);
    root.numberOr("offset_observer_gain", 0.0);
    root.finish();
    errors.check();
  } catch (const ConfigError& e) {
    what = e.what();
  }
  EXPECT_EQ(what,
            "cfg.yaml:2: durration: unknown key (did you mean 'duration'?)\n"
            "cfg.yaml:3: positon_weight: unknown key (did you mean 'position_weight'?)\n"
            // distance 3, a sixth of its 18 letters
            "cfg.yaml:4: ofset_obsrver_gian: unknown key (did you mean 'offset_observer_gain'?)\n"
            "cfg.yaml:5: verbose: unknown key\n"
            "cfg.yaml: duration: missing key");
}

TEST(YamlConfig, Defaults) {
  const YamlDocument doc = load(
      "solver:\n"
      "  tolerance: 1e-8\n");
  const YamlNode root = doc.root();
  const YamlNode solver = root.child("solver");
  EXPECT_EQ(solver.numberOr("tolerance", 1e-6, positive()), 1e-8);
  EXPECT_EQ(solver.numberOr("min_step", 1e-4, positive()), 1e-4);
  EXPECT_EQ(solver.integerOr("max_iterations", 50, 1, 1000), 50);
  EXPECT_TRUE(solver.booleanOr("warm_start", true));
  EXPECT_EQ(solver.stringOr("name", "default"), "default");
  EXPECT_EQ(solver.choiceOr("method", "sqp", {"sqp", "ddp"}), "sqp");
  EXPECT_EQ(solver.numbersOr("q0", {0.0, 1.0}, 2), (std::vector<double>{0.0, 1.0}));
  const YamlNode absent = root.optionalChild("line_search");
  EXPECT_EQ(absent.keyPath(), "line_search");
  EXPECT_EQ(absent.numberOr("shrink", 0.5, inRange(0, 1)), 0.5);
  EXPECT_EQ(errorOf([&] { absent.number("required"); }),
            "cfg.yaml: line_search.required: missing key");
  EXPECT_EQ(root.optionalChild("solver").numberOr("tolerance", 1.0), 1e-8);
  EXPECT_EQ(errorOf([&] { solver.optionalChild("tolerance"); }),
            "cfg.yaml:2: solver.tolerance: expected a map, got '1e-8'");
  EXPECT_NO_THROW(doc.finish());
}

TEST(YamlConfig, FailBlamesKey) {
  const YamlDocument doc = load(
      "solver:\n"
      "  min_step: 2\n"
      "  max_step: 1\n");
  const YamlNode solver = doc.root().child("solver");
  EXPECT_EQ(errorOf([&] { solver.fail("min_step", "must be <= max_step (1)"); }),
            "cfg.yaml:2: solver.min_step: must be <= max_step (1)");
  EXPECT_EQ(errorOf([&] { solver.fail("", "inconsistent"); }), "cfg.yaml:1: solver: inconsistent");
  EXPECT_EQ(errorOf([&] { solver.fail("shrink", "needed"); }), "cfg.yaml:1: solver.shrink: needed");
}

TEST(YamlConfig, EffectiveYamlRoundTrip) {
  const std::string text =
      "# tuned\n"
      "horizon: 1.5\n"
      "steps: 40\n"
      "solver:\n"
      "  tolerance: 1e-8\n"
      "  method: ddp\n"
      "costs:\n"
      "  - name: \"track: pose\"\n"
      "    weight: 0.1\n"
      "  - name: effort\n"
      "q0: [0, 0.3333333333333333, -2]\n";
  struct Values {
    double horizon, tolerance, min_step, third, weight0, weight1, shrink;
    int steps, iterations;
    bool warm;
    std::string method, name0, name1;
    std::vector<double> q0;
  };
  const auto read = [](const YamlDocument& doc) {
    Values v;
    const YamlNode root = doc.root();
    v.horizon = root.number("horizon", positive());
    v.steps = root.integer("steps", 1, 1000);
    const YamlNode solver = root.child("solver");
    v.tolerance = solver.number("tolerance", positive());
    v.min_step = solver.numberOr("min_step", 1.0 / 3.0, positive());
    v.iterations = solver.integerOr("max_iterations", 50, 1, 1000);
    v.warm = solver.booleanOr("warm_start", true);
    v.method = solver.choice("method", {"sqp", "ddp"});
    const std::vector<YamlNode> costs = root.list("costs");
    v.name0 = costs.at(0).string("name");
    v.weight0 = costs.at(0).numberOr("weight", 1.0, nonNegative());
    v.name1 = costs.at(1).string("name");
    v.weight1 = costs.at(1).numberOr("weight", 2.0, nonNegative());
    v.q0 = root.numbers("q0", 3);
    v.shrink = root.optionalChild("line_search").numberOr("shrink", 0.5);
    v.third = v.q0[1];
    doc.finish();
    return v;
  };
  const YamlDocument doc = load(text);
  const Values first = read(doc);
  const std::string effective = effectiveYaml(doc);
  EXPECT_EQ(effective,
            "horizon: 1.5\n"
            "steps: 40\n"
            "solver:\n"
            "  tolerance: 1e-08\n"
            "  min_step: 0.3333333333333333\n"
            "  max_iterations: 50\n"
            "  warm_start: true\n"
            "  method: \"ddp\"\n"
            "costs:\n"
            "  - name: \"track: pose\"\n"
            "    weight: 0.1\n"
            "  - name: \"effort\"\n"
            "    weight: 2.0\n"
            "q0: [0.0, 0.3333333333333333, -2.0]\n"
            "line_search:\n"
            "  shrink: 0.5\n");
  const YamlDocument again = loadYamlString(effective, "effective.yaml");
  const Values second = read(again);
  EXPECT_EQ(second.horizon, first.horizon);
  EXPECT_EQ(second.steps, first.steps);
  EXPECT_EQ(second.tolerance, first.tolerance);
  EXPECT_EQ(second.min_step, 1.0 / 3.0);
  EXPECT_EQ(second.iterations, 50);
  EXPECT_EQ(second.warm, true);
  EXPECT_EQ(second.method, "ddp");
  EXPECT_EQ(second.name0, "track: pose");
  EXPECT_EQ(second.weight0, 0.1);
  EXPECT_EQ(second.name1, "effort");
  EXPECT_EQ(second.weight1, 2.0);
  EXPECT_EQ(second.q0, first.q0);
  EXPECT_EQ(second.shrink, 0.5);
  EXPECT_EQ(second.third, 1.0 / 3.0);
  EXPECT_EQ(effectiveYaml(again), effective);  // a fixed point
}

TEST(ConfigWriter, WritesNestedYaml) {
  ConfigWriter w;
  EXPECT_TRUE(w.empty());
  EXPECT_EQ(w.toYaml(), "{}\n");
  w.setNumber("a.b", 0.1);
  w.setInteger("a.n", -3);
  w.setMap("a.empty");
  w.setList("items", 0);
  w.setString("l[1].s", "x\"y");
  w.setBoolean("l[0].flag", false);
  w.setStrings("names", {"p", "q"});
  w.setNumbers("v", {});
  w.setNumber("a.b", 1e300);  // replaced in place
  w.setNumber("big", 1e21);
  w.setNumber("nan", std::nan(""));
  EXPECT_EQ(w.toYaml(),
            "a:\n"
            "  b: 1e+300\n"
            "  n: -3\n"
            "  empty: {}\n"
            "items: []\n"
            "l:\n"
            "  - flag: false\n"
            "  - s: \"x\\\"y\"\n"
            "names: [\"p\", \"q\"]\n"
            "v: []\n"
            "big: 1e+21\n"
            "nan: .nan\n");
  EXPECT_THROW(w.setNumber("a", 1.0), std::invalid_argument);        // a is a map
  EXPECT_THROW(w.setNumber("a.b.c", 1.0), std::invalid_argument);    // a.b is a value
  EXPECT_THROW(w.setNumbers("l", {1.0}), std::invalid_argument);     // l holds maps
  EXPECT_THROW(w.setNumber("x[0]", 1.0), std::invalid_argument);     // items must be maps
  EXPECT_THROW(w.setNumber("x..y", 1.0), std::invalid_argument);     // empty segment
  EXPECT_THROW(w.setNumber("x[-1].y", 1.0), std::invalid_argument);  // bad index
  EXPECT_EQ(formatNumber(1.0), "1.0");
  EXPECT_EQ(formatNumber(-0.0), "-0.0");
  EXPECT_EQ(formatNumber(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(formatNumber(-INFINITY), "-.inf");
}

}  // namespace
}  // namespace aimpc::config
