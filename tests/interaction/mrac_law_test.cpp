// MRAC law (paper eqs. 12-17): closed-loop tracking of an unknown mass-damper with friction
// driven only by the law's force, the Lyapunov function (eq. 15) non-increasing along the
// sampled closed loop, parameter projection, force split and direction, rejection of bad input
// and settings, no allocation per tick.
#include "aimpc/interaction/mrac_law.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "allocation_counter.h"

namespace aimpc::interaction {
namespace {

using Settings = MracLaw::Settings;

// Plant m xddot + b xdot + k (x - x0) + f_s = lambda (lambda held over each control period).
struct Plant {
  Eigen::Vector4d pi;  // m, b, k, f_s
  double x0 = 0.0;
  double x = 0.0, v = 0.0;
  double accel(double xx, double vv, double lambda) const {
    return (lambda - pi[1] * vv - pi[2] * (xx - x0) - pi[3]) / pi[0];
  }
  // RK4 over `duration` in steps of h.
  void advance(double lambda, double duration, double h) {
    const int n = static_cast<int>(std::lround(duration / h));
    for (int i = 0; i < n; ++i) {
      const double k1x = v, k1v = accel(x, v, lambda);
      const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, k2x, lambda);
      const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, k3x, lambda);
      const double k4x = v + h * k3v, k4v = accel(x + h * k3x, k4x, lambda);
      x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
  }
};

struct Reference {
  double x, xdot, xddot;
};

Reference sine(double t) {
  return {0.2 * std::sin(t), 0.2 * std::cos(t), -0.2 * std::sin(t)};
}

// Smooth rest-to-rest ramp of 0.3 m in 2 s (quintic), held, then back: like the bounded
// time-optimal profiles of the tasks but twice differentiable.
Reference ramp(double t) {
  const double period = 8.0, travel = 0.3, tr = 2.0;
  const double tau = std::fmod(t, period);
  const double sign = tau < 0.5 * period ? 1.0 : -1.0;
  const double start = tau < 0.5 * period ? 0.0 : travel;
  const double s = std::clamp((tau < 0.5 * period ? tau : tau - 0.5 * period) / tr, 0.0, 1.0);
  const double p = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
  const double dp = 30.0 * s * s * (1.0 - s) * (1.0 - s) / tr;
  const double ddp = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (tr * tr);
  return {start + sign * travel * p, sign * travel * dp, sign * travel * ddp};
}

const Eigen::Vector4d kTruth(3.0, 8.0, 0.0, 2.0);  // m, b, k, f_s
constexpr double kDt = 0.001;                      // control period [s]
constexpr double kSimStep = 1e-4;                  // plant RK4 step [s]

struct RunResult {
  double max_error_late = 0.0;  // max |x~| over the last 2 s [m]
  double max_error = 0.0;       // max |x~| over the run [m]
  int v_violations = 0;         // steps where V grew by more than the tolerance
  double max_v_increase = 0.0;  // max (V_{k+1} - V_k) / V_k
  double v_first = 0.0, v_last = 0.0;
  Eigen::Vector4d estimate = Eigen::Vector4d::Zero();
  Eigen::Vector4d estimate_min = Eigen::Vector4d::Constant(INFINITY);
  Eigen::Vector4d estimate_max = Eigen::Vector4d::Constant(-INFINITY);
};

// Closed loop: the law at 1 ms (force held over the period), the plant by RK4 at 0.1 ms, the
// plant starting at rest at x = 0 and the law at its initial estimate. V (eq. 15, true m and pi)
// is evaluated at every control sample and must satisfy V_{k+1} <= V_k + tol_k with
//   tol_k = 1e-6 V_k + dt (|sigma_{k+1} - sigma_k| |Y_k pi~_k| + max|sigma| |lambda_{k+1} -
//   lambda_k|):
// the local O(dt^2) errors of the two discretizations against the continuous Vdot <= 0: the
// forward-Euler adaptation uses sigma_k for the whole period (the continuous cancellation of
// sigma Y pi~ is off by the change of sigma), and the force is held instead of following the
// continuous law. A wrong sign, a missing term or an unprojected estimate costs O(dt) per step.
RunResult run(const Settings& settings, const std::function<Reference(double)>& ref,
              double duration, const Eigen::Vector4d& truth = kTruth, double x0 = 0.0) {
  MracLaw law(settings);
  Plant plant{truth, x0};
  RunResult out;
  double v_prev = -1.0, sigma_prev = 0.0, force_prev = 0.0, force_error_prev = 0.0;
  const int n = static_cast<int>(std::lround(duration / kDt));
  for (int i = 0; i <= n; ++i) {
    const double t = i * kDt;
    const Reference r = ref(t);
    EXPECT_TRUE(law.update(kDt, r.x, r.xdot, r.xddot, plant.x, plant.v, plant.x0));
    EXPECT_EQ(law.trackingError(), r.x - plant.x);
    const double v = law.lyapunov(truth, truth[0]);
    if (i == 0) out.v_first = v;
    if (i > 0) {
      const double tolerance =
          1e-6 * v_prev + kDt * (std::abs(law.sigma() - sigma_prev) * std::abs(force_error_prev) +
                                 std::max(std::abs(law.sigma()), std::abs(sigma_prev)) *
                                     std::abs(law.force() - force_prev));
      if (v - v_prev > tolerance) ++out.v_violations;
      out.max_v_increase = std::max(out.max_v_increase, (v - v_prev) / v_prev);
    }
    v_prev = v;
    sigma_prev = law.sigma();
    force_prev = law.force();
    force_error_prev = law.adaptiveTerm() - law.regressor().dot(truth);  // Y pi~
    out.max_error = std::max(out.max_error, std::abs(law.trackingError()));
    if (t >= duration - 2.0)
      out.max_error_late = std::max(out.max_error_late, std::abs(law.trackingError()));
    out.estimate_min = out.estimate_min.cwiseMin(law.estimate());
    out.estimate_max = out.estimate_max.cwiseMax(law.estimate());
    plant.advance(law.force(), kDt, kSimStep);
  }
  out.v_last = v_prev;
  out.estimate = law.estimate();
  return out;
}

// One set of gains for both references (the paper's claim for its tasks). The adaptation rate
// of m is well above DESIGN.md's starting points so that the 20 s runs converge.
Settings testSettings() {
  Settings s;
  s.lambda = 3.0;
  s.k_s = 100.0;
  s.k_pi_inv = Eigen::Vector4d(2000.0, 2000.0, 300.0, 300.0);
  s.initial_estimate.setZero();
  return s;
}

void expectWithinDefaultBounds(const RunResult& r, const Settings& s) {
  EXPECT_GE(r.estimate_min.head<3>().minCoeff(), 0.0);
  for (int j = 0; j < 3; ++j)
    EXPECT_LE(r.estimate_max[j], s.max_impedance[j]);
  EXPECT_LE(r.estimate_max[3], s.max_static_force);
  EXPECT_GE(r.estimate_min[3], -s.max_static_force);
}

TEST(MracLaw, TracksSineWithUnknownMassDamperAndVDecreases) {
  const Settings s = testSettings();
  const RunResult r = run(s, sine, 20.0);
  EXPECT_LT(r.max_error_late, 1e-3);
  EXPECT_LT(r.max_error_late, 0.1 * r.max_error);  // it converges, not just stays small
  EXPECT_EQ(r.v_violations, 0) << "max relative increase " << r.max_v_increase;
  EXPECT_LT(r.v_last, 0.05 * r.v_first);
  // x_d = 0.2 sin t makes xddot_r and x - x0 collinear: k^ would go negative, the projection
  // holds it at its bound 0 for a while
  EXPECT_EQ(r.estimate_min[2], 0.0);
  expectWithinDefaultBounds(r, s);
}

TEST(MracLaw, TracksSmoothRampAndVDecreases) {
  const Settings s = testSettings();
  const RunResult r = run(s, ramp, 30.0);
  EXPECT_LT(r.max_error_late, 1e-4);
  EXPECT_EQ(r.v_violations, 0) << "max relative increase " << r.max_v_increase;
  EXPECT_LT(r.v_last, 1e-3 * r.v_first);
  // rest-to-rest moves excite every parameter: pi^ -> pi (k = 0 up to the projection)
  EXPECT_NEAR(r.estimate[0], kTruth[0], 0.1 * kTruth[0]);
  EXPECT_NEAR(r.estimate[1], kTruth[1], 0.1 * kTruth[1]);
  EXPECT_NEAR(r.estimate[3], kTruth[3], 0.1 * kTruth[3]);
  expectWithinDefaultBounds(r, s);
}

// A spring with a non-zero equilibrium (a door closer): k and x0 enter through Y = [.., x - x0, 1]
// and V stays monotone. (k and f_s are nearly collinear on a short stroke far from x0, so pi^
// converges slowly here; the point is the Lyapunov property and a bounded error.)
TEST(MracLaw, VDecreasesAgainstASpringWithOffsetEquilibrium) {
  const Settings s = testSettings();
  const Eigen::Vector4d truth(3.0, 8.0, 20.0, 2.0);
  const RunResult r = run(s, ramp, 30.0, truth, -0.1);
  EXPECT_EQ(r.v_violations, 0) << "max relative increase " << r.max_v_increase;
  EXPECT_LT(r.v_last, 0.7 * r.v_first);
  EXPECT_LT(r.max_error_late, 0.01);
  expectWithinDefaultBounds(r, s);
}

// The discretization is first order: halving the control period (law at 0.5 ms) keeps V
// monotone and reduces the late tracking error.
TEST(MracLaw, FinerControlPeriodKeepsVMonotone) {
  const Settings s = testSettings();
  MracLaw law(s);
  Plant plant{kTruth};
  const double dt = 0.0005;
  double v_prev = -1.0;
  int violations = 0;
  for (int i = 0; i <= 20000; ++i) {
    const Reference r = sine(i * dt);
    ASSERT_TRUE(law.update(dt, r.x, r.xdot, r.xddot, plant.x, plant.v, plant.x0));
    const double v = law.lyapunov(kTruth, kTruth[0]);
    if (i > 0 && v - v_prev > 1e-6 * v_prev) ++violations;
    v_prev = v;
    plant.advance(law.force(), dt, kSimStep);
  }
  EXPECT_EQ(violations, 0);
  EXPECT_LT(std::abs(law.trackingError()), 1e-3);
}

// Bounds below the true values: the estimates saturate at them and never leave the box.
TEST(MracLaw, ProjectionKeepsTheBounds) {
  Settings s = testSettings();
  s.max_impedance = Eigen::Vector3d(1.0, 4.0, 0.5);
  s.max_static_force = 1.0;
  const RunResult r = run(s, ramp, 10.0);
  EXPECT_GE(r.estimate_min.head<3>().minCoeff(), 0.0);
  EXPECT_EQ(r.estimate_max[0], 1.0);  // reached and held at the bound
  EXPECT_EQ(r.estimate_max[1], 4.0);
  EXPECT_LE(r.estimate_max[2], 0.5);
  EXPECT_EQ(r.estimate_max[3], 1.0);
  EXPECT_GE(r.estimate_min[3], -1.0);
  // the feedback term still keeps the error bounded
  EXPECT_LT(r.max_error, 0.05);
}

// A negative static force (pulling): f_s^ follows it below 0, within -max_static_force.
TEST(MracLaw, StaticForceIsFreeInSignWithinItsBound) {
  Settings s = testSettings();
  s.max_static_force = 1.5;
  MracLaw law(s);
  Plant plant{Eigen::Vector4d(3.0, 8.0, 0.0, -2.0)};
  double fs_min = 0.0;
  for (int i = 0; i <= 10000; ++i) {
    const Reference r = ramp(i * kDt);
    ASSERT_TRUE(law.update(kDt, r.x, r.xdot, r.xddot, plant.x, plant.v, plant.x0));
    fs_min = std::min(fs_min, law.estimate()[3]);
    ASSERT_GE(law.estimate()[3], -1.5);
    plant.advance(law.force(), kDt, kSimStep);
  }
  EXPECT_EQ(fs_min, -1.5);
}

// One tick by hand: eqs. 12-14 and the Euler step of eq. 16.
TEST(MracLaw, SingleTickClosedForm) {
  Settings s;
  s.lambda = 2.0;
  s.k_s = 50.0;
  s.k_pi_inv = Eigen::Vector4d(10.0, 20.0, 30.0, 40.0);
  s.initial_estimate = Eigen::Vector4d(1.0, 2.0, 3.0, 4.0);
  MracLaw law(s);
  const double dt = 0.01, x_d = 0.5, xdot_d = 0.3, xddot_d = -0.2, x = 0.45, xdot = 0.1, x0 = 0.2;
  ASSERT_TRUE(law.update(dt, x_d, xdot_d, xddot_d, x, xdot, x0));
  const double e = 0.05, edot = 0.2;
  const double xdot_r = 0.3 + 2.0 * e, xddot_r = -0.2 + 2.0 * edot, sigma = edot + 2.0 * e;
  const Eigen::Vector4d y(xddot_r, xdot_r, x - x0, 1.0);
  const double adaptive = y.dot(s.initial_estimate), feedback = 50.0 * sigma;
  EXPECT_NEAR(law.sigma(), sigma, 1e-15);
  EXPECT_NEAR(law.trackingError(), e, 1e-15);
  EXPECT_LT((law.regressor() - y).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(law.adaptiveTerm(), adaptive, 1e-12);
  EXPECT_NEAR(law.feedbackTerm(), feedback, 1e-12);
  EXPECT_NEAR(law.force(), adaptive + feedback, 1e-12);
  EXPECT_EQ(law.force(), law.adaptiveTerm() + law.feedbackTerm());
  const Eigen::Vector4d next =
      s.initial_estimate + dt * sigma * s.k_pi_inv.cwiseProduct(y);  // all inside the bounds
  EXPECT_LT((law.estimate() - next).cwiseAbs().maxCoeff(), 1e-14);
  // eq. 15 with the estimate that produced this tick's force
  const Eigen::Vector4d pi(1.5, 2.5, 2.0, 3.0);
  const Eigen::Vector4d err = s.initial_estimate - pi;
  const double v = 0.5 * 1.5 * sigma * sigma + 2.0 * 50.0 * e * e +
                   0.5 * err.dot(s.k_pi_inv.cwiseInverse().cwiseProduct(err));
  EXPECT_NEAR(law.lyapunov(pi, 1.5), v, 1e-12);
  // f_ee = lambda v
  const Eigen::Vector3d dir = Eigen::Vector3d(1.0, 2.0, -2.0) / 3.0;
  Eigen::Vector3d f;
  ASSERT_TRUE(law.forceVector(dir, f));
  EXPECT_LT((f - law.force() * dir).cwiseAbs().maxCoeff(), 1e-14);
  const Eigen::Vector3d sentinel(9.0, 9.0, 9.0);
  f = sentinel;
  EXPECT_FALSE(law.forceVector(2.0 * dir, f));
  EXPECT_FALSE(law.forceVector(Eigen::Vector3d(NAN, 0.0, 1.0), f));
  EXPECT_EQ(f, sentinel);
}

TEST(MracLaw, RejectsNonFiniteInputAndKeepsItsState) {
  MracLaw law(testSettings());
  ASSERT_TRUE(law.update(kDt, 0.1, 0.2, 0.0, 0.0, 0.0, 0.0));
  const Eigen::Vector4d est = law.estimate();
  const double force = law.force(), sigma = law.sigma();
  const double bad_values[] = {std::nan(""), INFINITY, -INFINITY};
  for (double bad : bad_values) {
    for (int arg = 0; arg < 7; ++arg) {
      double a[7] = {kDt, 0.1, 0.2, 0.0, 0.01, 0.0, 0.0};
      a[arg] = bad;
      EXPECT_FALSE(law.update(a[0], a[1], a[2], a[3], a[4], a[5], a[6])) << "argument " << arg;
    }
  }
  EXPECT_FALSE(law.update(0.0, 0.1, 0.2, 0.0, 0.01, 0.0, 0.0));
  EXPECT_FALSE(law.update(-kDt, 0.1, 0.2, 0.0, 0.01, 0.0, 0.0));
  EXPECT_FALSE(law.update(kDt, 1e308, 0.2, 0.0, -1e308, 0.0, 0.0));  // overflows to inf
  EXPECT_EQ(law.estimate(), est);
  EXPECT_EQ(law.force(), force);
  EXPECT_EQ(law.sigma(), sigma);
  law.reset();
  EXPECT_EQ(law.estimate(), testSettings().initial_estimate);
  EXPECT_EQ(law.force(), 0.0);
}

TEST(MracLaw, RejectsBadSettings) {
  auto message = [](const Settings& s) -> std::string {
    try {
      MracLaw law(s);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  const Settings ok = testSettings();
  EXPECT_EQ(message(ok), "");
  EXPECT_EQ(message(Settings{}), "");
  Settings s = ok;
  s.lambda = 0.0;
  EXPECT_NE(message(s).find("lambda"), std::string::npos);
  s = ok;
  s.k_s = -1.0;
  EXPECT_NE(message(s).find("k_s"), std::string::npos);
  s = ok;
  s.k_pi_inv[2] = 0.0;
  EXPECT_NE(message(s).find("k_pi_inv[2]"), std::string::npos);
  s = ok;
  s.initial_estimate[0] = -0.1;
  EXPECT_NE(message(s).find("initial_estimate[0]"), std::string::npos);
  s = ok;
  s.max_impedance[1] = 1.0;
  s.initial_estimate[1] = 2.0;
  EXPECT_NE(message(s).find("initial_estimate[1]"), std::string::npos);
  s = ok;
  s.max_static_force = 1.0;
  s.initial_estimate[3] = -2.0;
  EXPECT_NE(message(s).find("initial_estimate[3]"), std::string::npos);
  s = ok;
  s.max_impedance[0] = INFINITY;
  EXPECT_NE(message(s).find("max_impedance[0]"), std::string::npos);
  s = ok;
  s.max_static_force = std::nan("");
  EXPECT_NE(message(s).find("max_static_force"), std::string::npos);
}

TEST(MracLaw, UpdateDoesNotAllocate) {
  MracLaw law(testSettings());
  Eigen::Vector3d f;
  testing::AllocationScope scope;
  for (int i = 0; i < 1000; ++i) {
    const Reference r = sine(i * kDt);
    ASSERT_TRUE(law.update(kDt, r.x, r.xdot, r.xddot, 0.0, 0.0, 0.0));
    ASSERT_TRUE(law.forceVector(Eigen::Vector3d::UnitX(), f));
  }
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace aimpc::interaction
