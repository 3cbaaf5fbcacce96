// The whole-body MPC problem of paper eqs. 1-4 for a RobotModel: RobotDynamics, quadratic
// tracking of x_d(t), u_d(t) (eq. 1, diagonal Q and R), optional end-effector pose tracking,
// relaxed-barrier soft constraints on the joint ranges of limited joints and on every input's
// torque limit (eq. 4), and a quadratic terminal cost on the state.
#pragma once

#include <string>

#include "aimpc/model/robot_model.h"
#include "aimpc/ocp/problem.h"

namespace aimpc::ocp {

struct RobotProblemSettings {
  Vector state_weights;     // Q diagonal, size nx [1/unit^2]
  Vector input_weights;     // R diagonal, size nu [1/(N m)^2]
  Vector terminal_weights;  // Q_f diagonal, size nx
  bool end_effector_cost = false;
  std::string end_effector_frame = "grasp";
  Eigen::Matrix<double, 6, 1> end_effector_weights = Eigen::Matrix<double, 6, 1>::Zero();
  bool joint_limits = true;                                  // barrier on limited joints' ranges
  double joint_limit_mu = 1e-2, joint_limit_delta = 1e-3;    // [-], [rad]
  bool torque_limits = true;                                 // barrier on |u_k| <= limit_k
  double torque_limit_mu = 1e-2, torque_limit_delta = 1e-2;  // [-], [N m]
};

// Default weights: for the ballbot base Q = 10 diag(10, 10, 40, 0, 0 | 4, 4, 4, 2, 2) on
// (x, y, yaw, pitch, roll | rates), R = 2 I on the wheels (the benchmark problem of the
// issue tracker); arm joints 50 on angles and 10 on rates, arm torques R = 0.5; Q_f = 10 Q.
RobotProblemSettings defaultRobotProblemSettings(const model::RobotModel& model);

// Throws std::invalid_argument on inconsistent sizes (naming the field).
OptimalControlProblem makeRobotProblem(const model::RobotModel& model,
                                       const RobotProblemSettings& settings);

}  // namespace aimpc::ocp
