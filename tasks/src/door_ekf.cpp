#include "aimpc/tasks/door_ekf.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aimpc::tasks {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("DoorEkf: ") + what);
}

bool finitePositive(double x) {
  return std::isfinite(x) && x > 0.0;
}
bool finiteNonNegative(double x) {
  return std::isfinite(x) && x >= 0.0;
}

}  // namespace

DoorEkf::DoorEkf(const Prior& prior, const Settings& settings)
    : prior_(prior), settings_(settings) {
  const Prior& p = prior_;
  require(p.grasp_position.allFinite(), "prior.grasp_position must be finite");
  require(p.opening_direction.allFinite() && p.opening_direction.norm() > 0.0,
          "prior.opening_direction must be finite and nonzero");
  require(p.hinge_side == 1 || p.hinge_side == -1, "prior.hinge_side must be +1 or -1");
  require(finitePositive(p.radius), "prior.radius must be finite and > 0");
  require(std::isfinite(p.angle), "prior.angle must be finite");
  require(std::isfinite(p.angular_rate), "prior.angular_rate must be finite");
  require(finitePositive(p.radius_std), "prior.radius_std must be finite and > 0");
  require(finitePositive(p.hinge_std), "prior.hinge_std must be finite and > 0");
  require(finitePositive(p.angle_std), "prior.angle_std must be finite and > 0");
  require(finitePositive(p.angular_rate_std), "prior.angular_rate_std must be finite and > 0");
  require(finitePositive(p.yaw_std), "prior.yaw_std must be finite and > 0");
  const Settings& s = settings_;
  require(finitePositive(s.measurement_std), "settings.measurement_std must be finite and > 0");
  require(finiteNonNegative(s.hinge_random_walk),
          "settings.hinge_random_walk must be finite and >= 0");
  require(finiteNonNegative(s.radius_random_walk),
          "settings.radius_random_walk must be finite and >= 0");
  require(finiteNonNegative(s.angular_accel_psd),
          "settings.angular_accel_psd must be finite and >= 0");
  require(s.gate_nis > 0.0, "settings.gate_nis must be > 0 (+inf: no gate)");
  require(s.reacquire_after >= 0, "settings.reacquire_after must be >= 0 (0: never)");

  require(finiteNonNegative(p.direction_from_motion),
          "prior.direction_from_motion must be finite and >= 0");
  reset();
}

void DoorEkf::initialize(const Eigen::Vector2d& grasp, const Eigen::Vector2d& n, double angle,
                         double rate) {
  const Prior& p = prior_;
  n_ = n.normalized();
  const Eigen::Vector2d left(-n_.y(), n_.x());  // R(+90 deg) n
  u0_ = -sigma() * left;
  state_ << grasp - p.radius * u0_, p.radius, angle, rate, 0.0;
  // e = delta_r a + delta_psi b + [delta_c; 0; 0] over (c, r, psi) (see the header).
  State a = State::Zero(), b = State::Zero();
  a << -u0_, 1.0, 0.0, 0.0, 0.0;
  b << -sigma() * p.radius * n_, 0.0, 0.0, 0.0, 1.0;
  covariance_ =
      p.radius_std * p.radius_std * a * a.transpose() + p.yaw_std * p.yaw_std * b * b.transpose();
  covariance_.topLeftCorner<2, 2>() += p.hinge_std * p.hinge_std * Eigen::Matrix2d::Identity();
  covariance_(kAngle, kAngle) = p.angle_std * p.angle_std;
  covariance_(kRate, kRate) = p.angular_rate_std * p.angular_rate_std;
}

void DoorEkf::reset() {
  initialize(prior_.grasp_position, prior_.opening_direction, prior_.angle, prior_.angular_rate);
  window_.fill(Eigen::Vector2d::Zero());
  start_sum_.setZero();
  window_sum_.setZero();
  motion_count_ = 0;
  yaw_offset_ = 0.0;
  direction_found_ = prior_.direction_from_motion <= 0.0;
  last_innovation_.setZero();
  skipped_non_finite_ = gated_ = gated_in_a_row_ = over_gate_in_a_row_ = reacquired_ = 0;
  last_nis_ = std::numeric_limits<double>::quiet_NaN();
}

void DoorEkf::directionFromMotion(const Eigen::Vector2d& z) {
  if (direction_found_) return;
  // mean of the first kMotionWindow measurements (the door at rest) and of the latest ones
  const int slot = static_cast<int>(motion_count_ % kMotionWindow);
  if (motion_count_ < kMotionWindow) start_sum_ += z;
  window_sum_ += z - window_[slot];
  window_[slot] = z;
  ++motion_count_;
  if (motion_count_ < 2 * kMotionWindow) return;
  const Eigen::Vector2d start = start_sum_ / kMotionWindow;
  const Eigen::Vector2d d = window_sum_ / kMotionWindow - start;
  const double chord = d.norm();
  if (!(chord >= prior_.direction_from_motion)) return;
  // the chord from the closed handle turns toward the hinge by half its arc angle
  const auto arcAngle = [&](double length) {
    return 2.0 * std::asin(std::min(1.0, length / (2.0 * prior_.radius)));
  };
  const Eigen::Vector2d n = Eigen::Rotation2Dd(-sigma() * 0.5 * arcAngle(chord)) * (d / chord);
  const Eigen::Vector2d n_prior = prior_.opening_direction.normalized();
  yaw_offset_ = std::atan2(n_prior.x() * n.y() - n_prior.y() * n.x(), n_prior.dot(n));
  initialize(start, n, arcAngle((z - start).norm()), angularRate());
  direction_found_ = true;
}

