// Generalized-momentum observer (Haddadin, De Luca and Albu-Schaeffer, "Robot Collisions: A
// Survey on Detection, Isolation, and Identification", T-RO 2017, eq. 25; DESIGN.md section 7):
//   p = M(q) v,   r = K_O (p - p(0) - integral_0^t (tau_act + C^T(q, v) v - g(q) + r) dt),
// so that rdot = K_O (tau_ext - r): r is tau_ext through a first-order filter of bandwidth K_O.
// tau_act is the generalized actuator force S^T(q) tau (measured torques for force estimation,
// commanded torques for model-offset compensation). Discrete form at the control period: the
// integral takes C^T v - g by the trapezoidal rule and tau_act, r as held over the step. r: the
// generalized force the environment (or the model error) exerts ON the robot [N on slides, N m on
// hinges], size nv. No allocation per update.
#pragma once

#include "aimpc/model/robot_data.h"
#include "aimpc/model/robot_model.h"

namespace aimpc::interaction {

class MomentumObserver {
 public:
  // gain K_O > 0 [1/s]. Throws std::invalid_argument otherwise.
  MomentumObserver(const model::RobotModel& model, double gain);
  // Starts at (q, v) with r = 0.
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q,
             const Eigen::Ref<const Eigen::VectorXd>& v);
  // One step of length dt [s] with the state at the end of the step and the generalized actuator
  // force applied over it. Returns false (and keeps the previous estimate) on non-finite input.
  bool update(double dt, const Eigen::Ref<const Eigen::VectorXd>& q,
              const Eigen::Ref<const Eigen::VectorXd>& v,
              const Eigen::Ref<const Eigen::VectorXd>& tau_act);
  const Eigen::VectorXd& externalForce() const { return r_; }
  double gain() const { return gain_; }

 private:
  const model::RobotModel& model_;
  model::RobotData data_;
  double gain_;
  bool started_ = false;
  Eigen::VectorXd p0_, integral_, beta_, r_, p_;
};

}  // namespace aimpc::interaction
