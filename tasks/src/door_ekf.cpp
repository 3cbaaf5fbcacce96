#include "aimpc/tasks/door_ekf.h"

#include <Eigen/LU>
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
  const Settings& s = settings_;
  require(finitePositive(s.measurement_std), "settings.measurement_std must be finite and > 0");
  require(finiteNonNegative(s.hinge_random_walk),
          "settings.hinge_random_walk must be finite and >= 0");
  require(finiteNonNegative(s.radius_random_walk),
          "settings.radius_random_walk must be finite and >= 0");
  require(finiteNonNegative(s.angular_accel_psd),
          "settings.angular_accel_psd must be finite and >= 0");

  n_ = p.opening_direction.normalized();
  const Eigen::Vector2d left(-n_.y(), n_.x());  // R(+90 deg) n
  u0_ = -static_cast<double>(p.hinge_side) * left;

  initial_state_ << p.grasp_position - p.radius * u0_, p.radius, p.angle, p.angular_rate;
  // e = delta_r [-u0; 1] + [delta_c; 0] (see the header).
  Eigen::Matrix<double, 3, 1> g;
  g << -u0_, 1.0;
  initial_covariance_.setZero();
  initial_covariance_.topLeftCorner<3, 3>() = p.radius_std * p.radius_std * g * g.transpose();
  initial_covariance_.topLeftCorner<2, 2>() +=
      p.hinge_std * p.hinge_std * Eigen::Matrix2d::Identity();
  initial_covariance_(kAngle, kAngle) = p.angle_std * p.angle_std;
  initial_covariance_(kRate, kRate) = p.angular_rate_std * p.angular_rate_std;
  reset();
}

void DoorEkf::reset() {
  state_ = initial_state_;
  covariance_ = initial_covariance_;
  last_innovation_.setZero();
  skipped_non_finite_ = 0;
}

Eigen::Vector2d DoorEkf::leafDirection(double theta) const {
  return std::cos(theta) * u0_ + std::sin(theta) * n_;
}

Eigen::Vector2d DoorEkf::handlePosition(double theta) const {
  return hinge() + radius() * leafDirection(theta);
}

Eigen::Vector2d DoorEkf::openingTangent(double theta) const {
  return -std::sin(theta) * u0_ + std::cos(theta) * n_;
}

Eigen::Vector2d DoorEkf::measurementFunction(const State& s) const {
  return s.head<2>() + s[kRadius] * leafDirection(s[kAngle]);
}

DoorEkf::MeasurementJacobian DoorEkf::measurementJacobian(const State& s) const {
  MeasurementJacobian h;
  h.leftCols<2>().setIdentity();
  h.col(kRadius) = leafDirection(s[kAngle]);
  h.col(kAngle) = s[kRadius] * openingTangent(s[kAngle]);
  h.col(kRate).setZero();
  return h;
}

bool DoorEkf::predict(double dt) {
  if (!std::isfinite(dt) || dt < 0.0) return false;
  const Settings& s = settings_;
  state_[kAngle] += state_[kRate] * dt;
  // P <- F P F^T + Q with F = I + dt e_theta e_thetadot^T, written out (no temporaries of F).
  Covariance p = covariance_;
  p.row(kAngle) += dt * covariance_.row(kRate);
  const Eigen::Matrix<double, 5, 1> col_rate = p.col(kRate);
  p.col(kAngle) += dt * col_rate;
  p(kHingeX, kHingeX) += s.hinge_random_walk * dt;
  p(kHingeY, kHingeY) += s.hinge_random_walk * dt;
  p(kRadius, kRadius) += s.radius_random_walk * dt;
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
  const Eigen::Matrix<double, 5, 2> pht = covariance_ * h.transpose();
  const Eigen::Matrix2d innovation_cov = h * pht + r * Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d s_inv = innovation_cov.inverse();
  if (!y.allFinite() || !s_inv.allFinite()) {
    ++skipped_non_finite_;
    return false;
  }
  const Eigen::Matrix<double, 5, 2> k = pht * s_inv;
  const Covariance a = Covariance::Identity() - k * h;
  const Covariance joseph = a * covariance_ * a.transpose() + r * k * k.transpose();
  state_ += k * y;
  covariance_ = 0.5 * (joseph + joseph.transpose());
  last_innovation_ = y;
  return true;
}

bool DoorEkf::step(double dt, const Eigen::Vector2d& z) {
  const bool predicted = predict(dt);
  const bool updated = update(z);
  return predicted && updated;
}

}  // namespace aimpc::tasks
