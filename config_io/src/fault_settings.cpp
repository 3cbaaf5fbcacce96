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

control::SafetySettings readSafety(const YamlNode& node, std::string_view key) {
  control::SafetySettings s;
  if (!node.has(key)) return s;
  const YamlNode n = node.child(key);
  s.enabled = n.booleanOr("enabled", s.enabled);
  s.max_policy_age = n.numberOr("max_policy_age", s.max_policy_age, Range{0.0, 10.0, false, true});
  s.max_failed_updates = n.integerOr("max_failed_updates", s.max_failed_updates, 1, 100000);
  s.max_bad_reading_time =
      n.numberOr("max_bad_reading_time", s.max_bad_reading_time, Range{0.0, 10.0, false, true});
  s.max_tilt_deg = n.numberOr("max_tilt_deg", s.max_tilt_deg, Range{0.0, 90.0, false, true});
  s.max_tilt_rate_deg_s =
      n.numberOr("max_tilt_rate_deg_s", s.max_tilt_rate_deg_s, Range{0.0, 1e4, false, true});
  s.max_force = n.numberOr("max_force", s.max_force, Range{0.0, 1e4, false, true});
  s.force_time = n.numberOr("force_time", s.force_time, Range{0.0, 60.0, false, true});
  s.max_force_peak = n.numberOr("max_force_peak", s.max_force_peak, Range{0.0, 1e4, false, true});
  s.force_peak_time =
      n.numberOr("force_peak_time", s.force_peak_time, Range{0.0, 60.0, false, true});
  s.max_saturation_time =
      n.numberOr("max_saturation_time", s.max_saturation_time, Range{0.0, 60.0, false, true});
  s.max_gated_time = n.numberOr("max_gated_time", s.max_gated_time, Range{0.0, 60.0, false, true});
  s.max_free_force = n.numberOr("max_free_force", s.max_free_force, Range{0.0, 1e4, false, true});
  s.max_tracking_error =
      n.numberOr("max_tracking_error", s.max_tracking_error, Range{0.0, 10.0, false, true});
  s.tracking_time = n.numberOr("tracking_time", s.tracking_time, Range{0.0, 60.0, false, true});
  n.finish();
  return s;
}

}  // namespace aimpc::config
