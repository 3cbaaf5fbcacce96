#include "aimpc/sim/ballbot_state.h"

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "aimpc/model/euler_zyx.h"
#include "aimpc/sim/mujoco_handle.h"

namespace aimpc::sim {
namespace {

Eigen::Quaterniond quat(const mjtNum* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}
void setQuat(mjtNum* dst, const Eigen::Quaterniond& q) {
  dst[0] = q.w();
  dst[1] = q.x();
  dst[2] = q.y();
  dst[3] = q.z();
}

}  // namespace

BallbotTruthState::BallbotTruthState(const mjModel* m, const model::RobotModel& planning)
    : planning_(planning) {
  const auto& w = planning.omniwheels();
  if (planning.hasOmniwheels()) {
    const int ball = requireJoint(m, "ball_free", mjJNT_FREE);
    const int base = requireJoint(m, "base_ball", mjJNT_BALL);
    ball_qpos_ = m->jnt_qposadr[ball];
    ball_dof_ = m->jnt_dofadr[ball];
    base_qpos_ = m->jnt_qposadr[base];
    base_dof_ = m->jnt_dofadr[base];
    ball_radius_ = w.ball_radius;
  }
  for (int i = 0; i < planning.nv(); ++i) {
    if (planning.hasOmniwheels() &&
        (i == w.dof_x || i == w.dof_y || i == w.dof_yaw || i == w.dof_pitch || i == w.dof_roll))
      continue;
    const int j = mj_name2id(m, mjOBJ_JOINT, planning.dof(i).name.c_str());
    if (j < 0)
      throw MujocoError(
          fmt::format("truth model: planning joint '{}' is missing", planning.dof(i).name));
    arm_dof_.push_back(i);
    arm_truth_qpos_.push_back(m->jnt_qposadr[j]);
    arm_truth_dof_.push_back(m->jnt_dofadr[j]);
  }
}

void BallbotTruthState::read(const mjModel* /*m*/, const mjData* d,
                             Eigen::Ref<Eigen::VectorXd> x) const {
  const int nv = planning_.nv();
  const auto& w = planning_.omniwheels();
  auto q = x.head(nv);
  auto v = x.tail(nv);
  for (size_t k = 0; k < arm_dof_.size(); ++k) {
    q[arm_dof_[k]] = d->qpos[arm_truth_qpos_[k]];
    v[arm_dof_[k]] = d->qvel[arm_truth_dof_[k]];
  }
  if (!planning_.hasOmniwheels()) return;
  q[w.dof_x] = d->qpos[ball_qpos_];
  q[w.dof_y] = d->qpos[ball_qpos_ + 1];
  v[w.dof_x] = d->qvel[ball_dof_];
  v[w.dof_y] = d->qvel[ball_dof_ + 1];
  const Eigen::Quaterniond q_ball = quat(d->qpos + ball_qpos_ + 3).normalized();
  const Eigen::Quaterniond q_rel = quat(d->qpos + base_qpos_).normalized();
  const Eigen::Matrix3d r_ball = q_ball.toRotationMatrix();
  const Eigen::Matrix3d r_base = (q_ball * q_rel).toRotationMatrix();
  const Eigen::Vector3d euler = model::eulerZyxFromRotation(r_base);
  q[w.dof_yaw] = euler[0];
  q[w.dof_pitch] = euler[1];
  q[w.dof_roll] = euler[2];
  // Free-joint and ball-joint angular velocities are in the child body's frame.
  const Eigen::Vector3d w_ball = r_ball * Eigen::Vector3d(d->qvel + ball_dof_ + 3);
  const Eigen::Vector3d w_base = w_ball + r_base * Eigen::Vector3d(d->qvel + base_dof_);
  model::EulerZyxTerms t;
  model::eulerZyxTerms(euler[0], euler[1], euler[2], false, t);
  const Eigen::Vector3d rates = t.rate_matrix.lu().solve(r_base.transpose() * w_base);
  v[w.dof_yaw] = rates[0];
  v[w.dof_pitch] = rates[1];
  v[w.dof_roll] = rates[2];
}

void BallbotTruthState::write(const mjModel* m, mjData* d,
                              const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const int nv = planning_.nv();
  const auto& w = planning_.omniwheels();
  const auto q = x.head(nv);
  const auto v = x.tail(nv);
  mju_copy(d->qpos, m->qpos0, m->nq);
  mju_zero(d->qvel, m->nv);
  for (size_t k = 0; k < arm_dof_.size(); ++k) {
    d->qpos[arm_truth_qpos_[k]] = q[arm_dof_[k]];
    d->qvel[arm_truth_dof_[k]] = v[arm_dof_[k]];
  }
  if (!planning_.hasOmniwheels()) {
    mj_forward(m, d);
    return;
  }
  d->qpos[ball_qpos_] = q[w.dof_x];
  d->qpos[ball_qpos_ + 1] = q[w.dof_y];
  d->qpos[ball_qpos_ + 2] = ball_radius_;
  setQuat(d->qpos + ball_qpos_ + 3, Eigen::Quaterniond::Identity());
  d->qvel[ball_dof_] = v[w.dof_x];
  d->qvel[ball_dof_ + 1] = v[w.dof_y];
  const Eigen::Vector3d w_ball(-v[w.dof_y] / ball_radius_, v[w.dof_x] / ball_radius_, 0.0);
  for (int i = 0; i < 3; ++i)
    d->qvel[ball_dof_ + 3 + i] = w_ball[i];  // ball frame = world
  model::EulerZyxTerms t;
  model::eulerZyxTerms(q[w.dof_yaw], q[w.dof_pitch], q[w.dof_roll], false, t);
  setQuat(d->qpos + base_qpos_, Eigen::Quaterniond(t.rotation));
  const Eigen::Vector3d w_base_body =
      t.rate_matrix * Eigen::Vector3d(v[w.dof_yaw], v[w.dof_pitch], v[w.dof_roll]);
  const Eigen::Vector3d w_rel = w_base_body - t.rotation.transpose() * w_ball;
  for (int i = 0; i < 3; ++i)
    d->qvel[base_dof_ + i] = w_rel[i];
  mj_forward(m, d);
}

}  // namespace aimpc::sim
