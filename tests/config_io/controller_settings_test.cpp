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

TEST(ControllerSettings, ShippedPdGainsAreStiffAlongTheTaskAndCompliantRadially) {
  // paper V.B: "higher compliance in the radial direction"; the axes are named in the file
  const YamlDocument doc = loadYamlFile(controllerPath("pd"));
  const YamlNode pd = doc.root().child("pd").child("stiffness");
  EXPECT_GT(pd.number("tangential"), pd.number("radial"));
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
  const std::string damping = "  damping: {tangential: 1, radial: 1, vertical: 1}\n";
  EXPECT_EQ(error("controller: pd\npd:\n  stiffness: {tangential: 1, radial: 2, vertical: -3}\n" +
                  damping),
            "c.yaml:3: pd.stiffness.vertical: must be >= 0, got -3");
  EXPECT_EQ(error("controller: pd\npd:\n  stiffness: {tangential: 1, radial: 2}\n" + damping),
            "c.yaml:3: pd.stiffness.vertical: missing key");
  EXPECT_EQ(error("controller: pd\npd:\n  stiffness: {tangential: 1, radial: 2, vertical: 3, "
                  "radiall: 4}\n" +
                  damping)
                .substr(0, 30),
            "c.yaml:3: pd.stiffness.radiall");
  // the positional list of earlier versions: which axis is which is not said
  EXPECT_EQ(error("controller: pd\npd:\n  stiffness: [1, 2, 3]\n" + damping),
            "c.yaml:3: pd.stiffness: expected a map {tangential, radial, vertical} (the gains "
            "along the manipulation direction, across it horizontally, and along the third axis)");
  EXPECT_EQ(error("controller: lqr\n"),
            "c.yaml:1: controller: must be one of pd, miac, mrac, got 'lqr'");
  EXPECT_EQ(error("controller: mrac\nmrac:\n  lambda: 3\n"),
            "c.yaml:2: mrac.k_s: missing key\n"  // every one at once
            "c.yaml:2: mrac.k_pi_inv: missing key\n"
            "c.yaml:2: mrac.initial_estimate: missing key\n"
            "c.yaml:2: mrac.max_impedance: missing key\n"
            "c.yaml:2: mrac.max_static_force: missing key");
}

}  // namespace
}  // namespace aimpc::config
