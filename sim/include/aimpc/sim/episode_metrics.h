// The task metrics of an episode against the truth (RunSummary in episode.h): tilt and drift
// (settle phase and task), the drive's final error and overshoot, the grasp-point tracking
// error, the door angle (desired vs EKF estimate and vs the true hinge angle), the lift height,
// the grasp force, the mean force estimate of the last second and the state estimator's error.
// One observe() per control tick, after the controller's update. Units as in RunSummary.
#pragma once

#include <Eigen/Core>

#include "aimpc/control/whole_body_controller.h"
#include "aimpc/model/robot_data.h"
#include "aimpc/sim/episode.h"
#include "aimpc/sim/world.h"

namespace aimpc::sim {

class EpisodeMetrics {
 public:
  // Writes the metrics into `out` (which must outlive it) as they are observed.
  EpisodeMetrics(const Scenario& scenario, const model::RobotModel& planning,
                 const std::string& grasp_frame, RunSummary& out);
  // The truth of tick t before the controller runs; returns the tilt [deg].
  double observeTruth(double task_time, const Eigen::VectorXd& x_true, World& world);
  // What the controller did in the tick (x_true: the truth of observeTruth).
  void observeTick(double task_time, const control::ControllerDiagnostics& diag,
                   const Eigen::VectorXd& x_true, const World& world);
  // The grasp force of a logged tick (sampled at the log rate, as the log shows it).
  void observeGraspForce(double task_time, const Eigen::Vector3d& force);
  const Eigen::Vector3d& eeTrue() const { return ee_true_; }
  double doorTrueDeg() const { return door_true_deg_; }
  // Fills the metrics that need the whole run (RMSEs, means, the drive's final error).
  void finish(const Eigen::VectorXd& x_true_final);

 private:
  const Scenario& s_;
  const model::RobotModel& planning_;
  model::RobotData kin_;
  int grasp_ = -1;
  RunSummary& r_;
  Eigen::Vector2d start_ = Eigen::Vector2d::Zero(), path_ = Eigen::Vector2d::Zero();
  bool started_ = false;
  Eigen::Vector3d ee_true_ = Eigen::Vector3d::Zero();
  double door_true_deg_ = 0.0;
  double ee_sq_ = 0.0, door_sq_est_ = 0.0, door_sq_true_ = 0.0, lift_sq_ = 0.0;
  double grasp_force_sum_ = 0.0;
  long ee_n_ = 0, door_n_ = 0, lift_n_ = 0, grasp_force_n_ = 0, force_n_ = 0;
  Eigen::Vector3d force_sum_ = Eigen::Vector3d::Zero();
};

}  // namespace aimpc::sim
