// Model reference adaptive control of the 1-D environment (paper section III.D; equation
// numbers as the paper compiles, 12-17, which DESIGN.md section 7 summarizes as 12-15).
// Along the manipulation direction v (x = v^T p_ee [m]), the environment is
// m xddot + b xdot + k (x - x0) + f_s = lambda = Y pi, pi = [m, b, k, f_s]  (eq. 12), and
//   x~ = x_d - x,  xdot~ = xdot_d - xdot,  xdot_r = xdot_d + Lambda x~,
//   xddot_r = xddot_d + Lambda xdot~,  sigma = xdot~ + Lambda x~                (eq. 14),
//   Y = [xddot_r, xdot_r, x - x0, 1],
//   lambda = Y pi^ + k_s sigma   (eq. 13: adaptive term Y pi^ + PD feedback term k_s sigma) [N],
//   pi^dot = K_pi^-1 Y^T sigma   (eq. 16), integrated by forward Euler over the control period,
//   f_ee = lambda v              (eq. 17, world frame [N]: the force the MPC tracks),
//   V = 1/2 m sigma^2 + Lambda k_s x~^2 + 1/2 pi~^T K_pi pi~,  pi~ = pi^ - pi      (eq. 15).
// In continuous time, with the plant above,
//   Vdot = -[sigma, x~] [[b + k_s, -Lambda k_s], [-Lambda k_s, 2 Lambda^2 k_s]] [sigma, x~]^T,
// negative definite in (sigma, x~) for b >= 0.
// Parameter projection after each Euler step: m^, b^, k^ in [0, max_impedance[i]] and
// f_s^ in [-max_static_force, max_static_force]. Clipping each entry is the projection in the
// K_pi metric (K_pi diagonal), so it never increases pi~^T K_pi pi~ when pi lies in the box.
// Units: m [kg], b [N s/m], k [N/m], f_s [N], Lambda [1/s], k_s [N s/m]; Y = [m/s^2, m/s, m, 1];
// entry i of K_pi^-1 is an adaptation rate: pi^_i moves by K_pi^-1_ii Y_i sigma per second.
// The law needs no force measurement. Fixed-size storage: nothing is allocated after
// construction.
#pragma once

#include <Eigen/Core>

namespace aimpc::interaction {

class MracLaw {
 public:
  struct Settings {
    double lambda = 3.0;  // Lambda [1/s], finite and > 0
    double k_s = 100.0;   // k_s [N s/m], finite and > 0
    // diag(K_pi^-1) for [m, b, k, f_s], finite and > 0
    Eigen::Vector4d k_pi_inv = Eigen::Vector4d(30.0, 1000.0, 300.0, 300.0);
    // pi^(0) = [m, b, k, f_s], finite and inside the bounds below
    Eigen::Vector4d initial_estimate = Eigen::Vector4d::Zero();
    // upper bounds on m^, b^, k^ (lower bound 0), finite and > 0
    Eigen::Vector3d max_impedance = Eigen::Vector3d::Constant(1e6);
    // |f_s^| <= max_static_force [N], finite and > 0
    double max_static_force = 1e6;
  };

  // Throws std::invalid_argument naming the offending setting.
  explicit MracLaw(const Settings& settings);

  // Back to the initial estimate, zero outputs.
  void reset();

  // One control tick at the sample (x_d [m], xdot_d [m/s], xddot_d [m/s^2]; x [m], xdot [m/s];
  // x0 [m], the spring equilibrium): computes lambda, its two terms and V's ingredients with the
  // current pi^, then integrates the adaptation over dt [s] (the control period, the time until
  // the next tick) and projects. Returns false, changing nothing, on dt <= 0 or any non-finite
  // input (or a non-finite result).
  bool update(double dt, double x_d, double xdot_d, double xddot_d, double x, double xdot,
              double x0);

  // pi^ after the last update's adaptation step: the estimate the next tick uses.
  const Eigen::Vector4d& estimate() const { return estimate_; }
  // lambda = Y pi^ + k_s sigma of the last successful update [N].
  double force() const { return force_; }
  // f_ee = lambda v [N] for the unit direction v (world frame). Returns false (f_ee untouched)
  // when v is not finite or |v| differs from 1 by more than 1e-6.
  bool forceVector(const Eigen::Vector3d& direction, Eigen::Vector3d& f_ee) const;
  double adaptiveTerm() const { return adaptive_term_; }    // Y pi^ [N]
  double feedbackTerm() const { return feedback_term_; }    // k_s sigma [N]
  double sigma() const { return sigma_; }                   // [m/s]
  double trackingError() const { return tracking_error_; }  // x~ [m]
  // Regressor Y of the last update.
  const Eigen::Vector4d& regressor() const { return regressor_; }
  // eq. 15 at the last update's sample: its sigma and x~, and the pi^ that produced its force,
  // against the true parameters pi_true = [m, b, k, f_s] and mass m_true [kg] (for analysis and
  // tests; the law itself never needs them).
  double lyapunov(const Eigen::Vector4d& pi_true, double m_true) const;
  const Settings& settings() const { return settings_; }

 private:
  Settings settings_;
  Eigen::Vector4d k_pi_;  // diag(K_pi) = 1 / diag(K_pi^-1)
  Eigen::Vector4d estimate_, estimate_used_, regressor_;
  double force_ = 0.0, adaptive_term_ = 0.0, feedback_term_ = 0.0;
  double sigma_ = 0.0, tracking_error_ = 0.0;
};

}  // namespace aimpc::interaction
