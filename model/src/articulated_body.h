// Articulated-body algorithm (ABA): qdd = M(q)^-1 (tau - n(q, v)) in O(nv), without forming M.
// Featherstone, "Rigid Body Dynamics Algorithms", 2008, Table 7.1, in the world-frame form of
// this library (spatial.h: every quantity at the world origin, so no frame transforms):
//   c_i  = V_i x s_i v_i                       (velocity-product acceleration)
//   IA_i = I_i + sum_children Ia_c,  pA_i = V_i x* I_i V_i + sum_children pa_c
//   U_i = IA_i s_i,  D_i = s_i . U_i + armature_i,  u_i = tau_i - s_i . pA_i
//   Ia_i = IA_i - U_i U_i^T / D_i,  pa_i = pA_i + Ia_i c_i + U_i u_i / D_i
//   qdd_i = (u_i - U_i . (A_parent + c_i)) / D_i,  A_i = A_parent + c_i + s_i qdd_i
// with A_root = -g (gravity as a root acceleration). The D_i are the pivots of an LDL^T
// factorization of M, so all are positive exactly when M is positive definite.
#pragma once

#include "aimpc/model/robot_data.h"

namespace aimpc::model::detail {

// An inertia and a bias force attached to the body of one dof, both at the world origin: the
// body then needs f = inertia A + force besides its own (A its spatial acceleration with the
// root's -gravity, as every A of the pass). The environment of eq. 8 enters this way
// (environment_dynamics.cpp).
struct BodyLoad {
  int dof = -1;  // -1: none
  Matrix6d inertia = Matrix6d::Zero();
  Vector6d force = Vector6d::Zero();
};

// Requires kinematicsPass(q) and velocityPass(v). tau: size nv [N m | N], the generalized
// force S^T u + f_ext. Writes qdd [rad/s^2 | m/s^2] into data.qdd and the spatial accelerations
// into data.acceleration. Returns false (qdd left non-finite) when some D_i is not positive or
// qdd is not finite (NaN or inf in q, v or tau).
bool articulatedBodyPass(const RobotModel& model, RobotData& data, ConstVectorRef v,
                         ConstVectorRef tau, const BodyLoad* load = nullptr);

}  // namespace aimpc::model::detail
