// What the controller is asked to do (issue 10): the robot-side part of a scenario, everything a
// real robot's controller would be configured with. The simulator's part (the truth scene, its
// overrides, payloads, disturbances, profile mismatch, the fall criterion of the metrics) is
// sim::Scenario, which extends this. Loaded from YAML by aimpc::config::readScenario
// (config/scenarios/*.yaml document every key with its unit).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <map>
#include <string>

namespace aimpc::control {

enum class TaskType { kBalance, kDrive, kReach, kPush, kDoor, kLift };

const char* toString(TaskType t);
// Tasks whose gripper grasps an object (push, door, lift): at the task start, or for a door
// with door_handle_height at the end of its approach (graspTime).
bool graspsObject(TaskType t);

struct TaskSettings;
// The task time [s] at which the gripper closes: door_approach_time for a door with
// door_handle_height set, 0 for every other task that grasps.
double graspTime(const TaskSettings& s);

struct TaskSettings {
  TaskType task = TaskType::kBalance;
  double duration = 20.0;  // [s] task time (after the settle phase)
  // The nominal start configuration: planning dof name -> value [rad or m]. Dofs not named
  // are 0. The robot description's initial pose, with the scenario's `initial:` on top.
  std::map<std::string, double> initial_pose;
  // drive: the base moves from the origin to `goal` along a quintic in `move_time`
  Eigen::Vector2d goal{1.0, 0.0};  // [m] world x, y
  double move_time = 4.0;          // [s]
  // reach: the grasp point moves by `reach_offset` (world) and back along a straight line,
  // out in reach_period / 2 and back in reach_period / 2, starting at reach_start
  Eigen::Vector3d reach_offset{0.3, 0.0, 0.0};   // [m]
  double reach_period = 6.0, reach_start = 1.0;  // [s]
  double ee_position_weight = 1.0e5;             // [1/m^2]
  double ee_orientation_weight = 50.0;           // [-]
  // push: the grasp point moves `push_distance` along interaction_direction on a rest-to-rest
  // time-optimal (bang-coast-bang) profile with |v| <= push_max_velocity and
  // |a| <= push_max_acceleration
  double push_distance = 0.5;                                    // [m]
  double push_max_velocity = 0.15, push_max_acceleration = 0.3;  // [m/s], [m/s^2]
  // door (paper IV.B): the gripper grasps the handle when the task starts (or after the
  // approach below) and opens the door to
  // door_target_deg. The door-angle reference comes from the time-optimal profile
  // (|thetadot| <= door_max_rate, |thetaddot| <= door_max_acceleration) re-planned every tick;
  // the door EKF (tasks/door_ekf.h) estimates hinge, radius and angle from the measured grasp
  // point, starting from the nominal radius, with the grasp-point measurement noise
  // door_measurement_std; the grasp-point reference lies on the estimated arc and v is its
  // tangent. door_ball_arc: the ball follows the handle's arc shifted by the start offset, so
  // that the base passes the frame (the paper's heavy door).
  double door_target_deg = 70.0;                              // [deg]
  double door_max_rate = 0.25, door_max_acceleration = 0.25;  // [rad/s], [rad/s^2]
  double door_nominal_radius = 0.75;                          // [m] the EKF's prior
  double door_measurement_std = 1.2e-3;  // [m] grasp-point noise the EKF assumes
  // [-] the EKF's innovation gate on y^T S^-1 y (2 dof; chi^2 p = 3e-7 at 30): a grasp point
  // this far off the predicted arc (an encoder spike, a slipped grasp) is not applied, and the
  // supervisor aborts when it lasts (SafetySettings::max_gated_time). On the nominal doors the
  // largest value seen is 24 in 9000 samples.
  double door_gate_nis = 30.0;
  // The task's rough prior of the door: the hinge side (+1 on the robot's left, -1 right; the
  // door opens away from the robot, along its heading), the distance [m] of first motion from
  // which the EKF takes the opening direction (0 = the heading is the door's normal), and the
  // EKF's yaw standard deviation [rad] around that direction.
  int door_hinge_side = +1;
  double door_direction_from_motion = 0.04;
  double door_yaw_std = 0.05;
  // [s] pull of the re-planned profile toward the EKF's angle and rate (0 = one fixed plan)
  double door_replan_time_constant = 1.0;
  bool door_ball_arc = true;
  double door_ball_weight = 0.0;  // [1/m^2] Q of the ball position (0 = the default Q)
  // The handle's height [m, world z] as the task is told it (by perception, or by the user);
  // NaN = the handle is at the gripper when the task starts. When set, the task starts with an
  // approach: the grasp point moves vertically to this height on a quintic rest-to-rest blend
  // in door_approach_time [s] with the gripper open, then the gripper closes and the door plan
  // starts (the door's xy prior stays the gripper's: the handle is where it grasps).
  double door_handle_height = std::numeric_limits<double>::quiet_NaN();
  double door_approach_time = 2.0;
  // lift (paper IV.C): the payload is grasped when the task starts; from lift_start on the
  // grasp point rises lift_height on a time-optimal rest-to-rest profile (|v| <=
  // lift_max_velocity, |a| <= lift_max_acceleration) and is held there.
  double lift_height = 0.3, lift_start = 1.0;                   // [m], [s] task time
  double lift_max_velocity = 0.1, lift_max_acceleration = 0.2;  // [m/s], [m/s^2]
  // loop
  double mpc_period = 0.005;  // [s] between MPC updates (a multiple of the control period)
  double mpc_latency = 0.0;   // [s] solve-to-apply delay (synchronous mode)
  // Model-offset compensation: a momentum observer on the commanded torques estimates the
  // generalized force the planning model misses (mass / COM errors) and the MPC adds it to its
  // dynamics; the bandwidth of the observer and of a second low-pass [1/s], 0 = off. Frozen
  // once an interaction starts.
  double offset_observer_gain = 0.0;
  // The controller balances at its start state for settle_time [s] (as a real robot is
  // switched on before it is given a task); the task clock starts after it. 0 = none.
  double settle_time = 0.0;
  // Interaction (with an interaction controller): the manipulation direction v (world,
  // normalized) along which the 1-D environment is modelled.
  Eigen::Vector3d interaction_direction = Eigen::Vector3d::UnitZ();
  // The mechanism holding a grasped handle on its path across v (a rail, a door hinge), as the
  // MPC model's guide (model/environment_dynamics.h): a heavy, stiff, damped point across v.
  // Task structure, not an estimate: the same for every controller. 0 = a free object.
  double guide_mass = 0.0;       // [kg]
  double guide_stiffness = 0.0;  // [N/m]
  double guide_damping = 0.0;    // [N s/m]
  // Momentum observer on the MEASURED torques for the end-effector force estimate [1/s].
  double force_observer_gain = 50.0;
};

}  // namespace aimpc::control
