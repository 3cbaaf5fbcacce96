#include "aimpc/interaction/mrac_law.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aimpc::interaction {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("MracLaw: " + what);
}

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}

}  // namespace

MracLaw::MracLaw(const Settings& settings) : settings_(settings) {
  const Settings& s = settings_;
  require(positive(s.lambda), "lambda (Lambda) must be finite and > 0");
  require(positive(s.k_s), "k_s must be finite and > 0");
  require(positive(s.max_static_force), "max_static_force must be finite and > 0");
  for (int i = 0; i < 4; ++i) {
    std::string idx = "[";
    idx.append(std::to_string(i)).append("]");
    require(positive(s.k_pi_inv[i]), "k_pi_inv" + idx + " must be finite and > 0");
    require(std::isfinite(s.initial_estimate[i]), "initial_estimate" + idx + " must be finite");
    if (i < 3) {
      require(positive(s.max_impedance[i]), "max_impedance" + idx + " must be finite and > 0");
      require(s.initial_estimate[i] >= 0.0 && s.initial_estimate[i] <= s.max_impedance[i],
              "initial_estimate" + idx + " must lie in [0, max_impedance" + idx + "]");
    }
  }
  require(std::abs(s.initial_estimate[3]) <= s.max_static_force,
          "initial_estimate[3] (f_s) must lie in [-max_static_force, max_static_force]");
  k_pi_ = s.k_pi_inv.cwiseInverse();
  reset();
}

void MracLaw::reset() {
  estimate_ = settings_.initial_estimate;
  estimate_used_ = estimate_;
  regressor_.setZero();
  force_ = adaptive_term_ = feedback_term_ = sigma_ = tracking_error_ = 0.0;
}

bool MracLaw::update(double dt, double x_d, double xdot_d, double xddot_d, double x, double xdot,
                     double x0) {
  if (!std::isfinite(dt) || !(dt > 0.0) || !std::isfinite(x_d) || !std::isfinite(xdot_d) ||
      !std::isfinite(xddot_d) || !std::isfinite(x) || !std::isfinite(xdot) || !std::isfinite(x0))
    return false;
  const double lambda = settings_.lambda;
  const double e = x_d - x;           // x~
  const double edot = xdot_d - xdot;  // xdot~
  const double xdot_r = xdot_d + lambda * e;
  const double xddot_r = xddot_d + lambda * edot;
  const double sigma = edot + lambda * e;
  const Eigen::Vector4d y(xddot_r, xdot_r, x - x0, 1.0);
  const double adaptive = y.dot(estimate_);
  const double feedback = settings_.k_s * sigma;
  const double force = adaptive + feedback;

  // forward Euler step of pi^dot = K_pi^-1 Y^T sigma, then the projection
  Eigen::Vector4d next = estimate_ + (dt * sigma) * settings_.k_pi_inv.cwiseProduct(y);
  if (!std::isfinite(force) || !next.allFinite()) return false;
  for (int i = 0; i < 3; ++i)
    next[i] = std::min(std::max(next[i], 0.0), settings_.max_impedance[i]);
  next[3] = std::min(std::max(next[3], -settings_.max_static_force), settings_.max_static_force);

  estimate_used_ = estimate_;
  estimate_ = next;
  regressor_ = y;
  tracking_error_ = e;
  sigma_ = sigma;
  adaptive_term_ = adaptive;
  feedback_term_ = feedback;
  force_ = force;
  return true;
}

bool MracLaw::forceVector(const Eigen::Vector3d& direction, Eigen::Vector3d& f_ee) const {
  if (!direction.allFinite() || !(std::abs(direction.norm() - 1.0) <= 1e-6)) return false;
  f_ee = force_ * direction;
  return true;
}

double MracLaw::lyapunov(const Eigen::Vector4d& pi_true, double m_true) const {
  const Eigen::Vector4d err = estimate_used_ - pi_true;
  return 0.5 * m_true * sigma_ * sigma_ +
         settings_.lambda * settings_.k_s * tracking_error_ * tracking_error_ +
         0.5 * err.dot(k_pi_.cwiseProduct(err));
}

}  // namespace aimpc::interaction
