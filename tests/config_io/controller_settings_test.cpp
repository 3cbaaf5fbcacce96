// The shipped controller files load into the three controllers; bad values name key and line.
#include "aimpc/config/controller_settings.h"

#include <gtest/gtest.h>

namespace aimpc::config {
namespace {

TEST(ControllerSettings, ShippedFilesLoad) {
  for (const char* name : {"pd", "miac", "mrac"}) {
    const YamlDocument doc = loadYamlFile(controllerPath(name));
    const auto c = readController(doc.root(), 0.001);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->name(), name);
  }
}

TEST(ControllerSettings, RejectsBadValuesNamingTheKey) {
  const auto error = [](const std::string& yaml) -> std::string {
    try {
      readController(loadYamlString(yaml, "c.yaml").root(), 0.001);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error("controller: pd\npd:\n  stiffness: [1, 2, -3]\n  damping: [1, 1, 1]\n"),
            "c.yaml:3: pd.stiffness[2]: must be >= 0, got -3");
  EXPECT_EQ(error("controller: lqr\n"),
            "c.yaml:1: controller: must be one of pd, miac, mrac, got 'lqr'");
  EXPECT_EQ(error("controller: mrac\nmrac:\n  lambda: 3\n"), "c.yaml:2: mrac.k_s: missing key");
}

}  // namespace
}  // namespace aimpc::config
