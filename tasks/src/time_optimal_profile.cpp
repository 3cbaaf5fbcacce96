#include "aimpc/tasks/time_optimal_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace aimpc::tasks {
namespace {

// Relative tolerance of the exact-stop case (see the header).
constexpr double kStopTolerance = 1e-12;

bool validLimits(double v_max, double a_max) {
  return std::isfinite(v_max) && std::isfinite(a_max) && v_max > 0.0 && a_max > 0.0;
}

}  // namespace

std::optional<TimeOptimalProfile> TimeOptimalProfile::plan(double p0, double v0, double p_f,
                                                           double v_max, double a_max) {
  if (!std::isfinite(p0) || !std::isfinite(v0) || !std::isfinite(p_f) || !validLimits(v_max, a_max))
    return std::nullopt;

  TimeOptimalProfile r;
  r.p0_ = p0;
  r.v0_ = v0;
  r.p_f_ = p_f;
  r.v_max_ = v_max;
  r.a_max_ = a_max;
  const double A = a_max, V = v_max;

  // Phase 0: forced braking to the velocity limit.
  double p = p0, v = v0, t0 = 0.0;
  r.segment_[0] = {p, v, 0.0};
  if (std::abs(v) > V) {
    const double s = v > 0.0 ? 1.0 : -1.0;
    t0 = (std::abs(v) - V) / A;
    r.segment_[0].a = -s * A;
    p += v * t0 - 0.5 * s * A * t0 * t0;
    v = s * V;
  }

  // Main direction and the remaining phases, in the frame of motion (w = sigma v, D = sigma d).
  const double d = p_f - p;
  const double d_stop = v * std::abs(v) / (2.0 * A);
  const double tol = kStopTolerance * (std::abs(p) + std::abs(p_f) + std::abs(d_stop));
  double sigma, t1, t2, t3, v_peak;
  if (std::abs(d - d_stop) <= tol) {
    if (v == 0.0) {  // at rest at the target (only possible without phase 0)
      r.segment_[1] = r.segment_[2] = {p, 0.0, 0.0};
      r.phase_end_ = {0.0, 0.0, 0.0};
      r.duration_ = 0.0;
      r.sigma_ = 0;
      r.reverses_ = false;
      r.shape_ = Shape::kAtRest;
      r.initial_acceleration_ = 0.0;
      return r;
    }
    sigma = v > 0.0 ? 1.0 : -1.0;
    v_peak = std::abs(v);
    t1 = t2 = 0.0;
    t3 = v_peak / A;
    r.shape_ = Shape::kBrake;
  } else {
    sigma = d > d_stop ? 1.0 : -1.0;
    const double w = sigma * v;  // in [-V, V]
    const double D = sigma * d;  // > w |w| / (2 A)
    const double vp = std::sqrt(A * D + 0.5 * w * w);
    if (vp > V) {
      v_peak = V;
      t1 = (V - w) / A;
      t2 = (D - (V * V - w * w) / (2.0 * A) - V * V / (2.0 * A)) / V;
      r.shape_ = Shape::kTrapezoidal;
    } else {
      v_peak = vp;
      t1 = (vp - w) / A;
      t2 = 0.0;
      r.shape_ = Shape::kTriangular;
    }
    t3 = v_peak / A;
    if (t1 < 0.0) t1 = 0.0;  // rounding only (w <= V, vp >= w)
    if (t2 < 0.0) t2 = 0.0;
  }
  r.sigma_ = sigma > 0.0 ? 1 : -1;
  r.reverses_ = v0 != 0.0 && sigma * v0 < 0.0;
  if (t1 == 0.0 && t2 == 0.0) r.shape_ = Shape::kBrake;

  r.segment_[1] = {p, v, sigma * A};
  const double p2 = p + v * t1 + 0.5 * sigma * A * t1 * t1;
  r.segment_[2] = {p2, sigma * v_peak, 0.0};
  r.phase_end_ = {t0, t0 + t1, t0 + t1 + t2};
  r.duration_ = t0 + t1 + t2 + t3;
  r.initial_acceleration_ = t0 > 0.0   ? r.segment_[0].a
                            : t1 > 0.0 ? sigma * A
                            : t2 > 0.0 ? 0.0
                                       : -sigma * A;
  return r;
}

