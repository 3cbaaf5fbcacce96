#include "aimpc/config/scenario.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "aimpc/config/fault_settings.h"
#include "aimpc/config/mpc_settings.h"
#include "aimpc/sim/mujoco_handle.h"

namespace aimpc::config {
namespace {

Eigen::Vector3d vec3(const YamlNode& n, const char* key, const Range& r = any()) {
  const auto v = n.numbers(key, 3, r);
  return {v[0], v[1], v[2]};
}

// Times of a task [s] and the generous physical bounds of its motions.
constexpr double kMaxTime = 3600.0;
const Range kTime = Range{0.0, kMaxTime, false, true};       // a duration, (0, 1 h]
const Range kStart = inRange(0.0, kMaxTime);                 // a start time, [0, 1 h]
const Range kWeight = inRange(0.0, 1e9);                     // a cost weight
const Range kSpeed = Range{0.0, 10.0, false, true};          // [m/s] or [rad/s]
const Range kAcceleration = Range{0.0, 100.0, false, true};  // [m/s^2] or [rad/s^2]

// `scene:` names a model of the models folder (models/truth/<name>.xml), never a path.
void checkScene(const YamlNode& node, const std::string& scene) {
  const bool is_path = scene.find_first_of("/\\") != std::string::npos ||
                       scene.find("..") != std::string::npos || scene.front() == '~';
  if (is_path) {
    node.reject("scene",
                "must be a model name in models/truth (e.g. 'door' for "
                "models/truth/door.xml), not a path ('" +
                    scene +
                    "'); an explicit file is given with the --scene-file option of "
                    "aimpc run");
    return;
  }
  std::string dir;
  try {
    dir = sim::modelsDirectory() + "/truth";
  } catch (const std::runtime_error&) {
    return;  // no models folder found: the world reports it when it loads the scene
  }
  std::error_code error;
  const std::string file = dir + "/" + scene + ".xml";
  if (!std::filesystem::is_regular_file(file, error))
    node.reject("scene", "no model '" + scene + "' in models/truth (" + file +
                             " does not exist); an explicit file is given with the "
                             "--scene-file option of aimpc run");
}

std::string text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", x);
  return buffer;
}

}  // namespace

std::string scenarioPath(const std::string& s) {
  const bool is_path = s.find('/') != std::string::npos ||
                       (s.size() > 5 && s.compare(s.size() - 5, 5, ".yaml") == 0);
  return is_path ? s : configDirectory() + "/scenarios/" + s + ".yaml";
}

