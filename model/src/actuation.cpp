#include "aimpc/model/actuation.h"

#include "aimpc/model/euler_zyx.h"
#include "passes.h"

namespace aimpc::model {

namespace {

// S^T(q) from the Euler terms of the base orientation.
void fillActuationMatrix(const RobotModel& model, const EulerZyxTerms& t, Eigen::MatrixXd& st) {
  st.setZero();
  const auto& w = model.omniwheels();
  for (int k = 0; k < model.nu(); ++k) {
    const InputDescription& in = model.input(k);
    if (in.kind == InputKind::kJoint) {
      st(in.index, k) = in.gear;
      continue;
    }
    const Eigen::Vector3d g = (w.ball_radius / w.wheel_radius) * model.wheelAxes().col(in.index);
    const Eigen::Vector3d rg = t.rotation * g;
    const Eigen::Vector3d eg = t.rate_matrix.transpose() * g;
    st(w.dof_x, k) = rg.y() / w.ball_radius;
    st(w.dof_y, k) = -rg.x() / w.ball_radius;
    st(w.dof_yaw, k) = -eg[0];
    st(w.dof_pitch, k) = -eg[1];
    st(w.dof_roll, k) = -eg[2];
  }
}

}  // namespace

const Eigen::MatrixXd& actuationMatrix(const RobotModel& model, RobotData& data, ConstVectorRef q) {
  EulerZyxTerms t;
  const auto& w = model.omniwheels();
  if (model.hasOmniwheels()) eulerZyxTerms(q[w.dof_yaw], q[w.dof_pitch], q[w.dof_roll], false, t);
  fillActuationMatrix(model, t, data.actuation);
  return data.actuation;
}

namespace {

// actuationForce; from_kinematics: the Euler terms from the cosines and sines kinematicsPass
// left in data (RobotModel makes the Euler dofs revolute), otherwise from q.
void actuationForceWith(const RobotModel& model, RobotData& data, ConstVectorRef q,
                        ConstVectorRef u, bool with_derivative, bool from_kinematics) {
  Eigen::VectorXd& f = data.actuation_force;
  f.setZero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  const auto& w = model.omniwheels();
  for (int k = 0; k < model.nu(); ++k) {
    const InputDescription& in = model.input(k);
    if (in.kind == InputKind::kJoint)
      f[in.index] += in.gear * u[k];
    else
      g += (w.ball_radius / w.wheel_radius) * model.wheelAxes().col(in.index) * u[k];
  }
  EulerZyxTerms t;
  if (model.hasOmniwheels()) {
    const int dofs[3] = {w.dof_yaw, w.dof_pitch, w.dof_roll};
    if (from_kinematics) {
      const double c[3] = {data.joint_cos[dofs[0]], data.joint_cos[dofs[1]],
                           data.joint_cos[dofs[2]]};
      const double s[3] = {data.joint_sin[dofs[0]], data.joint_sin[dofs[1]],
                           data.joint_sin[dofs[2]]};
      eulerZyxTermsFromCosSin(c, s, with_derivative, t);
    } else {
      eulerZyxTerms(q[w.dof_yaw], q[w.dof_pitch], q[w.dof_roll], with_derivative, t);
    }
  }
  if (with_derivative) {
    data.dactuation_dq.setZero();
    fillActuationMatrix(model, t, data.actuation);  // linearizations need S^T(q) too
  }
  if (!model.hasOmniwheels()) return;
  const Eigen::Vector3d rg = t.rotation * g;
  const Eigen::Vector3d eg = t.rate_matrix.transpose() * g;
  f[w.dof_x] += rg.y() / w.ball_radius;
  f[w.dof_y] -= rg.x() / w.ball_radius;
  f[w.dof_yaw] -= eg[0];
  f[w.dof_pitch] -= eg[1];
  f[w.dof_roll] -= eg[2];
  if (!with_derivative) return;
  const int euler_dofs[3] = {w.dof_yaw, w.dof_pitch, w.dof_roll};
  for (int c = 0; c < 3; ++c) {
    const Eigen::Vector3d drg = t.drotation[c] * g;
    const Eigen::Vector3d deg = t.drate_matrix[c].transpose() * g;
    const int col = euler_dofs[c];
    data.dactuation_dq(w.dof_x, col) += drg.y() / w.ball_radius;
    data.dactuation_dq(w.dof_y, col) -= drg.x() / w.ball_radius;
    data.dactuation_dq(w.dof_yaw, col) -= deg[0];
    data.dactuation_dq(w.dof_pitch, col) -= deg[1];
    data.dactuation_dq(w.dof_roll, col) -= deg[2];
  }
}

}  // namespace

void actuationForce(const RobotModel& model, RobotData& data, ConstVectorRef q, ConstVectorRef u,
                    bool with_derivative) {
  actuationForceWith(model, data, q, u, with_derivative, false);
}

namespace detail {
void actuationForceAfterKinematics(const RobotModel& model, RobotData& data, ConstVectorRef q,
                                   ConstVectorRef u, bool with_derivative) {
  actuationForceWith(model, data, q, u, with_derivative, true);
}
}  // namespace detail

}  // namespace aimpc::model
