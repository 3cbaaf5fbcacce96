#include "aimpc/interaction/momentum_observer.h"

#include <cmath>
#include <stdexcept>

#include "aimpc/model/generalized_momentum.h"
#include "aimpc/model/inverse_dynamics.h"
#include "aimpc/model/mass_matrix.h"

namespace aimpc::interaction {

MomentumObserver::MomentumObserver(const model::RobotModel& model, double gain)
    : model_(model),
      data_(model),
      gain_(gain),
      p0_(Eigen::VectorXd::Zero(model.nv())),
      integral_(p0_),
      beta_(p0_),
      r_(p0_),
      p_(p0_) {
  if (!(gain > 0.0) || !std::isfinite(gain))
    throw std::invalid_argument("MomentumObserver: gain K_O must be finite and > 0");
}

void MomentumObserver::reset(const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& v) {
  p0_.noalias() = model::massMatrix(model_, data_, q) * v;
  integral_.setZero();
  r_.setZero();
  // beta = C^T v - g at the start, for the first integration step
  beta_ = model::coriolisTransposeVelocity(model_, data_, q, v);
  beta_ -= model::gravityForces(model_, data_, q);
  started_ = true;
}

bool MomentumObserver::update(double dt, const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& v,
                              const Eigen::Ref<const Eigen::VectorXd>& tau_act) {
  if (!(dt > 0.0) || !q.allFinite() || !v.allFinite() || !tau_act.allFinite()) return false;
  if (!started_) reset(q, v);
  // Integrate over the step: beta = C^T v - g by the trapezoidal rule (it is known at both ends),
  // tau_act as applied over the step, r from the start of the step.
  integral_ += (0.5 * beta_ + tau_act + r_) * dt;
  beta_ = model::coriolisTransposeVelocity(model_, data_, q, v);
  beta_ -= model::gravityForces(model_, data_, q);
  integral_ += (0.5 * dt) * beta_;
  p_.noalias() = model::massMatrix(model_, data_, q) * v;
  r_ = gain_ * (p_ - p0_ - integral_);
  return r_.allFinite();
}

}  // namespace aimpc::interaction
