#include "aimpc/tasks/door_task.h"

#include <cmath>
#include <stdexcept>

namespace aimpc::tasks {
namespace {

DoorEkf::Prior prior(const DoorTaskSettings& s, const Eigen::Vector2d& grasp) {
  DoorEkf::Prior p;
  p.grasp_position = grasp;
  p.opening_direction = s.opening_direction;
  p.hinge_side = s.hinge_side;
  p.radius = s.nominal_radius;
  p.direction_from_motion = s.direction_from_motion;
  p.yaw_std = s.yaw_std;
  return p;
}

const DoorTaskSettings& checked(const DoorTaskSettings& s) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(s.target)) throw std::invalid_argument("DoorTask: target must be finite and > 0");
  if (!positive(s.nominal_radius))
    throw std::invalid_argument("DoorTask: nominal_radius must be finite and > 0");
  if (!std::isfinite(s.replan_time_constant) || s.replan_time_constant < 0.0)
    throw std::invalid_argument("DoorTask: replan_time_constant must be finite and >= 0");
  return s;
}

}  // namespace

DoorTask::DoorTask(const DoorTaskSettings& s)
    : settings_(checked(s)),
      ekf_(prior(s, Eigen::Vector2d::Zero()), s.ekf),
      replanner_(s.max_rate, s.max_acceleration) {}

void DoorTask::start(const Eigen::Vector3d& grasp, const Eigen::Vector2d& ball) {
  ekf_ = DoorEkf(prior(settings_, grasp.head<2>()), settings_.ekf);
  replanner_.reset(0.0, 0.0, settings_.target);
  height_ = grasp.z();
  ball_start_ = ball;
  ball_offset_ = grasp.head<2>() - ball;
  started_ = true;
}

bool DoorTask::update(double dt, const Eigen::Vector3d& grasp_measured) {
  if (!started_ || !std::isfinite(dt) || dt < 0.0) return false;
  const bool measured = ekf_.step(dt, grasp_measured.head<2>());
  if (settings_.replan_time_constant > 0.0)
    replanner_.stepToward(dt, ekf_.angle(), ekf_.angularRate(), settings_.replan_time_constant);
  else
    replanner_.step(dt);
  return measured;
}

void DoorTask::angleAhead(double ahead, double& theta, double& rate, double& acceleration) const {
  if (!started_) {
    theta = rate = acceleration = 0.0;
    return;
  }
  replanner_.profile().sample(ahead, theta, rate, acceleration);
}

Eigen::Vector3d DoorTask::gripperPosition(double theta) const {
  const Eigen::Vector2d p = ekf_.handlePosition(theta);
  return {p.x(), p.y(), height_};
}

Eigen::Vector3d DoorTask::gripperVelocity(double theta, double rate) const {
  return ekf_.radius() * rate * direction(theta);
}

Eigen::Vector3d DoorTask::gripperAcceleration(double theta, double rate,
                                              double acceleration) const {
  const Eigen::Vector2d u = (ekf_.handlePosition(theta) - ekf_.hinge()).normalized();
  Eigen::Vector3d a = ekf_.radius() * acceleration * direction(theta);
  a.head<2>() -= ekf_.radius() * rate * rate * u;
  return a;
}

Eigen::Vector2d DoorTask::ballPosition(double theta) const {
  if (!settings_.ball_arc) return ball_start_;
  return ekf_.handlePosition(theta) - ball_offset_;
}

Eigen::Vector2d DoorTask::ballVelocity(double theta, double rate) const {
  if (!settings_.ball_arc) return Eigen::Vector2d::Zero();
  return gripperVelocity(theta, rate).head<2>();
}

Eigen::Vector3d DoorTask::direction(double theta) const {
  const Eigen::Vector2d t = ekf_.openingTangent(theta);
  return {t.x(), t.y(), 0.0};
}

}  // namespace aimpc::tasks
