// Online identification of the 1-D environment model for MIAC (paper section III.C, eqs. 9-11;
// DESIGN.md section 7): a linear Kalman filter on the parameters
//   pi = [m, b, k, f_s]   ([kg, N s/m, N/m, N])
// of m xddot + b xdot + k (x - x0) + f_s = lambda (paper eq. 7b), along the manipulation
// direction v (x = v^T p_ee [m]).
//
// Process model (eq. 11), a random walk:   pi_k = pi_{k-1} + n,  n ~ N(0, Q), Q diagonal.
// Measurement (eqs. 9-10):                 z_k = lambda[k] = H_k pi_k + w_k,  w ~ N(0, R),
//   H_k = [(x2[k] - x2[k-1]) / Ts, x2[k], x1[k], 1],  x1 = x - x0 [m],  x2 = xdot [m/s],
// lambda [N] the force the robot applies to the environment along v (the momentum observer and
// the augmented Jacobian give the force ON the robot: negate it; lifting 2 kg gives f_s ~ +19.6 N).
//
// One update() call per sample period Ts:
//   1. prediction  P <- P + Q (pi unchanged), on every call, also when the sample is skipped;
//   2. the sample is skipped (and counted in skippedNonFinite()) when x1, x2 or lambda is not
//      finite. x2[k-1] is kept when x2 was finite; otherwise the next sample only re-initializes
//      x2[k-1] (a difference over two periods would be a wrong acceleration);
//   3. the first sample (and the first after a non-finite x2) only initializes x2[k-1];
//   4. innovation gating: y = z - H pi, S = H P H^T + R; when y^2 / S > gate threshold the update
//      is skipped and counted in rejectedByGate() (default: chi^2, 1 dof, 99.9 % = 10.83);
//   5. update K = P H^T / S, pi <- pi + K y, Joseph form P <- (I - K H) P (I - K H)^T + K R K^T
//      (then symmetrized);
//   6. projection onto m, b, k >= 0 (a negative mass or stiffness would make the MPC model of
//      DESIGN.md section 5 indefinite; f_s is free): when the update leaves one of them negative,
//      the estimate becomes argmin (p - pi)^T P^-1 (p - pi) subject to p_0..2 >= 0 (P the
//      updated covariance; exact, by enumerating the 7 active sets). The bound entries are set
//      to 0 and the correlated entries move with them, along P e_i. With a diagonal P this is the
//      plain clip; with the strong correlations of this regressor a plain clip can make the
//      filter unstable (on the identification test's data it diverges). P is not changed by the
//      projection.
// m is observable only under persistent acceleration; without it P_mm grows by Q_mm per sample
// and m stays where it is (within the projection). The gate trusts P: a filter made overconfident
// by a too small Q or R rejects every sample from then on; watch rejectedByGate().
// Fixed-size storage: construction and updates allocate nothing.
#pragma once

#include <Eigen/Core>
#include <cstddef>

namespace aimpc::interaction {

class EnvironmentKalmanFilter {
 public:
  struct Settings {
    // pi_0 = [m, b, k, f_s]; m, b, k >= 0, all finite.
    Eigen::Vector4d initial_estimate = Eigen::Vector4d::Zero();
    // diag(P_0), variances [kg^2, (N s/m)^2, (N/m)^2, N^2]; finite and > 0.
    Eigen::Vector4d initial_covariance = Eigen::Vector4d(10.0, 100.0, 1e4, 100.0);
    // diag(Q) per sample, same units as P; finite and >= 0.
    Eigen::Vector4d process_noise = Eigen::Vector4d::Constant(1e-8);
    // R, variance of w [N^2]; finite and > 0.
    double measurement_noise = 0.04;
    // Gate on the normalized innovation squared y^2 / S; > 0, +infinity disables gating.
    double gate_threshold = 10.83;
    // Ts [s]; finite and > 0.
    double sample_time = 0.001;
  };

  // Throws std::invalid_argument naming the offending setting.
  explicit EnvironmentKalmanFilter(const Settings& settings);

  // Back to the initial estimate and covariance; clears x2[k-1] and the counters.
  void reset();

  // One sample: x1 = x - x0 [m], x2 = xdot [m/s], lambda [N]. Returns true when the measurement
  // updated the estimate, false when it was skipped (non-finite, gated, or the first sample).
  bool update(double x1, double x2, double lambda);

  const Eigen::Vector4d& estimate() const { return estimate_; }  // [m, b, k, f_s]
  const Eigen::Matrix4d& covariance() const { return covariance_; }
  const Settings& settings() const { return settings_; }
  // Samples skipped because an input (or the innovation variance) was not finite.
  std::size_t skippedNonFinite() const { return skipped_non_finite_; }
  // Samples skipped by the innovation gate.
  std::size_t rejectedByGate() const { return rejected_by_gate_; }
  // Normalized innovation squared y^2 / S of the last gated sample (NaN before the first one).
  double lastNis() const { return last_nis_; }

 private:
  void projectEstimate();

  Settings settings_;
  Eigen::Vector4d estimate_;
  Eigen::Matrix4d covariance_;
  double x2_previous_ = 0.0;
  bool has_previous_ = false;
  double last_nis_;
  std::size_t skipped_non_finite_ = 0;
  std::size_t rejected_by_gate_ = 0;
};

}  // namespace aimpc::interaction
