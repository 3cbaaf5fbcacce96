// Scenario files: the shipped interaction scenarios load; a scenario's `profile:` section changes
// the selected profile's mismatch and noise; the door's scene overrides are read; bad values
// are rejected naming the key path.
#include "aimpc/config/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "aimpc/config/mpc_settings.h"

namespace aimpc::config {
namespace {

std::string errorOf(const std::string& text) {
  try {
    readScenario(loadYamlString(text, "s.yaml").root());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

const char* kBase = R"(name: t
task: balance
duration: 1.0
initial: {shoulder_pitch: 0.3, elbow: 0.6, base_pitch: 0.0}
loop: {mpc_period: 0.005, mpc_latency: 0.0, log_period: 0.01, fall_tilt_deg: 30.0,
       offset_observer_gain: 0.0, settle_time: 0.0}
)";

TEST(Scenario, ShippedInteractionScenariosLoad) {
  for (const char* name : {"push", "door_light", "door_heavy", "lift"}) {
    const YamlDocument doc = loadYamlFile(scenarioPath(name));
    const sim::Scenario s = readScenario(doc.root());
    EXPECT_EQ(s.name, name);
  }
  const sim::Scenario heavy = readScenario(loadYamlFile(scenarioPath("door_heavy")).root());
  ASSERT_TRUE(heavy.door_overrides.box_mass.has_value());
  EXPECT_DOUBLE_EQ(*heavy.door_overrides.box_mass, 4.2);
  EXPECT_FALSE(heavy.door_overrides.leaf_mass.has_value());
}

TEST(Scenario, ProfileSectionOverridesTheSelectedProfile) {
  const std::string text = std::string(kBase) +
                           "profile: {base_mass_scale: 1.2, imu_angle_noise: 0.002, "
                           "actuation_latency_ticks: 3}\n";
  const sim::Scenario s = readScenario(loadYamlString(text, "s.yaml").root());
  const sim::SimProfile p = sim::applyOverrides(sim::simProfile("hardware"), s.profile_overrides);
  EXPECT_DOUBLE_EQ(p.base_mass_scale, 1.2);
  EXPECT_DOUBLE_EQ(p.imu_angle_noise, 0.002);
  EXPECT_EQ(p.actuation_latency_ticks, 3);
  EXPECT_DOUBLE_EQ(p.torque_bias, 0.1);  // kept from the hardware profile
  EXPECT_EQ(p.name, "hardware+scenario");
  const sim::SimProfile plain = sim::applyOverrides(sim::simProfile("sim"), {});
  EXPECT_EQ(plain.name, "sim");
}

TEST(Scenario, BadProfileValuesNameTheKey) {
  EXPECT_NE(errorOf(std::string(kBase) + "profile: {base_mass_scale: 7.0}\n")
                .find("profile.base_mass_scale"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kBase) + "profile: {actuation_latency_ticks: 1.5}\n")
                .find("must be an integer"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kBase) + "profile: {imu_noise: 0.1}\n").find("imu_noise"),
            std::string::npos);
}

TEST(Scenario, HandleHeightOfTheSceneAndOfTheTask) {
  const sim::Scenario nominal = readScenario(loadYamlFile(scenarioPath("door_light")).root());
  EXPECT_TRUE(std::isnan(nominal.door_handle_height)) << "the handle is at the gripper";
  EXPECT_FALSE(nominal.door_overrides.handle_height.has_value());
  EXPECT_DOUBLE_EQ(control::graspTime(nominal), 0.0);

  const YamlDocument set = loadYamlFile(
      scenarioPath("door_light"),
      {"door.handle_height=0.9", "door.approach_time=1.5", "door.scene.handle_height=0.92"});
  const sim::Scenario s = readScenario(set.root());
  EXPECT_DOUBLE_EQ(s.door_handle_height, 0.9);
  EXPECT_DOUBLE_EQ(s.door_approach_time, 1.5);
  ASSERT_TRUE(s.door_overrides.handle_height.has_value());
  EXPECT_DOUBLE_EQ(*s.door_overrides.handle_height, 0.92);
  EXPECT_DOUBLE_EQ(control::graspTime(s), 1.5);

  const auto error = [](const std::vector<std::string>& assignments) {
    try {
      readScenario(loadYamlFile(scenarioPath("door_light"), assignments).root());
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  EXPECT_NE(error({"door.handle_height=5"}).find("door.handle_height"), std::string::npos);
  EXPECT_NE(error({"door.approach_time=0"}).find("door.approach_time"), std::string::npos);
  EXPECT_NE(error({"door.scene.handle_height=-1"}).find("door.scene.handle_height"),
            std::string::npos);
}

}  // namespace
}  // namespace aimpc::config
