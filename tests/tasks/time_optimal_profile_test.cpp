// Time-optimal 1-D profile (Ramos et al. 2013): on thousands of seeded random problems (|v0| above
// the limit, v0 away from the target, overshoots, exact stops, zero distance) the sampled profile
// respects |v| <= v_max (after the forced braking) and |a| <= a_max, is C1 in p (finite
// differences of sample()), ends at p_f at rest, and its duration equals an independent optimum:
// the least T for which p_f lies in the interval of positions reachable at T at rest, computed by
// bisection on T from the exact integrals of the upper and lower velocity envelopes (no case
// analysis). Re-planning every 5 ms from the previous reference reproduces the single plan; a
// changed target keeps p and v continuous; invalid input is rejected; nothing allocates.
#include "aimpc/tasks/time_optimal_profile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "allocation_counter.h"

namespace aimpc::tasks {
namespace {

constexpr double kTol = 1e-9;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

struct Problem {
  double p0, v0, pf, v_max, a_max;
};

// ---------------------------------------------------------------------------------------------
// Independent reference optimum.
// The admissible velocity bound is B(t) = max(v_max, |v0| - a_max t) (the start may exceed v_max;
// the fastest return inside the bound is braking at a_max). For a horizon T >= |v0| / a_max, the
// velocity profiles with v(0) = v0, v(T) = 0, |v| <= B, |vdot| <= a_max form a convex set whose
// pointwise largest and smallest members are
//   u(t) = min(B(t), v0 + a t, a (T - t)),   l(t) = max(-B(t), v0 - a t, -a (T - t)),
// so the positions reachable at T at rest are [p0 + int l, p0 + int u]; the interval grows with T
// and the optimum is the least T whose interval contains p_f (found by bisection). u and l are
// piecewise linear with kinks only where two of their lines cross: integrated exactly by the
// trapezoid rule between all pairwise crossings.
double envelope(const Problem& q, double T, double t, bool upper) {
  const double a = q.a_max;
  const double b = std::max(q.v_max, std::abs(q.v0) - a * t);
  if (upper) return std::min({b, q.v0 + a * t, a * (T - t)});
  return std::max({-b, q.v0 - a * t, -a * (T - t)});
}

double integrateEnvelope(const Problem& q, double T, bool upper) {
  const double a = q.a_max, V = q.v_max, w = std::abs(q.v0);
  // Lines c0 + c1 t that make up u and l.
  const std::array<std::array<double, 2>, 8> lines = {
      {{V, 0.0}, {-V, 0.0}, {w, -a}, {-w, a}, {q.v0, a}, {q.v0, -a}, {a * T, -a}, {-a * T, a}}};
  std::vector<double> knots = {0.0, T};
  for (std::size_t i = 0; i < lines.size(); ++i)
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      const double dc1 = lines[i][1] - lines[j][1];
      if (dc1 == 0.0) continue;
      const double t = (lines[j][0] - lines[i][0]) / dc1;
      if (t > 0.0 && t < T) knots.push_back(t);
    }
  std::sort(knots.begin(), knots.end());
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    const double t0 = knots[k], t1 = knots[k + 1];
    sum += 0.5 * (t1 - t0) * (envelope(q, T, t0, upper) + envelope(q, T, t1, upper));
  }
  return sum;
}

// p_f counts as reached within the terminal tolerance delta >= 0. The implementation documents an
// exact-stop tolerance of 1e-12 (|p0| + |p_f| + v0^2 / 2a): its duration must lie between the
// optimum with that tolerance and the exact optimum (delta = 0). The band matters only for the
// ill-conditioned problems: with p_f the rounded stopping point p0 + v0 |v0| / 2a, a rounding of
// 1e-16 beyond it costs an overshoot and return of ~2 sqrt(1e-16 / a), up to 1e-7 s; elsewhere
// the two bounds agree to ~1e-12.
bool reachable(const Problem& q, double T, double delta) {
  const double d = q.pf - q.p0;
  return integrateEnvelope(q, T, false) - delta <= d && d <= integrateEnvelope(q, T, true) + delta;
}

double terminalTolerance(const Problem& q) {
  return 1e-12 * (std::abs(q.p0) + std::abs(q.pf) + q.v0 * q.v0 / (2.0 * q.a_max));
}

