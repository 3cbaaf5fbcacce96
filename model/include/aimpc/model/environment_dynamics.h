// Robot-environment forward dynamics of paper eqs. 7-8 (DESIGN.md section 5) and its exact
// first derivatives. Along the unit direction v (world) of the manipulation path the
// environment is m xddot + b xdot + k (x - x0) + f_s = lambda with x = v^T p_ee(q); the robot
// feels -lambda v at the end-effector frame and the virtual force -f_ee:
//   (M + m j j^T) qddot = S^T u + f_ext - n - J^T f_ee - j (m v^T Jdot qdot + b j^T qdot
//                                                         + k (v^T p - x0) + f_s),   j = J^T v,
// J the 3 x nv position Jacobian of the frame. Derivatives from the identity
// ID_env(q, qdot, qddot) = S^T u + f_ext with ID_env = ID + J^T f_ee + j lambda(q, qdot, qddot):
//   dqddot/dq = Mt^-1 (d(S^T u)/dq - dID/dq - N_(f_ee + lambda v) - j dlambda/dq),
//   dqddot/dqdot = -Mt^-1 (dID/dqdot + j dlambda/dqdot),  dqddot/du = Mt^-1 S^T,
// with N_w = d(J^T w)/dq for a fixed world vector w and the point-acceleration derivatives of
// model/README.md ("Environment terms"). Units: m [kg], b [N s/m], k [N/m], f_s [N], x0 [m],
// f_ee [N] (world). m, b, k must be >= 0 (a negative m can make Mt indefinite).
//
// Guide (our addition, paper eq. 7 with v a principal direction of the 3-D impedance): a
// mechanism that holds the handle on its path (a rail, a door hinge) resists motion across v.
// With P = I - v v^T the robot then also supplies
//   f_g = P (m_g pddot + d_g pdot + k_g (p - p_g)),   pddot = J qddot + Jdot qdot,
// i.e. Mt gains m_g J^T P J and the right-hand side -J^T P (m_g Jdot qdot + d_g pdot +
// k_g (p - p_g)). m_g [kg], k_g [N/m], d_g [N s/m] >= 0, anchor p_g [m, world] (the path point).
// The rigid guide is approximated by a heavy, stiff, damped point: a large m_g keeps the mode
// sqrt(k_g / m_g) slow enough for the long RK4 intervals of the MPC grid, where a stiff
// spring alone (no m_g) would make the rollout diverge. Without the guide the model cannot
// know that the handle carries the robot's weight when it leans on it, and pushing a guided
// handle makes the balancing MPC lie down on it (issue 5). Derivatives: N_(f_g) joins N_w,
// -J^T P (m_g dpddot/dq + d_g dpdot/dq + k_g J) joins dqddot/dq and -J^T P (m_g dpddot/dqdot +
// d_g J) joins dqddot/dqdot (at fixed qddot, as lambda's).
#pragma once

#include <Eigen/Core>

#include "aimpc/model/robot_data.h"

namespace aimpc::model {

struct EnvironmentParameters {
  int frame = -1;  // end-effector frame index
  double mass = 0.0, damping = 0.0, stiffness = 0.0, static_force = 0.0;
  double equilibrium = 0.0;                                 // x0 [m]
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();     // v, unit, world
  Eigen::Vector3d virtual_force = Eigen::Vector3d::Zero();  // f_ee [N], world
  double guide_mass = 0.0;                                  // m_g [kg]
  double guide_stiffness = 0.0, guide_damping = 0.0;        // k_g [N/m], d_g [N s/m]
  Eigen::Vector3d guide_anchor = Eigen::Vector3d::Zero();   // p_g [m], world
};

// EnvironmentParameters as a flat vector (to hand it to another thread, e.g. mpc::MpcThread):
// [m, b, k, f_s, x0, v (3), f_ee (3), m_g, k_g, d_g, p_g (3)]; the frame index is not packed.
constexpr int kPackedEnvironmentSize = 17;
void packEnvironmentParameters(const EnvironmentParameters& env, VectorRef out);
// Reads what pack wrote into `env` (its frame is kept); in.size() must be kPackedEnvironmentSize.
void unpackEnvironmentParameters(ConstVectorRef in, EnvironmentParameters& env);

// Forward dynamics into data.qdd; data.env_lambda receives the interaction force lambda [N].
// By the articulated-body pass (articulated_body.h) with the environment as a load on the
// frame's body: the point mass Lambda = m v v^T + m_g P at p (the inertia X^T Lambda X, X =
// [-[p]x, I]) and the forces f_ee, lambda's and f_g's other terms; Mt is not formed (0.67 us
// against 0.97 us for M, Mt and its Cholesky factor, `aimpc_kernels_benchmark`). The
// derivatives start from the same pass (their qdd is this one's bit for bit) and form Mt for
// their solve. Returns false when Mt is not positive definite or a parameter is invalid.
bool environmentForwardDynamics(const RobotModel& model, RobotData& data,
                                const EnvironmentParameters& env, ConstVectorRef q,
                                ConstVectorRef v, ConstVectorRef u);
// The same with derivatives in data.dqdd_dq(), dqdd_dv(), dqdd_du().
bool environmentForwardDynamicsDerivatives(const RobotModel& model, RobotData& data,
                                           const EnvironmentParameters& env, ConstVectorRef q,
                                           ConstVectorRef v, ConstVectorRef u);

}  // namespace aimpc::model
