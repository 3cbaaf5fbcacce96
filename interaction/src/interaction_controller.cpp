#include "aimpc/interaction/interaction_controller.h"

#include <algorithm>
#include <cmath>

namespace aimpc::interaction {
namespace {

bool finite(const InteractionTask& t, const InteractionMeasurement& m) {
  return std::isfinite(t.x_d) && std::isfinite(t.xdot_d) && std::isfinite(t.xddot_d) &&
         std::isfinite(t.x0) && t.direction.allFinite() &&
         std::abs(t.direction.norm() - 1.0) < 1e-6 && t.p_d.allFinite() && t.pdot_d.allFinite() &&
         t.task_frame.allFinite() && std::isfinite(t.guide_mass) && t.guide_mass >= 0 &&
         std::isfinite(t.guide_stiffness) && t.guide_stiffness >= 0 &&
         std::isfinite(t.guide_damping) && t.guide_damping >= 0 && m.p.allFinite() &&
         m.pdot.allFinite() && m.force_applied.allFinite();
}

void setModel(const InteractionTask& task, double mass, double damping, double stiffness,
              double static_force, const Eigen::Vector3d& f_ee, model::EnvironmentParameters& out) {
  out.mass = mass;
  out.damping = damping;
  out.stiffness = stiffness;
  out.static_force = static_force;
  out.equilibrium = task.x0;
  out.direction = task.direction;
  out.virtual_force = f_ee;
  out.guide_mass = task.guide_mass;
  out.guide_stiffness = task.guide_stiffness;
  out.guide_damping = task.guide_damping;
  out.guide_anchor = task.p_d;
}

}  // namespace

bool PdInteraction::update(double dt, const InteractionTask& task,
                           const InteractionMeasurement& meas, model::EnvironmentParameters& out) {
  Eigen::Vector3d f;
  if (!(dt > 0.0) || !finite(task, meas) ||
      !pd_.force(task.p_d, task.pdot_d, meas.p, meas.pdot, task.task_frame, f))
    return false;
  setModel(task, 0.0, 0.0, 0.0, 0.0, f, out);
  terms_ = {task.direction.dot(f), 0.0};
  return true;
}

bool MiacInteraction::update(double dt, const InteractionTask& task,
                             const InteractionMeasurement& meas,
                             model::EnvironmentParameters& out) {
  Eigen::Vector3d f;
  if (!(dt > 0.0) || !finite(task, meas) ||
      !pd_.force(task.p_d, task.pdot_d, meas.p, meas.pdot, task.task_frame, f))
    return false;
  const double x1 = task.direction.dot(meas.p) - task.x0, x2 = task.direction.dot(meas.pdot);
  if (!started_ || bandwidth_ <= 0.0) {
    x1f_ = x1;
    x2f_ = x2;
    started_ = true;
  } else {
    const double a = std::min(1.0, bandwidth_ * dt);
    x1f_ += a * (x1 - x1f_);
    x2f_ += a * (x2 - x2f_);
  }
  const std::size_t rejected = filter_.rejectedByGate();
  if (meas.force_valid) filter_.update(x1f_, x2f_, task.direction.dot(meas.force_applied));
  gated_ = filter_.rejectedByGate() > rejected;
  const Eigen::Vector4d& pi = filter_.estimate();
  setModel(task, pi[0], pi[1], pi[2], pi[3], f, out);
  terms_ = {task.direction.dot(f), 0.0};
  return true;
}

bool MracInteraction::update(double dt, const InteractionTask& task,
                             const InteractionMeasurement& meas,
                             model::EnvironmentParameters& out) {
  if (!finite(task, meas)) return false;
  const double x = task.direction.dot(meas.p), xdot = task.direction.dot(meas.pdot);
  Eigen::Vector3d f;
  if (!law_.update(dt, task.x_d, task.xdot_d, task.xddot_d, x, xdot, task.x0) ||
      !law_.forceVector(task.direction, f))
    return false;
  setModel(task, 0.0, 0.0, 0.0, 0.0, f, out);
  terms_ = {law_.feedbackTerm(), law_.adaptiveTerm()};
  return true;
}

}  // namespace aimpc::interaction
