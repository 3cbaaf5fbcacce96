// The simulated world (issue 10; DESIGN.md section 2): everything only a simulator knows, on
// the far side of the seam from control::WholeBodyController.
//   the truth MJCF (the robot's, or a scene holding robot and object), with the profile's
//   mismatch (base mass and COM), a door scene's overrides and a truth-only payload;
//   sense():  the sensor model (sensor_model.h) turns the truth into control::SensorReadings
//             with the profile's noise;
//   act():    the command's torques reach the motors after the profile's actuation latency; the
//             gripper's close/open edge activates/deactivates the "grasp" connect equality
//             (filled from the current poses) and, for a payload that is grasped, adds it
//             (and lets go of it on the open edge);
//             on a door the gripper catches the handle only within kHandleCaptureRadius of it
//             (graspMiss() says by how much it missed);
//             a scenario's disturbance force acts at the grasp point;
//   step():   one mj_step; a MuJoCo warning ends the run as a fault naming it;
//   truth:    the planning state read from the truth, tilt, grasp force, door angle, frame
//             contacts, for metrics and logs.
// Units SI; world frame z up. Construction throws (MujocoError, std::invalid_argument) naming
// the culprit, before anything runs.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aimpc/control/whole_body_controller.h"
#include "aimpc/sim/ballbot_state.h"
#include "aimpc/sim/door_scene.h"
#include "aimpc/sim/mujoco_handle.h"
#include "aimpc/sim/robot_spec.h"
#include "aimpc/sim/scenario.h"
#include "aimpc/sim/sensor_model.h"
#include "aimpc/sim/sim_profile.h"

namespace aimpc::sim {

// Activates the connect equality `eq` (body1 = the gripper) at the current poses: its anchor on
// body2 is set where the grasp site `site` is now, so the grasp holds without a jerk. Needs the
// positions of mj_kinematics (after mj_forward or mj_step).
void connectAtCurrentPose(mjModel* m, const mjData* d, int eq, int site);

// [m] how far from the door handle (site door_handle) the grasp site may be when the gripper
// closes and still catch it (a gripper's reach around a bar handle; the paper-like setting, EE
// weight 1e3, lets the gripper sag 4 cm while the robot settles).
inline constexpr double kHandleCaptureRadius = 0.05;

class World {
 public:
  // planning: the controller's model (its dofs name the truth joints). x_start: the planning
  // state the robot starts in.
  World(const Scenario& scenario, const SimProfile& profile, const RobotSpec& robot,
        const model::RobotModel& planning, const Eigen::VectorXd& x_start, unsigned seed);

  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }
  // The readings of the current truth state (noise drawn once per call).
  const control::SensorReadings& sense();
  // Applies the command for the next step (latency, grasp edge, disturbance). task_time [s]
  // decides the disturbance.
  void act(const control::Command& command, double task_time);
  // Pushes [N, world] applied from the next act() on until changed: on the base body at its
  // centre of mass (ignored without a base) and at the grasp point (with the disturbance).
  void setPushes(const Eigen::Vector3d& base, const Eigen::Vector3d& gripper) {
    base_push_ = base;
    gripper_push_ = gripper;
  }
  // A push on any body (the live viewer's mouse), at its centre of mass [N, N m, world], from
  // the next act() on until changed; body <= 0 (the world) = none. Adds to the pushes above.
  void setPerturbation(int body, const Eigen::Vector3d& force, const Eigen::Vector3d& torque);
  // Advances one timestep. Returns "" or the fault that ends the run (a MuJoCo warning).
  std::string step();

  // Truth, after the last step.
  const Eigen::VectorXd& truthState();             // planning state x read from the truth
  double tiltDeg(const Eigen::VectorXd& x) const;  // base tilt of x [deg] (0 for a fixed base)
  Eigen::Vector3d graspForce() const;              // through the grasp equality [N, world]
  bool hasDoor() const { return door_; }
  DoorTruth door() const { return doorTruth(model_.get(), data_.get()); }
  // "geom_a / geom_b" of a contact with the door frame, "" when none.
  std::string frameContact() const;
  const Eigen::VectorXd& appliedTorque() const { return queue_.front(); }
  // The measured torques of the last sense() (what the controller saw) [N m].
  const Eigen::VectorXd& measuredTorque() const { return readings_.joint_torque; }
  const Eigen::Vector3d& disturbance() const { return disturbance_; }
  bool grasped() const { return grasped_; }
  // "" or why the gripper's last close caught nothing (a door handle out of reach).
  const std::string& graspMiss() const { return grasp_miss_; }

  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }

 private:
  void addPayload();
  void removePayload();  // back to the gripper's own mass and COM
  void setGrasp(bool on);

  const Scenario& scenario_;
  const model::RobotModel& planning_;
  MjModelPtr model_;
  MjDataPtr data_;
  std::optional<BallbotTruthState> state_;
  std::optional<SensorModel> sensors_;
  control::SensorReadings readings_;
  Eigen::VectorXd x_truth_;
  std::vector<Eigen::VectorXd> queue_;  // actuation latency: front = applied now
  int grasp_eq_ = -1, gripper_body_ = -1, grasp_site_ = -1, wrist_servo_ = -1, base_body_ = -1;
  Eigen::Vector3d base_push_ = Eigen::Vector3d::Zero(), gripper_push_ = Eigen::Vector3d::Zero();
  int perturbed_body_ = -1;
  Eigen::Matrix<double, 6, 1> perturbation_ = Eigen::Matrix<double, 6, 1>::Zero();
  bool door_ = false, grasped_ = false, payload_pending_ = false, payload_held_ = false;
  double gripper_mass_ = 0.0, gripper_ipos_[3] = {0.0, 0.0, 0.0};
  Eigen::Vector3d disturbance_ = Eigen::Vector3d::Zero();
  std::string grasp_miss_;
};

}  // namespace aimpc::sim