sim::Scenario readScenario(const YamlNode& node) {
  const ErrorCollector errors(node);
  sim::Scenario s;
  s.name = node.string("name");
  const int before = node.errorCount();
  const std::string task =
      node.choice("task", {"balance", "drive", "reach", "push", "door", "lift"});
  // An unknown task: its section is not known either, so unknown keys are not reported.
  const bool task_known = node.errorCount() == before;
  s.task = task == "balance" ? control::TaskType::kBalance
           : task == "drive" ? control::TaskType::kDrive
           : task == "reach" ? control::TaskType::kReach
           : task == "push"  ? control::TaskType::kPush
           : task == "door"  ? control::TaskType::kDoor
                             : control::TaskType::kLift;
  s.scene = node.stringOr("scene", "");
  if (!s.scene.empty()) checkScene(node, s.scene);
  s.duration = node.number("duration", Range{0.0, 3600.0, false, true});
  s.robot = node.stringOr("robot", "ballbot");
  if (node.has("initial")) {  // planning dof name -> value, over the robot's initial pose
    const YamlNode init = node.child("initial");
    for (const std::string& dof : init.keys())
      s.initial_pose[dof] = init.number(dof, inRange(-10.0, 10.0));
  }
  if (s.task == control::TaskType::kDrive) {
    const YamlNode drive = node.child("drive");
    const auto goal = drive.numbers("goal", 2, inRange(-100, 100));
    s.goal = {goal[0], goal[1]};
    s.move_time = drive.number("move_time", kTime);
  }
  if (s.task == control::TaskType::kReach) {
    const YamlNode reach = node.child("reach");
    s.reach_offset = vec3(reach, "offset", inRange(-1.0, 1.0));
    s.reach_period = reach.number("period", kTime);
    s.reach_start = reach.number("start", kStart);
    s.ee_position_weight = reach.number("position_weight", kWeight);
    s.ee_orientation_weight = reach.number("orientation_weight", kWeight);
  }
  if (s.task == control::TaskType::kPush) {
    const YamlNode push = node.child("push");
    s.push_distance = push.number("distance", Range{0.0, 5.0, false, true});
    s.push_max_velocity = push.number("max_velocity", kSpeed);
    s.push_max_acceleration = push.number("max_acceleration", kAcceleration);
    s.ee_position_weight = push.number("position_weight", kWeight);
    s.ee_orientation_weight = push.number("orientation_weight", kWeight);
  }
  if (s.task == control::TaskType::kDoor) {
    const YamlNode door = node.child("door");
    s.door_target_deg = door.number("target_deg", Range{0.0, 120.0, false, true});
    s.door_max_rate = door.number("max_rate", kSpeed);
    s.door_max_acceleration = door.number("max_acceleration", kAcceleration);
    s.door_nominal_radius = door.number("nominal_radius", inRange(0.2, 2.0));
    s.door_ball_arc = door.boolean("ball_arc");
    s.door_ball_weight = door.numberOr("ball_weight", 0.0, kWeight);
    s.door_measurement_std = door.numberOr("measurement_std", 1.2e-3, inRange(1e-5, 0.1));
    s.door_gate_nis = door.numberOr("gate_nis", s.door_gate_nis, inRange(1.0, 1e12));
    s.door_hinge_side = door.choiceOr("hinge_side", "left", {"left", "right"}) == "left" ? 1 : -1;
    s.door_direction_from_motion =
        door.numberOr("direction_from_motion", s.door_direction_from_motion, inRange(0.0, 0.3));
    s.door_yaw_std = door.numberOr("yaw_std", s.door_yaw_std, inRange(1e-6, 1.0));
    s.door_replan_time_constant =
        door.numberOr("replan_time_constant", s.door_replan_time_constant, inRange(0.0, 100.0));
    if (door.has("handle_height"))
      s.door_handle_height = door.number("handle_height", inRange(0.3, 2.0));
    s.door_approach_time =
        door.numberOr("approach_time", s.door_approach_time, Range{0.0, 30.0, false, true});
    s.ee_position_weight = door.number("position_weight", kWeight);
    s.ee_orientation_weight = door.number("orientation_weight", kWeight);
    if (door.has("scene")) {
      const YamlNode o = door.child("scene");
      sim::DoorSceneParameters& p = s.door_overrides;
      const auto opt = [&](const char* key, std::optional<double>& out, const Range& r) {
        if (o.has(key)) out = o.number(key, r);
      };
      opt("leaf_mass", p.leaf_mass, Range{0.0, 1000.0, false, true});
      opt("leaf_width", p.leaf_width, Range{0.0, 5.0, false, true});
      opt("leaf_height", p.leaf_height, Range{0.0, 5.0, false, true});
      opt("box_mass", p.box_mass, inRange(0.0, 1000.0));
      if (o.has("box_position")) p.box_position = vec3(o, "box_position", inRange(-3.0, 3.0));
      opt("hinge_damping", p.hinge_damping, inRange(0.0, 1e4));
      opt("hinge_frictionloss", p.hinge_frictionloss, inRange(0.0, 1e4));
      opt("hinge_stiffness", p.hinge_stiffness, inRange(0.0, 1e4));
      opt("handle_radius", p.handle_radius, Range{0.0, 5.0, false, true});
      opt("handle_height", p.handle_height, inRange(0.3, 2.0));
      p.hinge_side = o.choiceOr("hinge_side", "left", {"left", "right"}) == "left" ? 1 : -1;
      p.yaw = o.numberOr("yaw_deg", 0.0, inRange(-60.0, 60.0)) * M_PI / 180.0;
      o.finish();
    }
  }
  if (s.task == control::TaskType::kLift) {
    const YamlNode lift = node.child("lift");
    s.lift_height = lift.number("height", inRange(-1.0, 1.0));
    s.lift_start = lift.number("start", kStart);
    s.lift_max_velocity = lift.number("max_velocity", kSpeed);
    s.lift_max_acceleration = lift.number("max_acceleration", kAcceleration);
    s.ee_position_weight = lift.number("position_weight", kWeight);
    s.ee_orientation_weight = lift.number("orientation_weight", kWeight);
  }
  const YamlNode loop = node.child("loop");
  s.mpc_period = loop.number("mpc_period", inRange(0.001, 1.0));
  s.mpc_latency = loop.number("mpc_latency", inRange(0.0, 1.0));
  s.log_period = loop.number("log_period", inRange(0.001, 10.0));
  s.fall_tilt_deg = loop.number("fall_tilt_deg", Range{0.0, 90.0, false, true});
  s.offset_observer_gain = loop.number("offset_observer_gain", inRange(0.0, 1000.0));
  s.settle_time = loop.number("settle_time", inRange(0.0, 60.0));
  s.force_observer_gain =
      loop.numberOr("force_observer_gain", 50.0, Range{0.0, 1000.0, false, true});
  if (node.has("interaction")) {
    const YamlNode in = node.child("interaction");
    const int before = in.errorCount();
    s.interaction_direction = vec3(in, "direction", inRange(-1.0, 1.0));
    if (in.errorCount() == before && !(s.interaction_direction.norm() > 1e-6))
      in.reject("direction", "must not be zero");
    if (s.interaction_direction.norm() > 1e-6) s.interaction_direction.normalize();
    s.payload_mass = in.numberOr("payload_mass", 0.0, inRange(0.0, 20.0));
    s.guide_mass = in.numberOr("guide_mass", 0.0, inRange(0.0, 1000.0));
    s.guide_stiffness = in.numberOr("guide_stiffness", 0.0, inRange(0.0, 1e5));
    s.guide_damping = in.numberOr("guide_damping", 0.0, inRange(0.0, 1e4));
  }
  if (node.has("profile")) {
    const YamlNode pr = node.child("profile");
    sim::SimProfileOverrides& p = s.profile_overrides;
    const auto opt = [&](const char* key, std::optional<double>& out, const Range& r) {
      if (pr.has(key)) out = pr.number(key, r);
    };
    opt("base_mass_scale", p.base_mass_scale, inRange(0.5, 2.0));
    if (pr.has("base_com_offset"))
      p.base_com_offset = vec3(pr, "base_com_offset", inRange(-0.1, 0.1));
    opt("encoder_noise", p.encoder_noise, inRange(0.0, 0.1));
    opt("encoder_rate_noise", p.encoder_rate_noise, inRange(0.0, 1.0));
    opt("imu_angle_noise", p.imu_angle_noise, inRange(0.0, 0.1));
    opt("imu_rate_noise", p.imu_rate_noise, inRange(0.0, 1.0));
    opt("wheel_angle_noise", p.wheel_angle_noise, inRange(0.0, 0.5));
    opt("wheel_rate_noise", p.wheel_rate_noise, inRange(0.0, 5.0));
    opt("torque_noise", p.torque_noise, inRange(0.0, 5.0));
    opt("torque_bias", p.torque_bias, inRange(0.0, 5.0));
    if (pr.has("actuation_latency_ticks")) {
      const double ticks = pr.number("actuation_latency_ticks", inRange(0.0, 100.0));
      if (ticks != std::floor(ticks)) pr.reject("actuation_latency_ticks", "must be an integer");
      p.actuation_latency_ticks = static_cast<int>(ticks);
    }
  }
  if (node.has("disturbance")) {
    const YamlNode dist = node.child("disturbance");
    s.disturbance_force = vec3(dist, "force", inRange(-1000.0, 1000.0));
    s.disturbance_start = dist.number("start", kStart);
  }
  s.faults = readFaults(node);
  s.safety = readSafety(node);
  if (task_known) node.finish();
  errors.check();
  return s;
}

void checkLoopTiming(const sim::Scenario& scenario, double control_period,
                     const std::string& file) {
  if (!(control_period > 0.0) || !std::isfinite(control_period))
    throw std::invalid_argument("checkLoopTiming: control_period must be finite and > 0");
  std::vector<ConfigError> errors;
  const auto check = [&](const char* key, double period) {
    const double ratio = period / control_period;
    const double ticks = std::round(ratio);
    if (ticks < 1.0 || std::abs(ratio - ticks) > 1e-9 * ratio)
      errors.emplace_back(file, 0, key,
                          "must be a whole multiple of the control timestep " +
                              text(control_period) + " s (the truth model's), got " + text(period) +
                              " s = " + text(ratio) + " timesteps");
  };
  check("loop.mpc_period", scenario.mpc_period);
  check("loop.log_period", scenario.log_period);
  if (errors.size() == 1) throw errors.front();
  if (!errors.empty()) throw ConfigError(std::move(errors));
}

}  // namespace aimpc::config
