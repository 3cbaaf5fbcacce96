#include "aimpc/config/fault_settings.h"

#include <string>

namespace aimpc::config {

std::vector<sim::Fault> readFaults(const YamlNode& node, std::string_view key) {
  std::vector<sim::Fault> out;
  if (!node.has(key)) return out;
  using K = sim::FaultKind;
  const std::vector<std::string> kinds{"dropout_hold", "dropout",    "nan",        "inf",
                                       "spike",        "frozen",     "bias",       "noise",
                                       "push",         "weak_motor", "dead_motor", "saturation",
                                       "mpc_stall",    "mpc_failure"};
  for (const YamlNode& item : node.list(key)) {
    sim::Fault f;
    const std::string kind = item.choice("kind", kinds);
    for (std::size_t i = 0; i < kinds.size(); ++i)
      if (kinds[i] == kind) f.kind = static_cast<K>(i);
    f.start = item.number("start", inRange(0.0, 3600.0));
    f.duration = item.number("duration", Range{0.0, 3600.0, false, true});
    const bool sensor = static_cast<int>(f.kind) <= static_cast<int>(K::kNoise);
    if (sensor) {
      const std::vector<std::string> channels{"arm_encoders", "wheel_encoders", "imu",
                                              "torque_sensors", "force_sensor"};
      const std::string c = item.choice("channel", channels);
      for (std::size_t i = 0; i < channels.size(); ++i)
        if (channels[i] == c) f.channel = static_cast<sim::SensorChannel>(i);
      if (f.kind == K::kSpike || f.kind == K::kBias)
        f.magnitude = item.number("magnitude", inRange(-1e4, 1e4));
      if (f.kind == K::kNoise) f.magnitude = item.number("magnitude", inRange(0.0, 1e4));
    }
    if (f.kind == K::kPush) {
      f.target = item.choice("target", {"base", "gripper"}) == "base" ? sim::PushTarget::kBase
                                                                      : sim::PushTarget::kGripper;
      const std::vector<double> v = item.numbers("force", 3, inRange(-2000.0, 2000.0));
      f.force = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    if (f.kind == K::kWeakMotor || f.kind == K::kDeadMotor || f.kind == K::kSaturation)
      f.input = item.string("input");
    if (f.kind == K::kWeakMotor) f.scale = item.number("scale", inRange(0.0, 1.0));
    if (f.kind == K::kSaturation) f.limit = item.number("limit", inRange(0.0, 1e4));
    item.finish();
    out.push_back(f);
  }
  return out;
}

}  // namespace aimpc::config
