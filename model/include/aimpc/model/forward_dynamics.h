// Forward dynamics of paper eq. 7a without environment:
// qddot = M(q)^-1 (S^T(q) u + f_ext - n(q, v)), f_ext = data.external_force (constant, default 0),
// and its exact first derivatives (the state-space flow f(x, u) = [v; qddot] of eq. 3).
// qddot by the articulated-body algorithm (model/src/articulated_body.h, O(nv), no M); the
// derivatives solve with the Cholesky factor of M(q) from the composite-rigid-body algorithm.
// Derivatives from the identity ID(q, v, qddot) = S^T(q) u:
//   dqddot/dq = M^-1 (d(S^T u)/dq - dID/dq),  dqddot/dv = -M^-1 dID/dv,  dqddot/du = M^-1 S^T.
// q, v: size nv; u: size nu. Results in data.qdd [rad/s^2 | m/s^2] and the views
// data.dqdd_dq() (nv x nv), data.dqdd_dv() (nv x nv), data.dqdd_du() (nv x nu). No allocation.
#pragma once

#include "aimpc/model/robot_data.h"

namespace aimpc::model {

// Returns false (and leaves qdd non-finite) when M is not positive definite (an articulated
// pivot D_i <= 0) or qdd is not finite (NaN or inf in q, v or u).
bool forwardDynamics(const RobotModel& model, RobotData& data, ConstVectorRef q, ConstVectorRef v,
                     ConstVectorRef u);
// Computes qdd and its derivatives. Returns false as forwardDynamics does.
bool forwardDynamicsDerivatives(const RobotModel& model, RobotData& data, ConstVectorRef q,
                                ConstVectorRef v, ConstVectorRef u);
// Continuous-time Jacobians of f(x, u) = [v; qddot], x = [q; v]: A (nx x nx), B (nx x nu).
// Calls forwardDynamicsDerivatives.
bool stateSpaceJacobians(const RobotModel& model, RobotData& data, ConstVectorRef x,
                         ConstVectorRef u, Eigen::Ref<Eigen::MatrixXd> a,
                         Eigen::Ref<Eigen::MatrixXd> b);

// A = [[0, I], [dqdd/dq, dqdd/dv]], B = [[0], [dqdd/du]] from the derivatives already in data
// (after forwardDynamicsDerivatives or environmentForwardDynamicsDerivatives).
void assembleStateSpaceJacobians(const RobotData& data, Eigen::Ref<Eigen::MatrixXd> a,
                                 Eigen::Ref<Eigen::MatrixXd> b);

}  // namespace aimpc::model
