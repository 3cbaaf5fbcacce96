// The shipped config/mpc.yaml loads into MpcSettings; bad values are rejected naming key and line.
#include "aimpc/config/mpc_settings.h"

#include <gtest/gtest.h>

namespace aimpc::config {
namespace {

TEST(MpcSettings, ShippedFileLoads) {
  const YamlDocument doc = loadYamlFile(configDirectory() + "/mpc.yaml");
  const mpc::MpcSettings s = readMpcSettings(doc.root());
  EXPECT_EQ(s.grid.intervals(), 40);
  EXPECT_NEAR(s.grid.horizon(), 1.5, 1e-12);
  EXPECT_NEAR(s.grid.steps.front(), 0.02, 1e-3);
  EXPECT_EQ(s.iterations_per_update, 1);
  EXPECT_DOUBLE_EQ(s.solver.min_step, 0.1);
  EXPECT_DOUBLE_EQ(s.solver.max_integration_step, 0.03);
}

std::string errorOf(const std::string& yaml) {
  try {
    readMpcSettings(loadYamlString(yaml, "mpc.yaml").root());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

const char* kValid = R"(horizon: 1.5
grid:
  intervals: 30
  first_step: 0.01
  max_integration_step: 0.03
iterations_per_update: 1
solver:
  threads: 1
  relative_cost_tolerance: 1.0e-3
  line_search: {min_step: 0.1, step_factor: 0.5, armijo: 1.0e-4}
  regularization: {initial: 1.0e-6, min: 1.0e-8, max: 1.0e8, factor: 10}
)";

TEST(MpcSettings, RejectsBadValuesNamingTheKey) {
  EXPECT_EQ(errorOf(kValid), "no error");
  std::string s = kValid;
  EXPECT_EQ(errorOf(std::string(s).replace(s.find("horizon: 1.5"), 12, "horizon: -1")),
            "mpc.yaml:1: horizon: must be in [0.01, 10], got -1");
  EXPECT_EQ(errorOf(std::string(s).replace(s.find("first_step: 0.01"), 16, "first_step: 0.1")),
            "mpc.yaml:4: grid.first_step: first_step * intervals exceeds the horizon");
  EXPECT_EQ(errorOf(std::string(s).replace(s.find("max_integration_step: 0.03"), 26,
                                           "max_integration_step: -0.01")),
            "mpc.yaml:5: grid.max_integration_step: must be in [0, 1], got -0.01");
  // the misspelled key first, then the missing one it explains
  EXPECT_EQ(errorOf(std::string(s).replace(s.find("threads: 1"), 10, "thread: 1")),
            "mpc.yaml:8: solver.thread: unknown key (did you mean 'threads'?)\n"
            "mpc.yaml:7: solver.threads: missing key");
  EXPECT_EQ(errorOf(s + "horizn: 2\n"),
            "mpc.yaml:12: horizn: unknown key (did you mean 'horizon'?)");
  EXPECT_EQ(errorOf(std::string(s).replace(s.find("armijo: 1.0e-4"), 14, "armijo: .nan")),
            "mpc.yaml:10: solver.line_search.armijo: must be finite");
  const std::string with_algorithm =
      std::string(s).replace(s.find("threads: 1"), 10, "threads: 1\n  algorithm: ilqr");
  EXPECT_EQ(errorOf(with_algorithm).substr(0, 39), "mpc.yaml:9: solver.algorithm: must be o");
  EXPECT_NE(errorOf(with_algorithm).find("slq"), std::string::npos) << errorOf(with_algorithm);
  EXPECT_NE(errorOf(with_algorithm).find("sqp"), std::string::npos) << errorOf(with_algorithm);
}

// solver.algorithm picks the solver (optional: SLQ without it, as the paper).
TEST(MpcSettings, AlgorithmSelectsTheSolver) {
  std::string s = kValid;
  EXPECT_EQ(readMpcSettings(loadYamlString(s, "mpc.yaml").root()).solver.algorithm,
            solver::Algorithm::kSlq);
  std::string node = s;
  node.replace(node.find("threads: 1"), 10, "threads: 1\n  linearization: node_rk4");
  EXPECT_EQ(readMpcSettings(loadYamlString(node, "mpc.yaml").root()).solver.linearization,
            solver::Linearization::kNodeRk4);
  node.replace(node.find("node_rk4"), 8, "midpoint_rk4");
  EXPECT_EQ(readMpcSettings(loadYamlString(node, "mpc.yaml").root()).solver.linearization,
            solver::Linearization::kMidpointRk4);
  const std::string slq = s;
  s.replace(s.find("threads: 1"), 10, "threads: 1\n  algorithm: sqp");
  EXPECT_EQ(readMpcSettings(loadYamlString(s, "mpc.yaml").root()).solver.algorithm,
            solver::Algorithm::kSqp);
  const std::string adaptive = "  adaptive_substeps: true\n";
  s.insert(s.find("iterations_per_update"), adaptive);
  EXPECT_TRUE(readMpcSettings(loadYamlString(s, "mpc.yaml").root()).solver.adaptive_substeps);
  std::string with_slq = slq;  // both solvers hold u over an interval: SLQ takes it too
  with_slq.insert(with_slq.find("iterations_per_update"), adaptive);
  const auto slq_settings = readMpcSettings(loadYamlString(with_slq, "mpc.yaml").root());
  EXPECT_TRUE(slq_settings.solver.adaptive_substeps);
  EXPECT_EQ(slq_settings.solver.algorithm, solver::Algorithm::kSlq);
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = kValid;
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// Finding: max_integration_step 1e-6 made 20000 RK4 substeps of every 20 ms interval (a run
// that hangs) and 1e-12 overflowed the int substep count (silently one step). A substep is 0
// (one per interval) or at least 0.1 ms.
TEST(MpcSettings, TinyIntegrationStepIsRefused) {
  const std::string step = "max_integration_step: 0.03";
  const std::string refused =
      "mpc.yaml:5: grid.max_integration_step: must be 0 (one RK4 step per interval) or in "
      "[1e-04, 1], got ";
  EXPECT_EQ(errorOf(with(step, "max_integration_step: 1e-6")), refused + "1e-06");
  EXPECT_EQ(errorOf(with(step, "max_integration_step: 1e-12")), refused + "1e-12");
  EXPECT_EQ(errorOf(with(step, "max_integration_step: 2")),
            "mpc.yaml:5: grid.max_integration_step: must be in [0, 1], got 2");
  EXPECT_EQ(errorOf(with(step, "max_integration_step: 0")), "no error");
  EXPECT_EQ(errorOf(with(step, "max_integration_step: 0.002")), "no error");  // 750 substeps
  // 0.1 ms is a valid substep, but not over a 1.5 s horizon: the work bound
  EXPECT_NE(errorOf(with(step, "max_integration_step: 1e-4"))
                .find("mpc.yaml:5: grid.max_integration_step: 30 intervals over 1.5 s with RK4 "
                      "substeps of at most 1e-04 s make 15"),
            std::string::npos)
      << errorOf(with(step, "max_integration_step: 1e-4"));
}

// Finding: intervals 100000 with first_step 1e-6 was inside the ranges and hung the first MPC
// update. The ranges are physical now, and the RK4 substeps of one update (substeps of a
// rollout times iterations_per_update) are bounded by kMaxSubstepsPerUpdate.
TEST(MpcSettings, WorkPerUpdateIsBounded) {
  EXPECT_EQ(
      errorOf(with("intervals: 30\n  first_step: 0.01", "intervals: 100000\n  first_step: 1e-6")),
      "mpc.yaml:3: grid.intervals: must be in [2, 1000], got 100000\n"
      "mpc.yaml:4: grid.first_step: must be in [1e-04, 1], got 1e-6");
  // Inside every range, too much work: 1000 intervals over 10 s in 0.1 ms substeps.
  std::string fine = with("horizon: 1.5", "horizon: 10");
  fine.replace(fine.find("intervals: 30"), 13, "intervals: 1000");
  fine.replace(fine.find("max_integration_step: 0.03"), 26, "max_integration_step: 1e-4");
  EXPECT_EQ(errorOf(fine),
            "mpc.yaml:5: grid.max_integration_step: 1000 intervals over 10 s with RK4 substeps "
            "of at most 1e-04 s make 100000 substeps per rollout, times 1 "
            "iterations_per_update = 100000 per MPC update; the limit is 10000 (a longer "
            "max_integration_step, fewer intervals or iterations)");
  // A cheap grid, too many iterations: blamed on iterations_per_update.
  const std::string many = errorOf(with("iterations_per_update: 1", "iterations_per_update: 1000"));
  EXPECT_EQ(many.rfind("mpc.yaml:6: iterations_per_update: 30 intervals over 1.5 s", 0), 0u)
      << many;
  EXPECT_NE(many.find("the limit is 10000"), std::string::npos) << many;
  // The shipped grid: 68 substeps per update.
  const mpc::MpcSettings shipped =
      readMpcSettings(loadYamlFile(configDirectory() + "/mpc.yaml").root());
  int substeps = 0;
  for (double h : shipped.grid.steps)
    substeps += solver::rk4Substeps(h, shipped.solver.max_integration_step);
  EXPECT_EQ(substeps, 68);
  EXPECT_LE(substeps * shipped.iterations_per_update, kMaxSubstepsPerUpdate / 100);
  // Line searches are bounded too: alpha from 1 by step_factor down to min_step.
  std::string slow = with("min_step: 0.1, step_factor: 0.5", "min_step: 1.0e-6, step_factor: 0.9");
  EXPECT_EQ(errorOf(slow),
            "mpc.yaml:10: solver.line_search.min_step: min_step 1e-06 and step_factor 0.9 make "
            "132 line-search rollouts; the limit is 30");
}

}  // namespace
}  // namespace aimpc::config