void TimeOptimalProfile::sample(double t, double& p, double& v, double& a) const {
  if (std::isnan(t)) {
    p = v = a = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  if (t <= 0.0) {
    p = p0_;
    v = v0_;
    a = initial_acceleration_;
    return;
  }
  if (t >= duration_) {
    p = p_f_;
    v = a = 0.0;
    return;
  }
  double start = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (t < phase_end_[i]) {
      const Segment& s = segment_[i];
      const double tau = t - start;
      p = s.p + s.v * tau + 0.5 * s.a * tau * tau;
      v = s.v + s.a * tau;
      a = s.a;
      return;
    }
    start = phase_end_[i];
  }
  // Phase 3, backward from the end: lands exactly on (p_f, 0).
  const double tau = duration_ - t;
  const double sigma = static_cast<double>(sigma_);
  p = p_f_ - 0.5 * sigma * a_max_ * tau * tau;
  v = sigma * a_max_ * tau;
  a = -sigma * a_max_;
}

ProfileReplanner::ProfileReplanner(double v_max, double a_max) : v_max_(v_max), a_max_(a_max) {
  if (!validLimits(v_max, a_max))
    throw std::invalid_argument("ProfileReplanner: v_max and a_max must be finite and > 0");
}

bool ProfileReplanner::replan(double p, double v, double target, double v_max, double a_max) {
  const std::optional<TimeOptimalProfile> next =
      TimeOptimalProfile::plan(p, v, target, v_max, a_max);
  if (!next) return false;
  profile_ = next;
  p_ = p;
  v_ = v;
  target_ = target;
  v_max_ = v_max;
  a_max_ = a_max;
  double p_now, v_now;
  profile_->sample(0.0, p_now, v_now, a_);
  return true;
}

bool ProfileReplanner::reset(double p, double v, double target) {
  return replan(p, v, target, v_max_, a_max_);
}

bool ProfileReplanner::setTarget(double target) {
  if (!profile_) return false;
  return replan(p_, v_, target, v_max_, a_max_);
}

bool ProfileReplanner::setLimits(double v_max, double a_max) {
  if (!validLimits(v_max, a_max)) return false;
  if (!profile_) {
    v_max_ = v_max;
    a_max_ = a_max;
    return true;
  }
  return replan(p_, v_, target_, v_max, a_max);
}

bool ProfileReplanner::step(double dt) {
  if (!profile_ || !std::isfinite(dt) || dt < 0.0) return false;
  double p, v, a;
  profile_->sample(dt, p, v, a);
  return replan(p, v, target_, v_max_, a_max_);
}

bool ProfileReplanner::stepToward(double dt, double p_meas, double v_meas, double tau) {
  if (!profile_ || !std::isfinite(dt) || dt < 0.0 || !std::isfinite(p_meas) ||
      !std::isfinite(v_meas) || !std::isfinite(tau) || tau <= 0.0)
    return false;
  double p, v, a;
  profile_->sample(dt, p, v, a);
  const double gain = std::min(1.0, dt / tau);
  // back only, against the direction of the remaining motion (none at the target)
  const double sigma = target_ > p ? 1.0 : (target_ < p ? -1.0 : 0.0);
  const auto back = [&](double d, double bound) {
    return sigma * std::clamp(sigma * d, -bound, 0.0);
  };
  p += back(gain * (p_meas - p), v_max_ * dt);
  v += back(gain * (v_meas - v), a_max_ * dt);
  return replan(p, v, target_, v_max_, a_max_);
}

double ProfileReplanner::remainingTime() const {
  return profile_ ? profile_->duration() : 0.0;
}

}  // namespace aimpc::tasks
