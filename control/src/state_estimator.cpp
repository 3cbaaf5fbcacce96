#include "aimpc/control/state_estimator.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "aimpc/model/euler_zyx.h"

namespace aimpc::control {
namespace {

// a - b wrapped into (-pi, pi].
double angleDifference(double a, double b) {
  return std::remainder(a - b, 2.0 * M_PI);
}

}  // namespace

std::vector<int> nonBaseJointDofs(const model::RobotModel& model) {
  std::vector<int> dofs;
  const auto& w = model.omniwheels();
  for (int i = 0; i < model.nv(); ++i) {
    if (model.hasOmniwheels() &&
        (i == w.dof_x || i == w.dof_y || i == w.dof_yaw || i == w.dof_pitch || i == w.dof_roll))
      continue;
    dofs.push_back(i);
  }
  return dofs;
}

StateEstimator::StateEstimator(const model::RobotModel& model)
    : model_(model), joint_dofs_(nonBaseJointDofs(model)), x_(Eigen::VectorXd::Zero(model.nx())) {
  if (model.hasOmniwheels()) {
    const auto& w = model.omniwheels();
    wheel_to_ball_ = model.wheelAxes().transpose().inverse() * (w.wheel_radius / w.ball_radius);
  }
}

void StateEstimator::reset(const Eigen::Vector2d& ball_position, const SensorReadings& readings) {
  started_ = false;
  if (!ball_position.allFinite()) return;
  ball_position_ = ball_position;
  started_ = estimate(readings, false);
}

bool StateEstimator::update(const SensorReadings& readings) {
  if (!started_) return false;
  return estimate(readings, true);
}

bool StateEstimator::estimate(const SensorReadings& r, bool integrate) {
  const int nv = model_.nv();
  const int nj = static_cast<int>(joint_dofs_.size());
  if (r.joint_position.size() != nj || r.joint_velocity.size() != nj) return false;
  if (!r.joint_position.allFinite() || !r.joint_velocity.allFinite()) return false;

  if (model_.hasOmniwheels()) {
    const auto& w = model_.omniwheels();
    if (!r.wheel_angle.allFinite() || !r.wheel_rate.allFinite() ||
        !r.imu_orientation.coeffs().allFinite() || !r.imu_angular_velocity.allFinite())
      return false;
    const double qnorm = r.imu_orientation.norm();
    if (!(qnorm > 1e-9)) return false;
    const Eigen::Matrix3d rot = r.imu_orientation.normalized().toRotationMatrix();
    Eigen::Vector3d euler = model::eulerZyxFromRotation(rot);
    if (integrate)  // continuous yaw: within pi of the previous estimate
      euler[0] = x_[w.dof_yaw] + angleDifference(euler[0], x_[w.dof_yaw]);
    model::EulerZyxTerms t;
    model::eulerZyxTerms(euler[0], euler[1], euler[2], false, t);
    const Eigen::Vector3d euler_rates = t.rate_matrix.partialPivLu().solve(r.imu_angular_velocity);
    // Ball angular velocity (world) from the wheel rates and the base angular velocity.
    const Eigen::Vector3d omega_ball =
        rot * (wheel_to_ball_ * r.wheel_rate + r.imu_angular_velocity);
    const Eigen::Vector2d velocity(w.ball_radius * omega_ball.y(), -w.ball_radius * omega_ball.x());
    Eigen::Vector2d position = ball_position_;
    if (integrate) {
      const Eigen::Matrix3d rot_avg = 0.5 * (rot + last_rotation_);
      const Eigen::AngleAxisd base_increment(Eigen::Matrix3d(rot * last_rotation_.transpose()));
      const Eigen::Vector3d ball_rotation =
          rot_avg * (wheel_to_ball_ * (r.wheel_angle - last_wheel_angle_)) +
          base_increment.angle() * base_increment.axis();
      position += w.ball_radius * Eigen::Vector2d(ball_rotation.y(), -ball_rotation.x());
    }
    if (!euler.allFinite() || !euler_rates.allFinite() || !velocity.allFinite() ||
        !position.allFinite())
      return false;
    x_[w.dof_x] = position.x();
    x_[w.dof_y] = position.y();
    x_[nv + w.dof_x] = velocity.x();
    x_[nv + w.dof_y] = velocity.y();
    x_[w.dof_yaw] = euler[0];
    x_[w.dof_pitch] = euler[1];
    x_[w.dof_roll] = euler[2];
    x_[nv + w.dof_yaw] = euler_rates[0];
    x_[nv + w.dof_pitch] = euler_rates[1];
    x_[nv + w.dof_roll] = euler_rates[2];
    ball_position_ = position;
    last_wheel_angle_ = r.wheel_angle;
    last_rotation_ = rot;
  }
  for (int k = 0; k < nj; ++k) {
    x_[joint_dofs_[k]] = r.joint_position[k];
    x_[nv + joint_dofs_[k]] = r.joint_velocity[k];
  }
  return true;
}

}  // namespace aimpc::control
