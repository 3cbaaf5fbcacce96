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
  EXPECT_DOUBLE_EQ(s.slq.min_step, 0.1);
  EXPECT_DOUBLE_EQ(s.slq.max_integration_step, 0.03);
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
            "mpc.yaml:1: horizon: must be > 0, got -1");
  EXPECT_EQ(errorOf(std::string(s).replace(s.find("first_step: 0.01"), 16, "first_step: 0.1")),
            "mpc.yaml:4: grid.first_step: first_step * intervals exceeds the horizon");
  EXPECT_EQ(errorOf(std::string(s).replace(s.find("max_integration_step: 0.03"), 26,
                                           "max_integration_step: -0.01")),
            "mpc.yaml:5: grid.max_integration_step: must be >= 0, got -0.01");
  EXPECT_EQ(errorOf(std::string(s).replace(s.find("threads: 1"), 10, "thread: 1")),
            "mpc.yaml:7: solver.threads: missing key");
  EXPECT_EQ(errorOf(s + "horizn: 2\n"),
            "mpc.yaml:12: horizn: unknown key (did you mean 'horizon'?)");
  EXPECT_EQ(errorOf(std::string(s).replace(s.find("armijo: 1.0e-4"), 14, "armijo: .nan")),
            "mpc.yaml:10: solver.line_search.armijo: must be finite");
}

}  // namespace
}  // namespace aimpc::config
