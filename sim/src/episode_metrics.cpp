#include "aimpc/sim/episode_metrics.h"

#include <algorithm>
#include <cmath>

#include "aimpc/model/frame_kinematics.h"
#include "aimpc/model/kinematics.h"

namespace aimpc::sim {

EpisodeMetrics::EpisodeMetrics(const Scenario& scenario, const model::RobotModel& planning,
                               const std::string& grasp_frame, RunSummary& out)
    : s_(scenario),
      planning_(planning),
      kin_(planning),
      grasp_(planning.frameIndex(grasp_frame)),
      r_(out) {}

double EpisodeMetrics::observeTruth(double tau, const Eigen::VectorXd& x, World& world) {
  const double tilt = world.tiltDeg(x);
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  if (planning_.hasOmniwheels())
    ball = Eigen::Vector2d(x[planning_.omniwheels().dof_x], x[planning_.omniwheels().dof_y]);
  if (!started_ && tau >= -1e-12) {
    started_ = true;
    start_ = ball;
    path_ = s_.goal - start_;
  }
  if (started_) {
    r_.max_tilt_deg = std::max(r_.max_tilt_deg, tilt);
    r_.drift = std::max(r_.drift, (ball - start_).norm());
    if (s_.task == TaskType::kDrive && path_.norm() > 0)
      r_.overshoot = std::max(r_.overshoot, (ball - s_.goal).dot(path_.normalized()));
  } else {
    r_.settle_max_tilt_deg = std::max(r_.settle_max_tilt_deg, tilt);
    r_.settle_drift = std::max(r_.settle_drift, (ball - start_).norm());
  }
  model::forwardKinematics(planning_, kin_, x.head(planning_.nv()));
  ee_true_ = model::framePose(planning_, kin_, grasp_).translation;
  return tilt;
}

void EpisodeMetrics::observeTick(double tau, const control::ControllerDiagnostics& diag,
                                 const Eigen::VectorXd& xt, const World& world) {
  if (diag.ee_tracking) {
    const double e = (ee_true_ - diag.ee_reference).norm();
    ee_sq_ += e * e;
    ++ee_n_;
    r_.ee_max_error = std::max(r_.ee_max_error, e);
  }
  if (planning_.hasOmniwheels() && tau >= -1e-12) {
    const auto& w = planning_.omniwheels();
    const int nv = planning_.nv();
    const Eigen::Vector2d e(diag.x[w.dof_x] - xt[w.dof_x], diag.x[w.dof_y] - xt[w.dof_y]);
    const Eigen::Vector2d ev(diag.x[nv + w.dof_x] - xt[nv + w.dof_x],
                             diag.x[nv + w.dof_y] - xt[nv + w.dof_y]);
    r_.estimate_ball_error = std::max(r_.estimate_ball_error, e.norm());
    r_.estimate_ball_rate_error = std::max(r_.estimate_ball_rate_error, ev.norm());
  }
  if (diag.door && world.hasDoor()) {
    const double ref = diag.door_desired * 180.0 / M_PI, est = diag.door_estimated * 180.0 / M_PI;
    door_true_deg_ = world.door().angle * 180.0 / M_PI;
    door_sq_est_ += (ref - est) * (ref - est);
    door_sq_true_ += (ref - door_true_deg_) * (ref - door_true_deg_);
    ++door_n_;
    r_.door_final_error_estimated_deg = s_.door_target_deg - est;
    r_.door_final_error_true_deg = s_.door_target_deg - door_true_deg_;
    r_.door_max_angle_deg = std::max(r_.door_max_angle_deg, door_true_deg_);
    r_.door_yaw_estimated_deg = diag.door_yaw * 180.0 / M_PI;
  }
  if (s_.task == TaskType::kLift && tau >= -1e-12) {
    const double e = diag.ee_reference.z() - ee_true_.z();
    lift_sq_ += e * e;
    ++lift_n_;
    r_.lift_final_error = e;
  }
  if (tau > s_.duration - 1.0) {
    force_sum_ -= diag.force_applied;  // the force ON the robot
    ++force_n_;
  }
}

void EpisodeMetrics::observeGraspForce(double tau, const Eigen::Vector3d& f) {
  if (tau < -1e-12) return;
  const double fn = f.norm();
  r_.grasp_force_max = std::max(r_.grasp_force_max, fn);
  grasp_force_sum_ += fn;
  ++grasp_force_n_;
}

void EpisodeMetrics::finish(const Eigen::VectorXd& x) {
  RunSummary& r = r_;
  if (s_.task == TaskType::kDrive && planning_.hasOmniwheels())
    r.final_error =
        (Eigen::Vector2d(x[planning_.omniwheels().dof_x], x[planning_.omniwheels().dof_y]) -
         s_.goal)
            .norm();
  r.ee_rmse = ee_n_ ? std::sqrt(ee_sq_ / ee_n_) : 0.0;
  r.door_rmse_estimated_deg = door_n_ ? std::sqrt(door_sq_est_ / door_n_) : 0.0;
  r.door_rmse_true_deg = door_n_ ? std::sqrt(door_sq_true_ / door_n_) : 0.0;
  r.lift_rmse = lift_n_ ? std::sqrt(lift_sq_ / lift_n_) : 0.0;
  r.grasp_force_mean = grasp_force_n_ ? grasp_force_sum_ / grasp_force_n_ : 0.0;
  if (force_n_ > 0) r.ee_force_estimate = force_sum_ / force_n_;
}

}  // namespace aimpc::sim
