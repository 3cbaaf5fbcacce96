// The robot-side runtime (issue 10; DESIGN.md sections 1, 2 and 6): everything a real robot
// runs between its sensors and its motors, driven by whoever owns the loop:
//
//   WholeBodyController controller(config);
//   loop at config.control_period:  command = controller.update(t, readings);  apply(command)
//
// Each tick: the state estimator turns the readings into the planning state x
// (state_estimator.h); the mode machine takes its transitions (mode_machine.h); at the task
// start the grasp-point and ball references start at the measured pose and the door task at the
// grasp; the door EKF steps; a momentum observer on the measured torques and the augmented
// Jacobian give the end-effector force; the interaction controller (PD, MIAC or MRAC) turns the
// task and the measurements into the environment terms of the MPC model (eq. 8); a second
// observer on the commanded torques estimates the model offset (frozen once an interaction
// controller starts its task, running throughout without one); every mpc_period
// the MPC is updated (synchronously or in its own thread, mpc_driver.h) with the task's
// references; the low level evaluates tau = u*(t) + K(t) (x - x*(t)) from the policy in force
// and limits it to the actuator limits.
//
// Nothing here reads the truth or includes MuJoCo. No heap allocation in update() after the
// first MPC update. update() never throws; a non-finite control is reported in the command's
// status with zero torques.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>

#include "aimpc/control/fallback_balancer.h"
#include "aimpc/control/mode_machine.h"
#include "aimpc/control/mpc_driver.h"
#include "aimpc/control/safety_supervisor.h"
#include "aimpc/control/sensor_readings.h"
#include "aimpc/control/state_estimator.h"
#include "aimpc/control/task_reference.h"
#include "aimpc/control/task_settings.h"
#include "aimpc/interaction/interaction_controller.h"
#include "aimpc/interaction/momentum_observer.h"
#include "aimpc/model/robot_data.h"
#include "aimpc/ocp/problem.h"
#include "aimpc/ocp/robot_dynamics.h"
#include "aimpc/ocp/robot_environment_dynamics.h"
#include "aimpc/tasks/door_task.h"

namespace aimpc::control {

// An MPC fault to inject (ControllerConfig::mpc_fault).
enum class MpcFault { kNone, kStall, kFail };

struct ControllerConfig {
  // The planning model (e.g. sim::buildRobotModel of models/planning/ballbot.xml); required.
  std::shared_ptr<const model::RobotModel> robot;
  std::string grasp_frame = "grasp";  // the planning model's frame at the grasp point
  TaskSettings task;
  mpc::MpcSettings mpc;
  // PD, MIAC or MRAC (config::readController); null = none (the MPC plans with the robot
  // alone). It is reset at construction.
  std::shared_ptr<interaction::InteractionController> interaction;
  bool realtime = false;          // MPC in its own thread (else synchronous, bit-reproducible)
  double control_period = 0.001;  // [s] between update() calls; mpc_period is a multiple of it
  Eigen::Vector2d initial_ball_position = Eigen::Vector2d::Zero();  // [m] odometry origin
  // The safety supervisor's limits and the fallback LQR's weights (safety_supervisor.h,
  // fallback_balancer.h).
  SafetySettings safety;
  FallbackSettings fallback;
  // Fault injection for tests and `aimpc bench faults` (never set on a robot): asked before
  // every MPC update at time t [s]; kStall skips the update (the policy in force ages), kFail
  // skips it and reports it as failed. Null = none.
  std::function<MpcFault(double t)> mpc_fault;
};

enum class CommandStatus {
  kOk,          // torques from the policy in force (or the supervisor's fallback)
  kNoPolicy,    // no MPC solution yet: zero torques
  kBadReading,  // the readings were not finite: the last estimate was used
  kNonFinite,   // the policy gave a non-finite control: zero torques (the caller should stop)
  kStopped      // the safety supervisor stopped: zero torques (the caller must stop)
};

const char* toString(CommandStatus status);

struct Command {
  Eigen::VectorXd torque;  // [N m] one per input (model::RobotModel::input order), limited
  bool grasp = false;      // the gripper is to be closed (grasp at the task start)
  Mode mode = Mode::kBalance;
  CommandStatus status = CommandStatus::kNoPolicy;
  SafetyAction safety = SafetyAction::kNone;  // the supervisor's action in force
};

// What the controller computed in the last tick, for logs and metrics (no allocation).
struct ControllerDiagnostics {
  double task_time = 0.0;     // [s] t - settle_time
  Eigen::VectorXd x;          // the estimated planning state
  Eigen::VectorXd reference;  // the task's state reference at the task time
  Eigen::Vector3d ee_measured = Eigen::Vector3d::Zero();   // grasp point from x [m, world]
  Eigen::Vector3d ee_reference = Eigen::Vector3d::Zero();  // its reference [m, world]
  bool ee_tracking = false;  // the grasp-point error counts in this tick (task_reference.h)
  // Force the robot applies ON the environment, from the observer on the measured torques [N]
  Eigen::Vector3d force_applied = Eigen::Vector3d::Zero();
  model::EnvironmentParameters environment;         // the terms handed to the MPC model
  interaction::InteractionTerms terms;              // PD and adaptive parts along v [N]
  bool door = false;                                // a door task has started
  double door_desired = 0.0, door_estimated = 0.0;  // [rad]
  double door_remaining = 0.0;                      // [s] the profile's remaining opening time
  double door_yaw = 0.0;     // [rad] the EKF's door yaw against the robot's prior
  bool mpc_updated = false;  // an MPC update ran in this tick
  double policy_age = 0.0;   // [s] t minus the first node of the policy in force (NaN: none)
  bool fallback = false;     // the fallback LQR computed this tick's torques
};

// The planning state of the task's initial pose (named dofs set, the rest 0, at rest). Throws
// std::invalid_argument naming a dof the model does not have or a non-finite value.
Eigen::VectorXd initialState(const model::RobotModel& robot, const TaskSettings& task);

class WholeBodyController {
 public:
  // Throws std::invalid_argument naming the culprit (a missing robot, an unknown frame or
  // initial-pose dof, an mpc_period that is not a multiple of the control period).
  explicit WholeBodyController(ControllerConfig config);
  WholeBodyController(const WholeBodyController&) = delete;
  WholeBodyController& operator=(const WholeBodyController&) = delete;

