// RobotData: the preallocated workspace of the algorithms over a RobotModel (the mjData of the
// mjModel/mjData split). Every algorithm writes its results here; after construction no
// algorithm allocates. Per-dof quantities are in the world frame at the world origin (spatial.h).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "aimpc/model/robot_model.h"
#include "aimpc/model/spatial.h"

namespace aimpc::model {

struct RobotData {
  explicit RobotData(const RobotModel& model);

  // --- kinematics (forwardKinematics) ---
  std::vector<Eigen::Matrix3d> rotation;  // joint frame orientation R_WF
  std::vector<Eigen::Vector3d> position;  // joint frame origin [m]
  std::vector<Vector6d> motion_subspace;  // s_i: unit joint motion (axis) at O
  std::vector<SpatialInertia> inertia;    // inertia attached to dof i, world frame at O
  // cos q_i, sin q_i of the revolute dofs (0, 0 on slides): the actuation's Euler terms reuse
  // them after the kinematics (actuation.h)
  Eigen::VectorXd joint_cos, joint_sin;
  // --- velocities (forwardKinematics with v) ---
  std::vector<Vector6d> velocity;  // V_i [rad/s; m/s]
  std::vector<Vector6d> momentum;  // h_i = I_i V_i
  // --- accelerations and forces (inverseDynamics and friends) ---
  std::vector<Vector6d> acceleration;   // A_i, including -gravity at the root [rad/s^2; m/s^2]
  std::vector<Vector6d> subtree_force;  // sum over the subtree of I A + V x* I V [N m; N]
  // --- composite quantities over the subtree of dof i ---
  std::vector<SpatialInertia> subtree_inertia;
  std::vector<Vector6d> subtree_momentum;
  std::vector<Matrix6d> subtree_inertia_rate;  // sum of dI/dt = V x* I - I V x
  // --- scratch for the derivative pairs ---
  std::vector<Vector6d> psi, xi, gamma, delta, inertia_s, inertia_rate_s;
  // --- articulated-body algorithm (forwardDynamics) ---
  std::vector<Matrix6d> aba_inertia;            // IA_i
  std::vector<Vector6d> aba_force;              // pA_i [N m; N]
  std::vector<Vector6d> aba_u;                  // U_i = IA_i s_i, then U_i / D_i
  std::vector<Vector6d> aba_bias_acceleration;  // c_i = V_i x s_i v_i
  Eigen::VectorXd aba_torque;                   // (u_i - U_i . c_i) / D_i

  // --- generalized results, sizes nv / nu ---
  Eigen::VectorXd tau;                          // inverse dynamics M a + n [N m]
  Eigen::VectorXd bias;                         // n(q, v) = C(q, v) v + g(q)
  Eigen::VectorXd gravity_torque;               // g(q)
  Eigen::VectorXd coriolis_transpose_velocity;  // C(q, v)^T v
  Eigen::MatrixXd mass_matrix;                  // M(q), armature included (nv x nv)
  Eigen::MatrixXd dtau_dq, dtau_dv;             // derivatives of inverse dynamics (nv x nv)
  Eigen::MatrixXd actuation;                    // S^T(q) (nv x nu)
  Eigen::VectorXd actuation_force;              // S^T(q) u
  Eigen::MatrixXd dactuation_dq;                // d(S^T(q) u)/dq (nv x nv)
  Eigen::MatrixXd mass_factor;           // lower Cholesky factor L of M = L L^T (the derivatives)
  Eigen::VectorXd mass_factor_inv_diag;  // 1 / L(i, i)
  // Constant generalized force added to the right-hand side of the forward dynamics,
  // M qdd + n = S^T u + external_force (e.g. a model-offset estimate); zero unless set.
  Eigen::VectorXd external_force;
  Eigen::VectorXd qdd;  // forward dynamics result [rad/s^2]
  // environment dynamics (environment_dynamics.h) workspace
  Eigen::MatrixXd env_jacobian, env_jacobian_r, env_n;        // 3 x nv, 3 x nv, nv x nv
  Eigen::VectorXd env_j, env_dlambda_dq, env_dlambda_dv;      // nv
  Eigen::MatrixXd env_guide_dq, env_guide_dv;                 // 3 x nv: d f_g / dq, d f_g / dqdot
  Eigen::Vector3d env_guide_force = Eigen::Vector3d::Zero();  // f_g [N, world]
  double env_lambda = 0.0;                                    // interaction force [N]
  // [dqdd/dq, dqdd/dv, dqdd/du] (nv x (2 nv + nu)), row-major for the multi-column Cholesky
  // solve; read it through the three views below.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rhs;
  auto dqdd_dq() const { return rhs.leftCols(rotation.size()); }
  auto dqdd_dv() const { return rhs.middleCols(rotation.size(), rotation.size()); }
  auto dqdd_du() const { return rhs.rightCols(rhs.cols() - 2 * rotation.size()); }
};

}  // namespace aimpc::model