Eigen::Vector2d DoorEkf::leafDirectionAt(double phi) const {
  return std::cos(phi) * u0_ + std::sin(phi) * n_;
}

Eigen::Vector2d DoorEkf::tangentAt(double phi) const {
  return -std::sin(phi) * u0_ + std::cos(phi) * n_;
}

Eigen::Vector2d DoorEkf::leafDirection(double theta) const {
  return leafDirectionAt(theta + sigma() * state_[kYaw]);
}

Eigen::Vector2d DoorEkf::handlePosition(double theta) const {
  return hinge() + radius() * leafDirection(theta);
}

Eigen::Vector2d DoorEkf::openingTangent(double theta) const {
  return tangentAt(theta + sigma() * state_[kYaw]);
}

Eigen::Vector2d DoorEkf::measurementFunction(const State& s) const {
  return s.head<2>() + s[kRadius] * leafDirectionAt(s[kAngle] + sigma() * s[kYaw]);
}

DoorEkf::MeasurementJacobian DoorEkf::measurementJacobian(const State& s) const {
  const double phi = s[kAngle] + sigma() * s[kYaw];
  MeasurementJacobian h;
  h.leftCols<2>().setIdentity();
  h.col(kRadius) = leafDirectionAt(phi);
  h.col(kAngle) = s[kRadius] * tangentAt(phi);
  h.col(kRate).setZero();
  h.col(kYaw) = sigma() * h.col(kAngle);
  return h;
}

bool DoorEkf::predict(double dt) {
  if (!std::isfinite(dt) || dt < 0.0) return false;
  const Settings& s = settings_;
  state_[kAngle] += state_[kRate] * dt;
  // P <- F P F^T + Q with F = I + dt e_theta e_thetadot^T, written out (no temporaries of F).
  Covariance p = covariance_;
  p.row(kAngle) += dt * covariance_.row(kRate);
  const State col_rate = p.col(kRate);
  p.col(kAngle) += dt * col_rate;
  p(kHingeX, kHingeX) += s.hinge_random_walk * dt;
  p(kHingeY, kHingeY) += s.hinge_random_walk * dt;
  p(kRadius, kRadius) += s.radius_random_walk * dt;
  p(kYaw, kYaw) += s.hinge_random_walk * dt;
  const double qa = s.angular_accel_psd;
  p(kAngle, kAngle) += qa * dt * dt * dt / 3.0;
  p(kAngle, kRate) += qa * dt * dt / 2.0;
  p(kRate, kAngle) += qa * dt * dt / 2.0;
  p(kRate, kRate) += qa * dt;
  covariance_ = 0.5 * (p + p.transpose());
  return true;
}

bool DoorEkf::update(const Eigen::Vector2d& z) {
  if (!z.allFinite()) {
    ++skipped_non_finite_;
    return false;
  }
  const MeasurementJacobian h = measurementJacobian(state_);
  const Eigen::Vector2d y = z - measurementFunction(state_);
  const double r = settings_.measurement_std * settings_.measurement_std;
  const auto innovationInverse = [&](Eigen::Matrix<double, kStateSize, 2>& pht) {
    pht = covariance_ * h.transpose();
    const Eigen::Matrix2d innovation_cov = h * pht + r * Eigen::Matrix2d::Identity();
    return Eigen::Matrix2d(innovation_cov.inverse());
  };
  Eigen::Matrix<double, kStateSize, 2> pht;
  Eigen::Matrix2d s_inv = innovationInverse(pht);
  if (!y.allFinite() || !s_inv.allFinite()) {
    ++skipped_non_finite_;
    return false;
  }
  last_nis_ = y.dot(s_inv * y);
  const bool over = direction_found_ && last_nis_ > settings_.gate_nis;
  over_gate_in_a_row_ = over ? over_gate_in_a_row_ + 1 : 0;
  if (over && (settings_.reacquire_after <= 0 ||
               gated_in_a_row_ < static_cast<std::size_t>(settings_.reacquire_after))) {
    ++gated_;
    ++gated_in_a_row_;
    return false;
  }
  if (over) {  // re-acquire: the angle, not the measurement, is off
    const double along = y.dot(tangentAt(angle() + sigma() * state_[kYaw])) / radius();
    covariance_(kAngle, kAngle) += along * along;
    covariance_(kRate, kRate) += prior_.angular_rate_std * prior_.angular_rate_std;
    s_inv = innovationInverse(pht);
    ++reacquired_;
  }
  gated_in_a_row_ = 0;
  Eigen::Matrix<double, kStateSize, 2> k = pht * s_inv;
  if (!direction_found_) {  // the geometry waits for the direction (a consider filter)
    k.topRows<3>().setZero();
    k.row(kYaw).setZero();
  }
  const Covariance a = Covariance::Identity() - k * h;
  const Covariance joseph = a * covariance_ * a.transpose() + r * k * k.transpose();
  state_ += k * y;
  covariance_ = 0.5 * (joseph + joseph.transpose());
  last_innovation_ = y;
  directionFromMotion(z);
  return true;
}

bool DoorEkf::step(double dt, const Eigen::Vector2d& z) {
  const bool predicted = predict(dt);
  const bool updated = update(z);
  return predicted && updated;
}

}  // namespace aimpc::tasks
