#include "aimpc/sim/sensor_model.h"

#include <fmt/format.h>

#include <stdexcept>

#include "aimpc/control/state_estimator.h"
#include "aimpc/sim/mujoco_handle.h"

namespace aimpc::sim {
namespace {

Eigen::Quaterniond quat(const mjtNum* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

}  // namespace

SensorModel::SensorModel(const mjModel* m, const model::RobotModel& planning,
                         const SimProfile& profile, unsigned seed)
    : planning_(planning),
      profile_(profile),
      ballbot_(planning.hasOmniwheels()),
      bias_(Eigen::VectorXd::Zero(planning.nu())),
      rng_(seed) {
  if (ballbot_) {
    const int ball = requireJoint(m, "ball_free", mjJNT_FREE);
    const int base = requireJoint(m, "base_ball", mjJNT_BALL);
    if (m->body_parentid[m->jnt_bodyid[base]] != m->jnt_bodyid[ball])
      throw MujocoError("truth model: the body of 'base_ball' must be a child of the ball's");
    ball_qpos_ = m->jnt_qposadr[ball];
    ball_dof_ = m->jnt_dofadr[ball];
    base_qpos_ = m->jnt_qposadr[base];
    base_dof_ = m->jnt_dofadr[base];
    base_body_quat_ = quat(m->body_quat + 4 * m->jnt_bodyid[base]).normalized();
    const auto& w = planning.omniwheels();
    wheel_map_ = (w.ball_radius / w.wheel_radius) * planning.wheelAxes().transpose();
  }
  for (int i : control::nonBaseJointDofs(planning)) {
    const std::string& name = planning.dof(i).name;
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0) throw MujocoError(fmt::format("truth model: planning joint '{}' is missing", name));
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE)
      throw MujocoError(fmt::format("truth model: joint '{}' is not a hinge or slide", name));
    joint_qpos_.push_back(m->jnt_qposadr[j]);
    joint_dof_.push_back(m->jnt_dofadr[j]);
  }
  // One fixed random sign per input: the first draws (as the former MeasurementModel).
  std::uniform_int_distribution<int> sign(0, 1);
  for (int k = 0; k < planning.nu(); ++k)
    bias_[k] = (sign(rng_) ? 1.0 : -1.0) * profile.torque_bias;
}

control::SensorReadings SensorModel::makeReadings() const {
  return control::makeSensorReadings(static_cast<int>(joint_qpos_.size()), planning_.nu());
}

void SensorModel::baseAndWheels(const mjData* d, Eigen::Quaterniond& q_wb, Eigen::Vector3d& omega_b,
                                Eigen::Vector3d& wheel_rate) const {
  // As mj_kinematics: a free joint sets the ball body's pose, the ball joint rotates the base
  // after its body_quat. Free- and ball-joint angular velocities are in the child body frame.
  const Eigen::Quaterniond q_ball = quat(d->qpos + ball_qpos_ + 3).normalized();
  q_wb = (q_ball * base_body_quat_ * quat(d->qpos + base_qpos_).normalized()).normalized();
  const Eigen::Matrix3d r_wb = q_wb.toRotationMatrix();
  const Eigen::Vector3d omega_ball = q_ball * Eigen::Vector3d(d->qvel + ball_dof_ + 3);  // world
  omega_b = r_wb.transpose() * omega_ball + Eigen::Vector3d(d->qvel + base_dof_);
  wheel_rate = wheel_map_ * (r_wb.transpose() * omega_ball - omega_b);
}

void SensorModel::reset(const mjData* d) {
  wheel_angle_.setZero();
  wheel_rate_.setZero();
  if (!ballbot_) return;
  Eigen::Quaterniond q;
  Eigen::Vector3d omega;
  baseAndWheels(d, q, omega, wheel_rate_);
}

void SensorModel::sense(const mjModel* /*m*/, const mjData* d, double dt,
                        const Eigen::Ref<const Eigen::VectorXd>& tau_applied,
                        control::SensorReadings& out) {
  const int nj = static_cast<int>(joint_qpos_.size());
  const int nu = planning_.nu();
  if (tau_applied.size() != nu)
    throw std::invalid_argument(fmt::format(
        "SensorModel::sense: tau_applied has {} entries, not {}", tau_applied.size(), nu));
  if (out.joint_position.size() != nj) out.joint_position.resize(nj);
  if (out.joint_velocity.size() != nj) out.joint_velocity.resize(nj);
  if (out.joint_torque.size() != nu) out.joint_torque.resize(nu);
  out.time = d->time;
  const SimProfile& p = profile_;
  for (int k = 0; k < nj; ++k) {
    out.joint_position[k] = d->qpos[joint_qpos_[k]] + gauss(p.encoder_noise);
    out.joint_velocity[k] = d->qvel[joint_dof_[k]] + gauss(p.encoder_rate_noise);
  }
  if (ballbot_) {
    Eigen::Quaterniond q_wb;
    Eigen::Vector3d omega_b, rate;
    baseAndWheels(d, q_wb, omega_b, rate);
    wheel_angle_ += 0.5 * dt * (wheel_rate_ + rate);
    wheel_rate_ = rate;
    for (int i = 0; i < 3; ++i) {
      out.wheel_angle[i] = wheel_angle_[i] + gauss(p.wheel_angle_noise);
      out.wheel_rate[i] = wheel_rate_[i] + gauss(p.wheel_rate_noise);
    }
    Eigen::Vector3d eta;
    for (int i = 0; i < 3; ++i)
      eta[i] = gauss(p.imu_angle_noise);
    const double angle = eta.norm();
    if (angle > 0.0) q_wb = (q_wb * Eigen::Quaterniond(Eigen::AngleAxisd(angle, eta / angle)));
    out.imu_orientation = q_wb.normalized();
    for (int i = 0; i < 3; ++i)
      out.imu_angular_velocity[i] = omega_b[i] + gauss(p.imu_rate_noise);
  }
  for (int k = 0; k < nu; ++k)
    out.joint_torque[k] = tau_applied[k] + bias_[k] + gauss(p.torque_noise);
  out.has_wrist_wrench = false;
  out.wrist_wrench.setZero();
}

}  // namespace aimpc::sim