double referenceMinimumTime(const Problem& q, double delta = 0.0) {
  double lo = std::abs(q.v0) / q.a_max;
  if (reachable(q, lo, delta)) return lo;
  double hi = std::max(2.0 * lo, 1e-3);
  while (!reachable(q, hi, delta))
    hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (reachable(q, mid, delta) ? hi : lo) = mid;
  }
  return hi;
}

// ---------------------------------------------------------------------------------------------

std::vector<Problem> randomProblems(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto logUniform = [&](double lo, double hi) {
    return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * unit(rng));
  };
  std::vector<Problem> out;
  for (int i = 0; i < count; ++i) {
    Problem q;
    q.v_max = logUniform(0.05, 5.0);
    q.a_max = logUniform(0.1, 20.0);
    q.p0 = -3.0 + 6.0 * unit(rng);
    q.pf = -3.0 + 6.0 * unit(rng);
    const double sign = unit(rng) < 0.5 ? -1.0 : 1.0;
    switch (i % 8) {
      case 0:
        q.v0 = 0.0;
        break;
      case 1:
        q.v0 = q.v_max * (2.0 * unit(rng) - 1.0);
        break;
      case 2:
        q.v0 = sign * q.v_max * (1.0 + 2.0 * unit(rng));
        break;  // above the limit
      case 3:
        q.v0 = sign * q.v_max;
        break;  // exactly at the limit
      case 4:   // away from the target
        q.v0 = (q.pf > q.p0 ? -1.0 : 1.0) * q.v_max * 1.5 * unit(rng);
        break;
      case 5:  // toward the target, overshooting
        q.v0 = (q.pf > q.p0 ? 1.0 : -1.0) * q.v_max * unit(rng);
        q.pf = q.p0 + 0.5 * q.v0 * std::abs(q.v0) / (2.0 * q.a_max);
        break;
      case 6:  // exact stop: the target is the stopping point
        q.v0 = q.v_max * (2.0 * unit(rng) - 1.0);
        q.pf = q.p0 + q.v0 * std::abs(q.v0) / (2.0 * q.a_max);
        break;
      default:  // zero distance with a velocity, or (rarely) at rest
        q.v0 = i % 16 == 7 ? q.v_max * (2.0 * unit(rng) - 1.0) : 0.0;
        q.pf = q.p0;
        break;
    }
    out.push_back(q);
  }
  return out;
}

TimeOptimalProfile planOrDie(const Problem& q) {
  const std::optional<TimeOptimalProfile> p =
      TimeOptimalProfile::plan(q.p0, q.v0, q.pf, q.v_max, q.a_max);
  if (!p) throw std::runtime_error("plan rejected a valid problem");
  return *p;
}

TEST(TimeOptimalProfile, HandComputedCases) {
  struct Case {
    Problem q;
    double duration;
  };
  const Case cases[] = {
      {{0.0, 0.0, 1.0, 1.0, 1.0}, 2.0},                          // triangular, peak exactly v_max
      {{0.0, 0.0, 2.0, 1.0, 1.0}, 3.0},                          // trapezoidal, 1 s cruise
      {{0.0, 0.0, -0.25, 1.0, 1.0}, 1.0},                        // triangular, peak 0.5
      {{0.0, 2.0, 10.0, 1.0, 1.0}, 10.0},                        // brake 1 s to v_max, cruise 8 s
      {{0.0, 1.0, 0.0, 1.0, 1.0}, 1.0 + 2.0 * std::sqrt(0.5)},   // overshoot, come back
      {{0.0, -1.0, 1.0, 2.0, 1.0}, 1.0 + 2.0 * std::sqrt(1.5)},  // away, then triangular
      {{0.0, -1.0, 1.0, 1.0, 1.0}, 3.5},  // away, then trapezoidal (0.5 s cruise)
      {{0.0, 1.0, 0.5, 1.0, 1.0}, 1.0},   // exact stop
      {{3.0, 0.0, 3.0, 1.0, 1.0}, 0.0},   // at rest at the target
  };
  for (const Case& c : cases) {
    const TimeOptimalProfile p = planOrDie(c.q);
    EXPECT_NEAR(p.duration(), c.duration, 1e-12) << c.q.p0 << " " << c.q.v0 << " " << c.q.pf;
  }
  EXPECT_EQ(planOrDie({0, 0, 1, 1, 1}).shape(), TimeOptimalProfile::Shape::kTriangular);
  EXPECT_EQ(planOrDie({0, 0, 2, 1, 1}).shape(), TimeOptimalProfile::Shape::kTrapezoidal);
  EXPECT_EQ(planOrDie({0, 1, 0.5, 1, 1}).shape(), TimeOptimalProfile::Shape::kBrake);
  EXPECT_EQ(planOrDie({3, 0, 3, 1, 1}).shape(), TimeOptimalProfile::Shape::kAtRest);
  EXPECT_TRUE(planOrDie({0, 2, 10, 1, 1}).brakesToVelocityLimit());
  EXPECT_TRUE(planOrDie({0, 1, 0, 1, 1}).reverses());
  EXPECT_TRUE(planOrDie({0, -1, 1, 1, 1}).reverses());
  EXPECT_FALSE(planOrDie({0, 0.5, 1, 1, 1}).reverses());
}

