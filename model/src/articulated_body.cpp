#include "articulated_body.h"

#include <limits>

#include "passes.h"

namespace aimpc::model::detail {

bool articulatedBodyPass(const RobotModel& model, RobotData& data, ConstVectorRef v,
                         ConstVectorRef tau) {
  const int nv = model.nv();
  for (int i = 0; i < nv; ++i) {
    // V x (s v), not (V x s) v: the cross product's scalar stores are then not read back at once
    // as packets (a store-forwarding stall)
    const Vector6d sv = data.motion_subspace[i] * v[i];
    data.aba_bias_acceleration[i] = crossMotion(data.velocity[i], sv);
    if (model.traits(i).has_inertia) {
      data.aba_inertia[i] = data.inertia[i].matrix();
      data.aba_force[i] = crossForce(data.velocity[i], data.momentum[i]);
    } else {
      data.aba_inertia[i].setZero();
      data.aba_force[i].setZero();
    }
  }
  // Backward, with Ia_i = IA_i - U_i U_i^T / D_i folded into the parent's sums (not stored):
  // pa_i = pA_i + IA_i c_i + U_i (u_i - U_i . c_i) / D_i.
  for (int i = nv - 1; i >= 0; --i) {
    const Vector6d& s = data.motion_subspace[i];
    const Matrix6d& ia = data.aba_inertia[i];
    Vector6d& u_vec = data.aba_u[i];
    u_vec.noalias() = ia * s;
    const double d = s.dot(u_vec) + model.dof(i).armature;
    if (!(d > 0.0)) {  // also rejects NaN
      data.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
      return false;
    }
    const double d_inv = 1.0 / d;
    const Vector6d& c = data.aba_bias_acceleration[i];
    // qdd_i = (u_i - U_i . c_i) / D_i - (U_i / D_i) . A_parent: the part without A_parent now
    const double u = (tau[i] - s.dot(data.aba_force[i]) - u_vec.dot(c)) * d_inv;
    data.aba_torque[i] = u;
    const int p = model.dof(i).parent;
    if (p >= 0) {
      Vector6d& pa = data.aba_force[p];
      pa += data.aba_force[i] + u_vec * u;
      pa.noalias() += ia * c;
      Matrix6d& ia_p = data.aba_inertia[p];
      for (int j = 0; j < 6; ++j)
        ia_p.col(j) += ia.col(j) - u_vec * (u_vec[j] * d_inv);
    }
    u_vec *= d_inv;
  }
  Vector6d root;
  rootAcceleration(model, true, root);
  for (int i = 0; i < nv; ++i) {
    const int p = model.dof(i).parent;
    const Vector6d& ap = p < 0 ? root : data.acceleration[p];
    const double qdd = data.aba_torque[i] - data.aba_u[i].dot(ap);
    data.qdd[i] = qdd;
    data.acceleration[i] = ap + data.aba_bias_acceleration[i] + data.motion_subspace[i] * qdd;
  }
  return true;
}

}  // namespace aimpc::model::detail
