// Fault injection (issue 12): a scenario's `faults:` list, applied by the episode on the world's
// side of the seam, so the controller never knows (it sees only their effect on its readings,
// its motors, the pushes on the robot and its MPC's timing).
//
//   sensor faults, on one channel over [start, start + duration) of task time [s]:
//     dropout_hold   the readings repeat the last value before the window (a stale driver);
//     dropout        the channel is missing: its values are NaN;
//     nan, inf       every value of the channel is NaN / +inf;
//     spike          `magnitude` added to every value (a short outlier when the window is short);
//     frozen         the channel stays at its value when the window starts (a stuck sensor);
//     bias           `magnitude` added to every value (a bias step lasting the window);
//     noise          zero-mean Gaussian noise of standard deviation `magnitude` added;
//   channels and the unit of `magnitude`: arm_encoders (joint angle [rad] and rate [rad/s]),
//     wheel_encoders (wheel angle [rad] and rate [rad/s]), imu (orientation: a rotation of
//     `magnitude` [rad] about the base x axis; angular velocity [rad/s]), torque_sensors
//     (measured torques [N m]), force_sensor (wrist wrench [N, N m]);
//   pushes: `force` [N, world] on the base (at its centre of mass) or at the gripper's grasp
//     point over the window;
//   actuator faults on one input (`input`: its name, or `all`): weak_motor (the applied torque
//     times `scale` in [0, 1]), dead_motor (zero), saturation (limited to +-`limit` [N m]);
//   MPC faults: mpc_stall (no MPC update in the window: the policy in force ages), mpc_failure
//     (every update in the window fails), through control::ControllerConfig::mpc_fault.
// Noise draws come from the run's seed (deterministic). No allocation per tick.
#pragma once

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "aimpc/control/sensor_readings.h"
#include "aimpc/control/whole_body_controller.h"
#include "aimpc/model/robot_model.h"

namespace aimpc::sim {

enum class FaultKind {
  kDropoutHold,
  kDropout,
  kNan,
  kInf,
  kSpike,
  kFrozen,
  kBias,
  kNoise,
  kPush,
  kWeakMotor,
  kDeadMotor,
  kSaturation,
  kMpcStall,
  kMpcFailure,
};
enum class SensorChannel { kArmEncoders, kWheelEncoders, kImu, kTorqueSensors, kForceSensor };
enum class PushTarget { kBase, kGripper };

const char* toString(FaultKind kind);
const char* toString(SensorChannel channel);

struct Fault {
  FaultKind kind = FaultKind::kNan;
  double start = 0.0, duration = 0.0;  // [s] task time, >= 0 / > 0
  SensorChannel channel = SensorChannel::kImu;
  double magnitude = 0.0;                           // spike, bias, noise (unit by channel)
  PushTarget target = PushTarget::kBase;            // push
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // push [N, world]
  std::string input = "all";                        // actuator faults: an input name or "all"
  double scale = 0.5;                               // weak_motor, in [0, 1]
  double limit = 0.0;                               // saturation [N m], >= 0
  bool active(double tau) const { return tau >= start && tau < start + duration; }
};

class FaultInjector {
 public:
  // Throws std::invalid_argument naming the fault (by index and kind) for an input name the
  // planning model does not have or a bad value.
  FaultInjector(std::vector<Fault> faults, const model::RobotModel& planning, unsigned seed);

  bool empty() const { return faults_.empty(); }
  // The readings the controller gets at task time tau (changed in place).
  void corruptReadings(double tau, control::SensorReadings& readings);
  // The torques that reach the motors at task time tau (changed in place).
  void corruptTorques(double tau, Eigen::Ref<Eigen::VectorXd> torque) const;
  // The push forces [N, world] on the base and at the grasp point at task time tau.
  Eigen::Vector3d basePush(double tau) const;
  Eigen::Vector3d gripperPush(double tau) const;
  // The MPC fault at controller time t (task time t - settle_time).
  control::MpcFault mpcFault(double tau) const;
  const std::vector<Fault>& faults() const { return faults_; }

 private:
  std::vector<Fault> faults_;
  std::vector<int> inputs_;                    // per fault: the input index, -1 = all
  std::vector<control::SensorReadings> held_;  // per fault: the values it holds
  std::vector<bool> holding_;
  control::SensorReadings last_, current_;  // the previous / this tick's clean readings
  bool have_last_ = false;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace aimpc::sim
