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
};

// Forward dynamics into data.qdd; data.env_lambda receives the interaction force lambda [N].
// Returns false when Mt is not positive definite or a parameter is invalid.
bool environmentForwardDynamics(const RobotModel& model, RobotData& data,
                                const EnvironmentParameters& env, ConstVectorRef q,
                                ConstVectorRef v, ConstVectorRef u);
// The same with derivatives in data.dqdd_dq(), dqdd_dv(), dqdd_du().
bool environmentForwardDynamicsDerivatives(const RobotModel& model, RobotData& data,
                                           const EnvironmentParameters& env, ConstVectorRef q,
                                           ConstVectorRef v, ConstVectorRef u);

}  // namespace aimpc::model