// Bounds, end state, C1 continuity, start state and the independent optimum, on 8000 problems.
TEST(TimeOptimalProfile, RandomProblemsAreFeasibleContinuousAndOptimal) {
  const std::vector<Problem> problems = randomProblems(20240611u, 8000);
  double worst_time_error = 0.0, worst_band = 0.0;
  int reverses = 0, brakes = 0, trapezoids = 0, triangles = 0;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Problem& q = problems[i];
    SCOPED_TRACE(::testing::Message()
                 << "problem " << i << ": p0 " << q.p0 << " v0 " << q.v0 << " pf " << q.pf
                 << " v_max " << q.v_max << " a_max " << q.a_max);
    const TimeOptimalProfile prof = planOrDie(q);
    const double T = prof.duration();
    ASSERT_TRUE(std::isfinite(T));
    ASSERT_GE(T, 0.0);

    // Optimality against the independent reference.
    const double t_ref = referenceMinimumTime(q);
    const double t_ref_tol = referenceMinimumTime(q, terminalTolerance(q));
    const double slack = 1e-9 * (1.0 + t_ref);
    const double time_error = std::max({T - t_ref, t_ref_tol - T, 0.0});
    worst_time_error = std::max(worst_time_error, time_error / (1.0 + t_ref));
    worst_band = std::max(worst_band, (t_ref - t_ref_tol) / (1.0 + t_ref));
    ASSERT_LE(T, t_ref + slack) << "reference " << t_ref;
    ASSERT_GE(T, t_ref_tol - slack) << "reference with the terminal tolerance " << t_ref_tol;

    // Independent classification of the motion.
    const double d = q.pf - q.p0;
    const bool above = std::abs(q.v0) > q.v_max;
    const bool away = q.v0 * d < 0.0;
    const bool overshoot = !above && q.v0 != 0.0 && !away &&
                           q.v0 * q.v0 / (2.0 * q.a_max) > std::abs(d) * (1.0 + 1e-9);
    EXPECT_EQ(prof.brakesToVelocityLimit(), above);
    if (!above) {
      EXPECT_EQ(prof.reverses(), away || overshoot);
    }
    reverses += prof.reverses();
    brakes += prof.brakesToVelocityLimit();
    trapezoids += prof.shape() == TimeOptimalProfile::Shape::kTrapezoidal;
    triangles += prof.shape() == TimeOptimalProfile::Shape::kTriangular;

    // Start and end.
    double p, v, a;
    for (double t : {-1.0, -1e-9, 0.0}) {
      prof.sample(t, p, v, a);
      ASSERT_EQ(p, q.p0);
      ASSERT_EQ(v, q.v0);
      ASSERT_LE(std::abs(a), q.a_max * (1.0 + 1e-15));
    }
    for (double t : {T, T + 1e-9, T + 1.0, kInf}) {
      prof.sample(t, p, v, a);
      ASSERT_EQ(p, q.pf);
      ASSERT_EQ(v, 0.0);
      ASSERT_EQ(a, 0.0);
    }

    // Dense sampling: bounds, Lipschitz velocity, C1 position (central differences), including
    // just before and after every switching time and the end.
    std::vector<double> times;
    const int n = 600;
    for (int k = 0; k <= n; ++k)
      times.push_back(-0.02 * T + 1.04 * T * k / n);
    for (double ts : prof.switchingTimes())
      for (double e : {-1e-7, -1e-10, 0.0, 1e-10, 1e-7})
        times.push_back(ts + e);
    for (double e : {-1e-7, -1e-10, 1e-10, 1e-7}) {
      times.push_back(T + e);
      times.push_back(e);
    }
    const double h = 1e-6;
    // Rounding of one evaluation of p (a few ulps of the largest term, |v| t up to max(|v0|,
    // v_max) T), divided by the difference step: the slack of the difference quotients.
    const double fd_slack =
        8.0 * std::numeric_limits<double>::epsilon() *
            (std::abs(q.p0) + std::abs(q.pf) + std::max(std::abs(q.v0), q.v_max) * T) / h +
        1e-12;
    for (double t : times) {
      prof.sample(t, p, v, a);
      const double bound = std::max(q.v_max, std::abs(q.v0) - q.a_max * std::max(t, 0.0));
      ASSERT_LE(std::abs(v), bound + kTol) << "t " << t;
      ASSERT_LE(std::abs(v), std::max(q.v_max, std::abs(q.v0)) + kTol);
      ASSERT_LE(std::abs(a), q.a_max + kTol) << "t " << t;
      // Before t = 0 the sample holds the start state: differences only inside [h, T].
      if (t < h || t > T) continue;
      double pm, vm, am, pp, vp, ap;
      prof.sample(t - h, pm, vm, am);
      prof.sample(t + h, pp, vp, ap);
      // p is C1 with |p''| <= a_max: |(p(t+h) - p(t-h)) / 2h - v(t)| <= a_max h / 2.
      ASSERT_LE(std::abs((pp - pm) / (2.0 * h) - v), 0.5 * q.a_max * h + fd_slack) << "t " << t;
      // v is Lipschitz with constant a_max (continuous, |vdot| <= a_max).
      ASSERT_LE(std::abs(vp - v), q.a_max * h + kTol) << "t " << t;
      ASSERT_LE(std::abs(v - vm), q.a_max * h + kTol) << "t " << t;
      // No jump in p (a jump of 1e-9 would exceed this bound).
      ASSERT_LE(std::abs(pp - p), (std::abs(v) + q.a_max * h) * h + kTol) << "t " << t;
    }
    // One-sided at the start: p(h) - p(0) = h v0 + O(a_max h^2).
    if (T > h) {
      double ph, vh, ah;
      prof.sample(h, ph, vh, ah);
      ASSERT_LE(std::abs((ph - q.p0) / h - q.v0), 0.5 * q.a_max * h + fd_slack);
      ASSERT_LE(std::abs(vh - q.v0), q.a_max * h + kTol);
    }
    // The end state is reached by the motion itself: just before T the state is at the target.
    prof.sample(T - 1e-10, p, v, a);
    ASSERT_NEAR(p, q.pf, kTol);
    ASSERT_NEAR(v, 0.0, q.a_max * 1e-10 + kTol);
  }
  EXPECT_GT(reverses, 1000);
  EXPECT_GT(brakes, 500);
  EXPECT_GT(trapezoids, 500);
  EXPECT_GT(triangles, 500);
  RecordProperty("worst_relative_time_error", std::to_string(worst_time_error));
  std::printf(
      "worst distance of T outside [T_ref(delta), T_ref(0)] / (1 + T_ref) = %.3g; widest "
      "band %.3g\n",
      worst_time_error, worst_band);
}

