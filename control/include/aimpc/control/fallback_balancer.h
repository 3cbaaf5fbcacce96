// The safety supervisor's fallback (issue 12; safety_supervisor.h): a discrete-time LQR of the
// planning model linearized upright at the start state, computed once at construction, that
// balances the robot and stops the arm with no MPC.
//
//   equilibrium:   for a pose q (ball, yaw and arm given), the base pitch and roll and the
//                  inputs u with S^T(q) u = g(q) (at rest nothing accelerates: the COM over the
//                  ball, the arm's weight held; S^T = model::actuationMatrix, g the gravity
//                  forces), by Newton's method on [u, pitch, roll] (nv = nu + 2 equations for
//                  the ballbot, nv = nu for a fixed base; otherwise u = (S^T)^+ g, least squares);
//   linearization: x_eq = the start state at its equilibrium and at rest (nx = 2 nv),
//                  A, B = model::stateSpaceJacobians at (x_eq, u_eq);
//   discretization: the zero-order hold over the control period h, by the series
//                  A_d = sum_k (A h)^k / k!,  B_d = sum_k A^k h^(k+1) / (k+1)! B   (k <= 6);
//   LQR:           P = Q + A_d^T P A_d - A_d^T P B_d (R + B_d^T P B_d)^-1 B_d^T P A_d (the discrete
//                  algebraic Riccati equation, solved by structured doubling),
//                  K = (R + B_d^T P B_d)^-1 B_d^T P A_d;
//   control:       u = clamp(u_hold - K (x - x_hold)) with the actuator limits, where engage(x)
//                  sets x_hold = x at rest with the ball, yaw and arm where they are and the base
//                  at that pose's equilibrium, u_hold its inputs.
// Q = diag(weights by dof kind), R = diag(1 / limit_k^2) * input_weight (Bryson's rule).
// Units: SI (m, rad, s, N m). No allocation in engage() and control() after construction.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <string>

#include "aimpc/model/robot_data.h"
#include "aimpc/model/robot_model.h"

namespace aimpc::control {

struct FallbackSettings {
  // State weights of Q per dof kind: position [1/m^2 or 1/rad^2] and velocity [s^2/m^2 or
  // s^2/rad^2].
  double ball_position = 100.0, ball_velocity = 40.0;
  double base_angle = 200.0, base_rate = 10.0;  // pitch and roll
  double yaw = 1.0, yaw_rate = 1.0;
  double joint_position = 100.0, joint_velocity = 5.0;  // arm joints
  double input_weight = 10.0;                           // [-] R = input_weight * diag(1 / limit^2)
};

class FallbackBalancer {
 public:
  // x_start: the planning state of the start pose (size nx; the base angles and velocities are
  // taken upright and at rest). control_period [s] > 0. Throws std::invalid_argument when the
  // linearization or the Riccati equation fails (naming what), e.g. an uncontrollable model.
  FallbackBalancer(const model::RobotModel& model, const Eigen::VectorXd& x_start,
                   double control_period, const FallbackSettings& settings = {});

  // Holds the state x from now on (see above). offset (size nv, or empty): a generalized force
  // the planning model misses (the controller's model-offset estimate), included in the hold's
  // equilibrium S^T u = g - offset.
  void engage(const Eigen::VectorXd& x, const Eigen::VectorXd& offset = Eigen::VectorXd());
  // The inputs for the state x (size nu, limited). Returns false when x or the result is not
  // finite (u then zero).
  bool control(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> u) const;

  const Eigen::MatrixXd& gain() const { return k_; }            // K (nu x nx)
  const Eigen::MatrixXd& riccati() const { return p_; }         // P (nx x nx)
  const Eigen::MatrixXd& discreteA() const { return a_d_; }     // A_d (nx x nx)
  const Eigen::MatrixXd& discreteB() const { return b_d_; }     // B_d (nx x nu)
  const Eigen::MatrixXd& stateWeight() const { return q_; }     // Q
  const Eigen::MatrixXd& inputWeight() const { return r_; }     // R
  const Eigen::VectorXd& holdState() const { return x_hold_; }  // x_hold
  const Eigen::VectorXd& holdInput() const { return u_hold_; }  // u_hold

 private:
  // x_hold_ (its base angles) and u_hold_ at the equilibrium of x_hold_'s pose.
  void equilibrium();
  void residual(const Eigen::VectorXd& q, Eigen::VectorXd& out);

  const model::RobotModel& model_;
  model::RobotData data_;
  Eigen::MatrixXd a_d_, b_d_, q_, r_, p_, k_, actuation_pinv_, jac_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd x_hold_, u_hold_, limits_, q_eq_, res_, res_eps_, step_, offset_;
  bool square_ = false;
  mutable Eigen::VectorXd dx_;
};

}  // namespace aimpc::control
