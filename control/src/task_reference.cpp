#include "aimpc/control/task_reference.h"

#include <algorithm>
#include <cmath>

#include "aimpc/interaction/task_frame.h"

namespace aimpc::control {
namespace {

// Quintic rest-to-rest blend s(tau), tau in [0, 1], and its derivative ds/dtau.
void quintic(double tau, double& s, double& ds) {
  tau = std::clamp(tau, 0.0, 1.0);
  s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
  ds = 30 * tau * tau * (1 - 2 * tau + tau * tau);
}

// Position and rate of a rest-to-rest profile (push, lift) at time t from its start: 0 before
// it starts or when there is none.
void sampleProfile(const std::optional<tasks::TimeOptimalProfile>& p, double t, double& s,
                   double& sd) {
  double sdd;
  s = sd = 0.0;
  if (p && t > 0.0) p->sample(t, s, sd, sdd);
}

}  // namespace

TaskReference::TaskReference(const TaskSettings& s, const model::RobotModel& m,
                             const Eigen::VectorXd& x0, const Eigen::Vector3d& ee0,
                             const Eigen::Vector4d& ee_quat0, const tasks::DoorTask* door)
    : s_(s), m_(m), x0_(x0), ee0_(ee0), quat0_(ee_quat0), door_(door) {
  if (s.task == TaskType::kLift)
    lift_ = tasks::TimeOptimalProfile::plan(0.0, 0.0, s.lift_height, s.lift_max_velocity,
                                            s.lift_max_acceleration);
  if (s.task == TaskType::kPush)
    push_ = tasks::TimeOptimalProfile::plan(0.0, 0.0, s.push_distance, s.push_max_velocity,
                                            s.push_max_acceleration);
}

void TaskReference::doorAngle(double t, double& th, double& thd, double& thdd) const {
  door_->angleAhead(std::max(0.0, t - now_), th, thd, thdd);
}

void TaskReference::state(double t, Eigen::Ref<Eigen::VectorXd> x) const {
  x = x0_;
  if (!m_.hasOmniwheels()) return;  // a fixed base: the arm holds its start, the EE cost moves it
  t = std::min(t, frozen_);
  const auto& w = m_.omniwheels();
  const int nv = m_.nv();
  x[w.dof_pitch] = 0.0;
  x[w.dof_roll] = 0.0;
  if (s_.task == TaskType::kPush) {  // the ball follows the grasp point's displacement
    double a, rate;
    sampleProfile(push_, t, a, rate);
    x[w.dof_x] += a * s_.interaction_direction.x();
    x[w.dof_y] += a * s_.interaction_direction.y();
    x[nv + w.dof_x] = rate * s_.interaction_direction.x();
    x[nv + w.dof_y] = rate * s_.interaction_direction.y();
  }
  if (s_.task == TaskType::kDoor && door_->started() && t >= 0.0) {
    double th, thd, thdd;
    doorAngle(t, th, thd, thdd);
    const Eigen::Vector2d b = door_->ballPosition(th), bv = door_->ballVelocity(th, thd);
    x[w.dof_x] = b.x();
    x[w.dof_y] = b.y();
    x[nv + w.dof_x] = bv.x();
    x[nv + w.dof_y] = bv.y();
  }
  if (s_.task == TaskType::kDrive) {
    double a, da;
    quintic(t / s_.move_time, a, da);
    x[w.dof_x] = x0_[w.dof_x] + a * (s_.goal.x() - x0_[w.dof_x]);
    x[w.dof_y] = x0_[w.dof_y] + a * (s_.goal.y() - x0_[w.dof_y]);
    const double rate = t >= 0 && t <= s_.move_time ? da / s_.move_time : 0.0;
    x[nv + w.dof_x] = rate * (s_.goal.x() - x0_[w.dof_x]);
    x[nv + w.dof_y] = rate * (s_.goal.y() - x0_[w.dof_y]);
  }
}

Eigen::Vector3d TaskReference::eePosition(double t) const {
  t = std::min(t, frozen_);
  if (s_.task == TaskType::kDoor) {
    if (t < 0.0) return ee0_;
    if (!door_->started()) {  // the approach to the handle's height, or waiting for the grasp
      if (!std::isfinite(s_.door_handle_height)) return ee0_;
      double a, da;
      quintic(t / s_.door_approach_time, a, da);
      return {ee0_.x(), ee0_.y(), ee0_.z() + a * (s_.door_handle_height - ee0_.z())};
    }
    double th, thd, thdd;
    doorAngle(t, th, thd, thdd);
    return door_->gripperPosition(th);
  }
  if (s_.task == TaskType::kLift) {
    double h, rate;
    sampleProfile(lift_, t - s_.lift_start, h, rate);
    return ee0_ + Eigen::Vector3d(0.0, 0.0, h);
  }
  if (s_.task == TaskType::kPush) {
    double a, rate;
    sampleProfile(push_, t, a, rate);
    return ee0_ + a * s_.interaction_direction;
  }
  if (s_.task != TaskType::kReach) return ee0_;
  const double half = 0.5 * s_.reach_period, tr = t - s_.reach_start;
  double a = 0.0, da;
  if (tr > 0 && tr < half) {
    quintic(tr / half, a, da);
  } else if (tr >= half && tr < 2 * half) {
    quintic((tr - half) / half, a, da);
    a = 1.0 - a;
  }
  return ee0_ + a * s_.reach_offset;
}

void TaskReference::rebaseBall(const Eigen::Vector2d& ball) {
  if (!m_.hasOmniwheels()) return;
  const auto& w = m_.omniwheels();
  x0_[w.dof_x] = ball.x();
  x0_[w.dof_y] = ball.y();
}

bool TaskReference::motionDone(double t) const {
  switch (s_.task) {
    case TaskType::kBalance:
      return true;
    case TaskType::kDrive:
      return t >= s_.move_time;
    case TaskType::kReach:
      return t >= s_.reach_start + s_.reach_period;
    case TaskType::kPush:
      return push_ && t >= push_->duration();
    case TaskType::kLift:
      return lift_ && t >= s_.lift_start + lift_->duration();
    case TaskType::kDoor:
      return door_->started() && door_->remainingTime() <= 0.0;
  }
  return false;
}

bool TaskReference::reaching(double t) const {
  if (s_.task == TaskType::kPush || s_.task == TaskType::kDoor || s_.task == TaskType::kLift)
    return t >= 0.0;  // the whole task
  return s_.task == TaskType::kReach && t >= s_.reach_start &&
         t <= s_.reach_start + s_.reach_period;
}

interaction::InteractionTask TaskReference::interactionTask(double t) const {
  interaction::InteractionTask it;
  if (s_.task == TaskType::kDoor) {
    double th, thd, thdd;
    doorAngle(t, th, thd, thdd);
    it.direction = door_->direction(th);
    it.p_d = door_->gripperPosition(th);
    it.pdot_d = door_->gripperVelocity(th, thd);
    it.xddot_d = it.direction.dot(door_->gripperAcceleration(th, thd, thdd));
  } else {
    const double h = 1e-3;
    const Eigen::Vector3d pp = eePosition(t + h), pm = eePosition(t - h);
    it.direction = s_.interaction_direction;
    it.p_d = eePosition(t);
    it.pdot_d = (pp - pm) / (2 * h);
    it.xddot_d = it.direction.dot(pp - 2 * it.p_d + pm) / (h * h);
  }
  interaction::taskFrameAlong(it.direction, it.task_frame);  // v is unit: never fails
  it.x_d = it.direction.dot(it.p_d);
  it.xdot_d = it.direction.dot(it.pdot_d);
  it.x0 = it.direction.dot(ee0_);
  it.guide_mass = s_.guide_mass;
  it.guide_stiffness = s_.guide_stiffness;
  it.guide_damping = s_.guide_damping;
  return it;
}

void TaskReference::fill(double t, double offset, double span, ocp::Reference& ref) {
  const int n = static_cast<int>(std::ceil(span / 0.05)) + 1;
  times_.resize(n);
  states_.resize(n, x0_);
  if (static_cast<int>(inputs_.size()) != n)  // the zero vector is a temporary: only to grow
    inputs_.resize(n, Eigen::VectorXd::Zero(m_.nu()));
  positions_.resize(n);
  quats_.resize(n);
  for (int i = 0; i < n; ++i) {
    times_[i] = t + 0.05 * i;
    state(times_[i] - offset, states_[i]);
    positions_[i] = eePosition(times_[i] - offset);
    quats_[i] = quat0_;
  }
  ref.setStateInput(times_, states_, inputs_);
  ref.setPose(times_, positions_, quats_);
}

}  // namespace aimpc::control