// The reference is not just a restatement of the implementation: a profile a little too slow or
// too fast is told apart.
TEST(TimeOptimalProfile, ReferenceOptimumDiscriminates) {
  const Problem q{0.0, -0.3, 1.7, 0.8, 1.3};
  const double t_ref = referenceMinimumTime(q);
  EXPECT_FALSE(reachable(q, t_ref * (1.0 - 1e-6), 0.0));
  EXPECT_TRUE(reachable(q, t_ref * (1.0 + 1e-6), 0.0));
  EXPECT_NEAR(planOrDie(q).duration(), t_ref, 1e-9);
}

TEST(TimeOptimalProfile, RejectsInvalidInput) {
  const double good[5] = {0.1, 0.2, 1.0, 0.5, 2.0};
  for (int i = 0; i < 5; ++i)
    for (double bad : {kNaN, kInf, -kInf}) {
      double args[5];
      std::copy(good, good + 5, args);
      args[i] = bad;
      EXPECT_FALSE(TimeOptimalProfile::plan(args[0], args[1], args[2], args[3], args[4]))
          << "argument " << i << " = " << bad;
    }
  for (double bad : {0.0, -1.0, -1e-300}) {
    EXPECT_FALSE(TimeOptimalProfile::plan(0.0, 0.0, 1.0, bad, 1.0));
    EXPECT_FALSE(TimeOptimalProfile::plan(0.0, 0.0, 1.0, 1.0, bad));
  }
  EXPECT_TRUE(TimeOptimalProfile::plan(good[0], good[1], good[2], good[3], good[4]));
  // NaN time gives NaN outputs rather than a plausible state.
  double p, v, a;
  planOrDie({0, 0, 1, 1, 1}).sample(kNaN, p, v, a);
  EXPECT_TRUE(std::isnan(p) && std::isnan(v) && std::isnan(a));

  EXPECT_THROW(ProfileReplanner(kNaN, 1.0), std::invalid_argument);
  EXPECT_THROW(ProfileReplanner(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(ProfileReplanner(-1.0, 1.0), std::invalid_argument);
  ProfileReplanner r(1.0, 1.0);
  EXPECT_FALSE(r.step(0.005));  // before reset
  EXPECT_FALSE(r.setTarget(1.0));
  EXPECT_FALSE(r.reset(kNaN, 0.0, 1.0));
  EXPECT_FALSE(r.initialized());
  ASSERT_TRUE(r.reset(0.0, 0.0, 1.0));
  ASSERT_TRUE(r.step(0.1));
  const double p_before = r.position(), v_before = r.velocity(), t_before = r.remainingTime();
  EXPECT_FALSE(r.step(kNaN));
  EXPECT_FALSE(r.step(-0.005));
  EXPECT_FALSE(r.setTarget(kInf));
  EXPECT_FALSE(r.setLimits(0.0, 1.0));
  EXPECT_FALSE(r.setLimits(1.0, kNaN));
  EXPECT_EQ(r.position(), p_before);
  EXPECT_EQ(r.velocity(), v_before);
  EXPECT_EQ(r.remainingTime(), t_before);
  EXPECT_EQ(r.target(), 1.0);
  EXPECT_EQ(r.maxVelocity(), 1.0);
}

// Re-planning every 5 ms from the previous reference state gives the single plan.
TEST(ProfileReplanner, ReplanningFromTheReferenceReproducesTheSinglePlan) {
  const std::vector<Problem> problems = randomProblems(77u, 400);
  const double dt = 0.005;
  double worst_p = 0.0, worst_v = 0.0, worst_t = 0.0;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Problem& q = problems[i];
    SCOPED_TRACE(::testing::Message() << "problem " << i);
    const TimeOptimalProfile single = planOrDie(q);
    ProfileReplanner r(q.v_max, q.a_max);
    ASSERT_TRUE(r.reset(q.p0, q.v0, q.pf));
    const int steps = static_cast<int>(std::ceil(single.duration() / dt)) + 20;
    for (int k = 1; k <= steps; ++k) {
      ASSERT_TRUE(r.step(dt));
      double p, v, a;
      single.sample(k * dt, p, v, a);
      worst_p = std::max(worst_p, std::abs(r.position() - p));
      worst_v = std::max(worst_v, std::abs(r.velocity() - v));
      ASSERT_NEAR(r.position(), p, kTol) << "k " << k;
      ASSERT_NEAR(r.velocity(), v, kTol) << "k " << k;
      const double remaining = std::max(single.duration() - k * dt, 0.0);
      worst_t = std::max(worst_t, std::abs(r.remainingTime() - remaining));
      ASSERT_NEAR(r.remainingTime(), remaining, 1e-7) << "k " << k;
    }
    EXPECT_EQ(r.position(), q.pf);
    EXPECT_EQ(r.velocity(), 0.0);
  }
  std::printf("re-plan vs single plan: max |dp| %.3g, |dv| %.3g, |dT| %.3g\n", worst_p, worst_v,
              worst_t);
}

// A target that changes mid-way (as the door EKF refines the angle): p and v stay continuous
// (unchanged by the re-plan itself, then Lipschitz), the bounds hold, the new target is reached.
TEST(ProfileReplanner, ChangedTargetKeepsPositionAndVelocityContinuous) {
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double dt = 0.005;
  for (int trial = 0; trial < 200; ++trial) {
    const double v_max = 0.2 + unit(rng), a_max = 0.5 + 2.0 * unit(rng);
    ProfileReplanner r(v_max, a_max);
    ASSERT_TRUE(r.reset(0.0, 0.0, 1.22));
    const int change_at = 20 + static_cast<int>(200 * unit(rng));
    const double new_target = -0.5 + 2.5 * unit(rng);
    double p_prev = r.position(), v_prev = r.velocity();
    for (int k = 1; k < 4000; ++k) {
      if (k == change_at) {
        ASSERT_TRUE(r.setTarget(new_target));
        EXPECT_EQ(r.position(), p_prev);
        EXPECT_EQ(r.velocity(), v_prev);
      }
      if (k > change_at && k < 2000 && k % 7 == 0) {  // slow drift of the estimate, as from an EKF
        ASSERT_TRUE(r.setTarget(new_target + 0.01 * std::sin(0.01 * k)));
      }
      ASSERT_TRUE(r.step(dt));
      const double p = r.position(), v = r.velocity();
      ASSERT_LE(std::abs(v), v_max + kTol);
      ASSERT_LE(std::abs(r.acceleration()), a_max + kTol);
      ASSERT_LE(std::abs(v - v_prev), a_max * dt + kTol) << "k " << k;
      // |p(t+dt) - p(t) - dt (v(t) + v(t+dt)) / 2| <= a_max dt^2 / 4 for |pddot| <= a_max.
      ASSERT_LE(std::abs(p - p_prev - 0.5 * dt * (v + v_prev)), 0.25 * a_max * dt * dt + kTol)
          << "k " << k;
      p_prev = p;
      v_prev = v;
    }
    EXPECT_NEAR(r.position(), r.target(), kTol);
    EXPECT_NEAR(r.velocity(), 0.0, kTol);
  }
}

// Lowering v_max below the current speed brakes first (phase 0), continuously.
TEST(ProfileReplanner, LoweredVelocityLimitBrakesContinuously) {
  ProfileReplanner r(1.0, 2.0);
  ASSERT_TRUE(r.reset(0.0, 0.0, 5.0));
  for (int k = 0; k < 200; ++k)
    ASSERT_TRUE(r.step(0.005));
  ASSERT_NEAR(r.velocity(), 1.0, 1e-12);
  const double p_before = r.position();
  ASSERT_TRUE(r.setLimits(0.4, 2.0));
  EXPECT_EQ(r.position(), p_before);
  EXPECT_EQ(r.velocity(), 1.0);
  EXPECT_TRUE(r.profile().brakesToVelocityLimit());
  EXPECT_EQ(r.acceleration(), -2.0);
  ASSERT_TRUE(r.step(0.1));
  EXPECT_NEAR(r.velocity(), 0.8, 1e-12);
}

TEST(ProfileReplanner, StepTowardAMeasurementOnThePlanIsStep) {
  ProfileReplanner a(0.25, 0.25), b(0.25, 0.25);
  ASSERT_TRUE(a.reset(0.0, 0.0, 1.2));
  ASSERT_TRUE(b.reset(0.0, 0.0, 1.2));
  for (int k = 0; k < 3000; ++k) {
    double p, v, acc;
    a.profile().sample(0.002, p, v, acc);  // the measurement is where the plan goes
    ASSERT_TRUE(a.stepToward(0.002, p, v, 0.5));
    ASSERT_TRUE(b.step(0.002));
    ASSERT_NEAR(a.position(), b.position(), 1e-12) << k;
    ASSERT_NEAR(a.velocity(), b.velocity(), 1e-12) << k;
  }
}

TEST(ProfileReplanner, StepTowardALaggingMeasurementIsBoundedAndWaitsForIt) {
  const double v_max = 0.25, a_max = 0.25, dt = 0.001, tau = 0.5;
  ProfileReplanner r(v_max, a_max), fixed(v_max, a_max);
  ASSERT_TRUE(r.reset(0.0, 0.0, 1.2));
  ASSERT_TRUE(fixed.reset(0.0, 0.0, 1.2));
  const double nominal = r.remainingTime();
  // the measured door moves at half the reference's rate
  double measured = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double p0 = r.position(), v0 = r.velocity();
    measured += 0.5 * r.velocity() * dt;
    ASSERT_TRUE(r.stepToward(dt, measured, 0.5 * r.velocity(), tau));
    ASSERT_TRUE(fixed.step(dt));
    // continuous, the rate within v_max and its change within a_max (plus the plan's own)
    ASSERT_LE(std::abs(r.position() - p0), 2.0 * v_max * dt + 1e-12);
    ASSERT_LE(std::abs(r.velocity() - v0), 2.0 * a_max * dt + 1e-12);
  }
  // pulled back: behind the fixed plan, ahead of the door, and later done
  EXPECT_LT(r.position(), fixed.position() - 0.02);
  EXPECT_GT(r.position(), measured);
  EXPECT_GT(2.0 + r.remainingTime(), nominal + 0.1);
  // a measurement 1 rad behind moves the reference back by no more than v_max dt
  ProfileReplanner far(v_max, a_max);
  ASSERT_TRUE(far.reset(0.0, 0.0, 1.2));
  ASSERT_TRUE(far.stepToward(dt, -1.0, 0.0, dt));  // tau = dt: start from the measurement
  EXPECT_NEAR(far.position(), 0.5 * a_max * dt * dt - v_max * dt, 1e-12);
  // one ahead changes nothing: the reference keeps its plan and stops at the target
  ProfileReplanner ahead(v_max, a_max), plan(v_max, a_max);
  ASSERT_TRUE(ahead.reset(0.0, 0.0, 1.2));
  ASSERT_TRUE(plan.reset(0.0, 0.0, 1.2));
  for (int k = 0; k < 8000; ++k) {
    ASSERT_TRUE(ahead.stepToward(dt, ahead.position() + 0.1, ahead.velocity() + 0.1, tau));
    ASSERT_TRUE(plan.step(dt));
    ASSERT_EQ(ahead.position(), plan.position()) << k;
  }
  EXPECT_NEAR(ahead.position(), 1.2, 1e-9);
}