  // One control tick at time t [s] (t = 0 at the first call, then control_period apart).
  const Command& update(double t, const SensorReadings& readings);
  // Leave the task from the next tick on: release the grasp, then stop (mode_machine.h).
  void abort() { modes_.abort(); }

  // The nominal start state (the initial pose; base upright unless the pose tilts it).
  const Eigen::VectorXd& startState() const { return x_start_; }
  const ControllerDiagnostics& diagnostics() const { return diag_; }
  const MpcUpdateInfo& lastMpcUpdate() const { return mpc_->lastUpdate(); }
  // Real time: the next finished update of the MPC thread for the log (MpcDriver).
  bool popRealtimeMpcUpdate(MpcUpdateInfo& out) { return mpc_->popRealtimeUpdate(out); }
  MpcStatistics mpcStatistics() const { return mpc_->statistics(); }
  const SafetySupervisor& safety() const { return supervisor_; }
  Mode mode() const { return modes_.mode(); }
  const model::RobotModel& robot() const { return *robot_; }
  const ControllerConfig& config() const { return config_; }

 private:
  // The task's references start at the measured grasp point ee and state x; grasp: the
  // gripper closes on this tick (the door task starts from it).
  void startTask(const Eigen::Vector3d& ee, const Eigen::VectorXd& x, bool grasp);
  void updateForceEstimate(const SensorReadings& readings);
  void updateMpc(double t);

  ControllerConfig config_;
  std::shared_ptr<const model::RobotModel> robot_;
  int nv_ = 0, nx_ = 0, nu_ = 0, grasp_ = -1, mpc_every_ = 1, n_base_ = 0;
  Eigen::VectorXd x_start_;
  StateEstimator estimator_;
  ModeMachine modes_;
  double last_bad_reading_ = -std::numeric_limits<double>::infinity();  // [s] controller time
  std::optional<tasks::DoorTask> door_;
  std::optional<TaskReference> task_;
  ocp::OptimalControlProblem problem_;
  ocp::RobotDynamics* robot_dynamics_ = nullptr;
  std::shared_ptr<ocp::RobotEnvironmentDynamics> env_dynamics_;
  std::optional<interaction::MomentumObserver> offset_observer_;
  std::optional<FallbackBalancer> fallback_;
  bool fallback_engaged_ = false, fallback_failed_ = false;
  bool mpc_failed_ = false, mpc_ok_ = false;  // the outcome of this tick's MPC update
  long mpc_updates_seen_ = 0, mpc_failures_seen_ = 0;
  interaction::MomentumObserver force_observer_;
  model::RobotData kin_;
  ocp::Reference ref_;
  std::unique_ptr<MpcDriver> mpc_;
  // [offset (nv), active, t, packed environment]: the parameters each MPC update uses
  Eigen::VectorXd params_, offset_, last_torque_;
  Eigen::MatrixXd jee_, jee_rot_;
  SafetySupervisor supervisor_;
  Eigen::Vector3d lambda_ = Eigen::Vector3d::Zero();
  double span_ = 0.0;
  long tick_ = 0;
  bool task_started_ = false, engaged_ = false;
  Command command_;
  ControllerDiagnostics diag_;
};

}  // namespace aimpc::control
