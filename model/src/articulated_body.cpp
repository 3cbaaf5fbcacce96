#include "articulated_body.h"

#include <cmath>
#include <limits>

#include "passes.h"

namespace aimpc::model::detail {
namespace {

// m x as two partial sums over three columns each: half the dependent chain of Eigen's
// column-by-column accumulation, which the backward recursion waits on at every dof
[[gnu::always_inline]] inline Vector6d product(const Matrix6d& m, const Vector6d& x) {
  Vector6d a = m.col(0) * x[0];
  Vector6d b = m.col(3) * x[3];
  a.noalias() += m.col(1) * x[1];
  b.noalias() += m.col(4) * x[4];
  a.noalias() += m.col(2) * x[2];
  b.noalias() += m.col(5) * x[5];
  return a + b;
}

}  // namespace

bool articulatedBodyPass(const RobotModel& model, RobotData& data, ConstVectorRef v,
                         ConstVectorRef tau, const BodyLoad* load) {
  const int load_dof = load ? load->dof : -1;
  const int nv = model.nv();
  for (int i = 0; i < nv; ++i) {
    // V x (s v), not (V x s) v: the cross product's scalar stores are then not read back at once
    // as packets (a store-forwarding stall)
    const Vector6d sv = data.motion_subspace[i] * v[i];
    data.aba_bias_acceleration[i] = crossMotion(data.velocity[i], sv);
    if (model.traits(i).has_inertia) {
      data.aba_inertia[i] = data.inertia[i].matrix();
      data.aba_force[i] = crossForce(data.velocity[i], data.momentum[i]);
    } else if (!model.traits(i).children_start_sums) {
      data.aba_inertia[i].setZero();
      data.aba_force[i].setZero();
    }
  }
  // Backward, with Ia_i = IA_i - U_i U_i^T / D_i folded into the parent's sums (not stored):
  // pa_i = pA_i + IA_i c_i + U_i (u_i - U_i . c_i) / D_i.
  for (int i = nv - 1; i >= 0; --i) {
    if (i == load_dof) {  // its children's sums are in: the load joins them
      data.aba_inertia[i] += load->inertia;
      data.aba_force[i] += load->force;
    }
    const Vector6d& s = data.motion_subspace[i];
    const Matrix6d& ia = data.aba_inertia[i];
    Vector6d& u_vec = data.aba_u[i];
    const int unit = model.traits(i).unit_subspace;  // s = e_unit: a column and an entry
    if (unit >= 0)
      u_vec = ia.col(unit);
    else
      u_vec = product(ia, s);
    const double d = (unit >= 0 ? u_vec[unit] : s.dot(u_vec)) + model.dof(i).armature;
    if (!(d > 0.0)) {  // also rejects NaN
      data.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
      return false;
    }
    const double d_inv = 1.0 / d;
    const Vector6d& c = data.aba_bias_acceleration[i];
    // qdd_i = (u_i - U_i . c_i) / D_i - (U_i / D_i) . A_parent: the part without A_parent now
    const double sf = unit >= 0 ? data.aba_force[i][unit] : s.dot(data.aba_force[i]);
    const double u = (tau[i] - sf - u_vec.dot(c)) * d_inv;
    data.aba_torque[i] = u;
    const int p = model.dof(i).parent;
    if (p >= 0) {
      Vector6d& pa = data.aba_force[p];
      Matrix6d& ia_p = data.aba_inertia[p];
      if (model.traits(i).starts_parent_sums) {  // the parent's own terms are zero
        pa = data.aba_force[i] + u_vec * u;
        pa += product(ia, c);
        for (int j = 0; j < 6; ++j)
          ia_p.col(j) = ia.col(j) - u_vec * (u_vec[j] * d_inv);
      } else {
        pa += data.aba_force[i] + u_vec * u;
        pa += product(ia, c);
        for (int j = 0; j < 6; ++j)
          ia_p.col(j) += ia.col(j) - u_vec * (u_vec[j] * d_inv);
      }
    }
    u_vec *= d_inv;
  }
  Vector6d root;
  rootAcceleration(model, true, root);
  bool finite = true;
  for (int i = 0; i < nv; ++i) {
    const int p = model.dof(i).parent;
    const Vector6d& ap = p < 0 ? root : data.acceleration[p];
    const double qdd = data.aba_torque[i] - data.aba_u[i].dot(ap);
    data.qdd[i] = qdd;
    finite = finite && std::isfinite(qdd);
    data.acceleration[i] = ap + data.aba_bias_acceleration[i] + data.motion_subspace[i] * qdd;
  }
  // a NaN or inf in q, v or tau: the pivots catch it where they read it, the unit-subspace
  // ones (a single entry of IA) not always
  return finite;
}

}  // namespace aimpc::model::detail