TEST(ProfileReplanner, StepTowardRejectsInvalidInput) {
  ProfileReplanner r(0.25, 0.25);
  EXPECT_FALSE(r.stepToward(0.001, 0.0, 0.0, 0.5));  // before reset
  ASSERT_TRUE(r.reset(0.0, 0.0, 1.0));
  for (const auto& [dt, p, v, tau] : std::vector<std::array<double, 4>>{{-0.001, 0.0, 0.0, 0.5},
                                                                        {0.001, kNaN, 0.0, 0.5},
                                                                        {0.001, 0.0, kNaN, 0.5},
                                                                        {0.001, 0.0, 0.0, 0.0},
                                                                        {0.001, 0.0, 0.0, kNaN}}) {
    EXPECT_FALSE(r.stepToward(dt, p, v, tau));
    EXPECT_EQ(r.position(), 0.0);
  }
}

TEST(TimeOptimalProfile, PlanSampleAndReplanDoNotAllocate) {
  ProfileReplanner r(0.7, 1.5);
  ASSERT_TRUE(r.reset(0.0, 2.0, -1.0));
  double sum = 0.0;
  testing::AllocationScope scope;
  for (int k = 0; k < 1000; ++k) {
    const std::optional<TimeOptimalProfile> p =
        TimeOptimalProfile::plan(0.001 * k, 1.0, 2.0, 0.5, 1.0);
    double pp, v, a;
    p->sample(0.3, pp, v, a);
    sum += pp + v + a;
    r.step(0.005);
    r.stepToward(0.005, 0.001 * k, 0.1, 0.5);
    r.setTarget(1.0 + 0.001 * k);
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace aimpc::tasks
