#include "aimpc/interaction/environment_kalman_filter.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace aimpc::interaction {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("EnvironmentKalmanFilter: " + what);
}

std::string entry(const char* name, int i) {
  std::string s(name);
  s.append("[").append(std::to_string(i)).append("]");
  return s;
}

}  // namespace

void EnvironmentKalmanFilter::projectEstimate() {
  if (estimate_[0] >= 0.0 && estimate_[1] >= 0.0 && estimate_[2] >= 0.0) return;
  // min (p - pi)^T P^-1 (p - pi) s.t. p_i >= 0, i < 3: try every set A of active bounds (p_i = 0
  // for i in A), p_A = pi - P E (E^T P E)^-1 E^T pi with E = columns i in A of I; the feasible
  // p_A of least cost (E^T pi)^T (E^T P E)^-1 (E^T pi) is the solution (the optimum is the
  // minimizer over the face of its own active set, and any feasible candidate costs as much).
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
  using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
  Eigen::Vector4d best = estimate_;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int mask = 1; mask < 8; ++mask) {
    int idx[3];
    int n = 0;
    for (int i = 0; i < 3; ++i)
      if (mask & (1 << i)) idx[n++] = i;
    Small s(n, n);
    SmallVector r(n);
    for (int a = 0; a < n; ++a) {
      r[a] = estimate_[idx[a]];
      for (int b = 0; b < n; ++b)
        s(a, b) = covariance_(idx[a], idx[b]);
    }
    const Eigen::LDLT<Small> ldlt(s);
    if (ldlt.info() != Eigen::Success) continue;
    const SmallVector y = ldlt.solve(r);
    const double cost = r.dot(y);
    if (!std::isfinite(cost) || !(cost < best_cost)) continue;
    Eigen::Vector4d p = estimate_;
    for (int a = 0; a < n; ++a)
      p.noalias() -= covariance_.col(idx[a]) * y[a];
    for (int a = 0; a < n; ++a)
      p[idx[a]] = 0.0;  // exactly on the bound
    if (!p.allFinite() || p[0] < 0.0 || p[1] < 0.0 || p[2] < 0.0) continue;
    best = p;
    best_cost = cost;
  }
  // A = {0, 1, 2} is always feasible (unless P lost definiteness): clip as the last resort.
  if (!std::isfinite(best_cost))
    for (int i = 0; i < 3; ++i)
      best[i] = std::max(best[i], 0.0);
  estimate_ = best;
}

EnvironmentKalmanFilter::EnvironmentKalmanFilter(const Settings& settings)
    : settings_(settings), last_nis_(std::numeric_limits<double>::quiet_NaN()) {
  const Settings& s = settings_;
  for (int i = 0; i < 4; ++i) {
    require(std::isfinite(s.initial_estimate[i]), entry("initial_estimate", i) + " must be finite");
    if (i < 3)
      require(s.initial_estimate[i] >= 0.0,
              entry("initial_estimate", i) + " (m, b, k) must be >= 0");
    require(std::isfinite(s.initial_covariance[i]) && s.initial_covariance[i] > 0.0,
            entry("initial_covariance", i) + " must be finite and > 0");
    require(std::isfinite(s.process_noise[i]) && s.process_noise[i] >= 0.0,
            entry("process_noise", i) + " must be finite and >= 0");
  }
  require(std::isfinite(s.measurement_noise) && s.measurement_noise > 0.0,
          "measurement_noise must be finite and > 0");
  require(!std::isnan(s.gate_threshold) && s.gate_threshold > 0.0,
          "gate_threshold must be > 0 (+infinity disables gating)");
  require(std::isfinite(s.sample_time) && s.sample_time > 0.0,
          "sample_time must be finite and > 0");
  reset();
}

void EnvironmentKalmanFilter::reset() {
  estimate_ = settings_.initial_estimate;
  covariance_ = settings_.initial_covariance.asDiagonal();
  has_previous_ = false;
  x2_previous_ = 0.0;
  last_nis_ = std::numeric_limits<double>::quiet_NaN();
  skipped_non_finite_ = 0;
  rejected_by_gate_ = 0;
}

bool EnvironmentKalmanFilter::update(double x1, double x2, double lambda) {
  // 1. prediction of the random walk: the sample period has passed whatever the sample is worth
  covariance_.diagonal() += settings_.process_noise;

  // 2. non-finite samples
  if (!std::isfinite(x1) || !std::isfinite(x2) || !std::isfinite(lambda)) {
    ++skipped_non_finite_;
    has_previous_ = std::isfinite(x2);
    if (has_previous_) x2_previous_ = x2;
    return false;
  }
  // 3. the first sample only initializes x2[k-1]
  if (!has_previous_) {
    x2_previous_ = x2;
    has_previous_ = true;
    return false;
  }
  const Eigen::RowVector4d h((x2 - x2_previous_) / settings_.sample_time, x2, x1, 1.0);
  x2_previous_ = x2;

  // 4. innovation and gate
  const Eigen::Vector4d ph = covariance_ * h.transpose();
  const double s = h.dot(ph) + settings_.measurement_noise;
  const double innovation = lambda - h.dot(estimate_);
  if (!std::isfinite(s) || !(s > 0.0) || !std::isfinite(innovation) || !ph.allFinite()) {
    ++skipped_non_finite_;
    return false;
  }
  last_nis_ = innovation * innovation / s;
  if (!(last_nis_ <= settings_.gate_threshold)) {
    ++rejected_by_gate_;
    return false;
  }

  // 5. update, Joseph form
  const Eigen::Vector4d gain = ph / s;
  Eigen::Matrix4d a = Eigen::Matrix4d::Identity();
  a.noalias() -= gain * h;
  Eigen::Matrix4d p = a * covariance_ * a.transpose();
  p.noalias() += (settings_.measurement_noise * gain) * gain.transpose();
  const Eigen::Vector4d pi = estimate_ + gain * innovation;
  if (!pi.allFinite() || !p.allFinite()) {
    ++skipped_non_finite_;
    return false;
  }
  covariance_ = 0.5 * (p + p.transpose());
  estimate_ = pi;

  // 6. projection of m, b, k onto >= 0
  projectEstimate();
  return true;
}

}  // namespace aimpc::interaction
