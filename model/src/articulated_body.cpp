#include "articulated_body.h"

#include <limits>

#include "passes.h"

namespace aimpc::model::detail {
namespace {

// The 6 x 6 matrix of a spatial inertia: [I_O, [h]x; -[h]x, m 1] (SpatialInertia::apply).
void denseInertia(const SpatialInertia& in, Matrix6d& out) {
  const Eigen::Vector3d& h = in.first_moment;
  Eigen::Matrix3d hx;
  hx << 0.0, -h.z(), h.y(), h.z(), 0.0, -h.x(), -h.y(), h.x(), 0.0;
  out.topLeftCorner<3, 3>() = in.rotational;
  out.topRightCorner<3, 3>() = hx;
  out.bottomLeftCorner<3, 3>() = -hx;
  out.bottomRightCorner<3, 3>() = in.mass * Eigen::Matrix3d::Identity();
}

}  // namespace

bool articulatedBodyPass(const RobotModel& model, RobotData& data, ConstVectorRef v,
                         ConstVectorRef tau) {
  const int nv = model.nv();
  for (int i = 0; i < nv; ++i) {
    data.aba_bias_acceleration[i] = crossMotion(data.velocity[i], data.motion_subspace[i]) * v[i];
    if (model.traits(i).has_inertia) {
      denseInertia(data.inertia[i], data.aba_inertia[i]);
      data.aba_force[i] = crossForce(data.velocity[i], data.momentum[i]);
    } else {
      data.aba_inertia[i].setZero();
      data.aba_force[i].setZero();
    }
  }
  for (int i = nv - 1; i >= 0; --i) {
    const Vector6d& s = data.motion_subspace[i];
    Vector6d& u_vec = data.aba_u[i];
    u_vec.noalias() = data.aba_inertia[i] * s;
    const double d = s.dot(u_vec) + model.dof(i).armature;
    if (!(d > 0.0)) {  // also rejects NaN
      data.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
      return false;
    }
    const double d_inv = 1.0 / d;
    data.aba_d_inv[i] = d_inv;
    const double u = tau[i] - s.dot(data.aba_force[i]);
    data.aba_torque[i] = u;
    const int p = model.dof(i).parent;
    if (p < 0) continue;
    Matrix6d& ia = data.aba_inertia[i];
    ia.noalias() -= (u_vec * d_inv) * u_vec.transpose();
    data.aba_force[p] += data.aba_force[i] + u_vec * (u * d_inv);
    data.aba_force[p].noalias() += ia * data.aba_bias_acceleration[i];
    data.aba_inertia[p] += ia;
  }
  Vector6d root;
  rootAcceleration(model, true, root);
  for (int i = 0; i < nv; ++i) {
    const int p = model.dof(i).parent;
    Vector6d& acc = data.acceleration[i];
    acc = (p < 0 ? root : data.acceleration[p]) + data.aba_bias_acceleration[i];
    const double qdd = (data.aba_torque[i] - data.aba_u[i].dot(acc)) * data.aba_d_inv[i];
    data.qdd[i] = qdd;
    acc += data.motion_subspace[i] * qdd;
  }
  return true;
}

}  // namespace aimpc::model::detail
