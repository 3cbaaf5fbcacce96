// Time-optimal 1-D reference profile with bounded velocity and acceleration (Ramos et al. 2013,
// the paper's reference [ramos2013time]; used by the paper, section III.A "Control Task", for the
// end-effector and door-angle references, re-planned online; DESIGN.md section 8).
//
// Problem (units are generic: p [unit], v [unit/s], a [unit/s^2], t [s]):
//   minimize T  subject to  pdot = v, vdot = a, |a| <= a_max, |v| <= v_max,
//                           p(0) = p0, v(0) = v0 (arbitrary), p(T) = p_f, v(T) = 0.
// The solution is bang-zero-bang in closed form, with at most four phases:
//   0. forced braking: when |v0| > v_max the start violates the bound; the profile first brakes
//      at a_max until |v| = v_max, the fastest way back inside (|v(t)| = |v0| - a_max t);
//   1. acceleration a = sigma a_max toward the main direction sigma (may be zero long);
//   2. cruise at v = sigma v_max (trapezoidal shape; empty for the triangular shape);
//   3. deceleration a = -sigma a_max to rest exactly at p_f.
// With d = p_f - p and the signed stopping distance d_stop = v |v| / (2 a_max) (p, v the state
// after phase 0): sigma = sign(d - d_stop) (go further than braking now would, or come back);
// in the frame of motion (w = sigma v, D = sigma d > w |w| / (2 a_max)) the peak speed is
//   v_peak^2 = a_max D + w^2 / 2          (triangular when v_peak <= v_max),
// otherwise the cruise lasts (D - (v_max^2 - w^2) / (2 a_max) - v_max^2 / (2 a_max)) / v_max.
// Cases: v0 toward the target and short of it (accelerate-cruise-brake or accelerate-brake);
// v0 away from the target (phase 1 first decelerates through v = 0, then reaches v_peak);
// overshoot, d_stop beyond the target (sigma = -sign(v0): brake through zero, come back);
// exact stop (|d - d_stop| <= 1e-12 (|p| + |p_f| + |d_stop|)): pure braking (phase 3 only); the
// profile then lands exactly on p_f and its position at t = 0+ differs from p0 by at most that
// tolerance (sample(0) still returns p0). Without it a re-plan from a point of the braking
// parabola, off by rounding, would add a back-and-forth of ~sqrt(1e-16 / a_max) s.
// Ill-conditioned only there: elsewhere the duration is exact to rounding.
//
// plan() and sample() allocate nothing. Invalid input (any argument not finite, v_max <= 0,
// a_max <= 0) is rejected (std::nullopt), never clamped.
#pragma once

#include <array>
#include <optional>

namespace aimpc::tasks {

class TimeOptimalProfile {
 public:
  enum class Shape {
    kAtRest,       // already at rest at the target: duration 0
    kBrake,        // only braking phases (0 and/or 3): stops exactly at the target
    kTriangular,   // accelerate (phase 1) then brake, peak speed <= v_max
    kTrapezoidal,  // accelerate, cruise at v_max, brake
  };

  // The time-optimal profile from (p0 [unit], v0 [unit/s]) to p_f [unit] at rest; nullopt when an
  // argument is not finite or v_max [unit/s] <= 0 or a_max [unit/s^2] <= 0.
  static std::optional<TimeOptimalProfile> plan(double p0, double v0, double p_f, double v_max,
                                                double a_max);

  // State at time t [s] from the plan's start: t <= 0 gives (p0, v0) and the acceleration of the
  // first phase (0 for kAtRest); t >= duration() > 0 gives (p_f, 0, 0). The acceleration is
  // piecewise constant, right-continuous at the switching times. A NaN t gives NaN outputs.
  void sample(double t, double& p, double& v, double& a) const;

  // Minimum time to reach p_f at rest [s] (the remaining time of the task).
  double duration() const { return duration_; }

  Shape shape() const { return shape_; }
  // Phase 0 is not empty (|v0| > v_max).
  bool brakesToVelocityLimit() const { return phase_end_[0] > 0.0; }
  // The motion reverses: v0 != 0 and the main direction sigma is opposite to v0 (v0 pointing
  // away from the target, or an overshoot).
  bool reverses() const { return reverses_; }
  // Main direction of motion sigma (+1 or -1; 0 for kAtRest).
  int direction() const { return sigma_; }
  // Switching times [s]: end of phase 0, 1, 2; the end of phase 3 is duration().
  const std::array<double, 3>& switchingTimes() const { return phase_end_; }

  double startPosition() const { return p0_; }
  double startVelocity() const { return v0_; }
  double target() const { return p_f_; }
  double maxVelocity() const { return v_max_; }
  double maxAcceleration() const { return a_max_; }

 private:
  TimeOptimalProfile() = default;

  // Start state and constant acceleration of phases 0, 1, 2 (phase 3 is evaluated backward from
  // the end so that it lands exactly on (p_f, 0)).
  struct Segment {
    double p = 0.0, v = 0.0, a = 0.0;
  };
  std::array<Segment, 3> segment_{};
  std::array<double, 3> phase_end_{};  // absolute end times of phases 0, 1, 2 [s]
  double duration_ = 0.0;
  double initial_acceleration_ = 0.0;  // acceleration at t = 0+ [unit/s^2]
  double p0_ = 0.0, v0_ = 0.0, p_f_ = 0.0, v_max_ = 0.0, a_max_ = 0.0;
  int sigma_ = 0;
  bool reverses_ = false;
  Shape shape_ = Shape::kAtRest;
};

// Receding-horizon use of TimeOptimalProfile (paper section III.A: the door reference is re-planned
// every cycle as the EKF refines the target): every step() advances the reference along the
// current plan and re-plans from that PREVIOUS REFERENCE state, so p and v are continuous across
// re-plans and, for a fixed target, the re-planned reference is the single plan (Bellman);
// stepToward() also pulls that state back toward a lagging measurement, within the limits. The
// target (and the limits) can change at any time; the change re-plans from the current reference
// state: p and v stay continuous, a may jump. No allocation.
class ProfileReplanner {
 public:
  // Throws std::invalid_argument when v_max [unit/s] or a_max [unit/s^2] is not finite and > 0.
  ProfileReplanner(double v_max, double a_max);

  // (Re)starts the reference at (p [unit], v [unit/s]) toward target [unit]. Returns false and
  // changes nothing when an argument is not finite.
  bool reset(double p, double v, double target);
  // New target [unit]: re-plans from the current reference state. False (nothing changed) when
  // not finite or before reset().
  bool setTarget(double target);
  // New limits: re-plans from the current reference state (a state beyond the new v_max brakes
  // first, phase 0). False (nothing changed) when invalid (see the constructor).
  bool setLimits(double v_max, double a_max);
  // Advances the reference by dt [s] along the current plan and re-plans from the new reference
  // state. False (nothing changed) when dt is not finite or < 0, or before reset().
  bool step(double dt);
  // Re-plan from a measurement (paper IV.B: the generator "determines the door angle references
  // and the remaining door-opening time" from "the current door measurements"): advances the
  // reference by dt [s] as step() does, then pulls its state back toward a measurement that
  // lags it, (p_meas [unit], v_meas [unit/s]), with time constant tau [s], and re-plans from
  // there. With sigma = sign(target - p), the direction of the remaining motion:
  //   p += sigma min(0, max(sigma dt / tau (p_meas - p), -v_max dt)),
  //   v += sigma min(0, max(sigma dt / tau (v_meas - v), -a_max dt)),
  // so the reference stays continuous, waits for a lagging measurement no faster than v_max and
  // slows no faster than a_max; a measurement ahead of it changes nothing (pulling the reference
  // forward past its own braking curve would overshoot the target and reverse). tau <= dt
  // starts from a lagging measurement whenever the bounds allow. False (nothing changed) when
  // an argument is not finite, dt < 0, tau <= 0, or before reset().
  bool stepToward(double dt, double p_meas, double v_meas, double tau);

  bool initialized() const { return profile_.has_value(); }
  double position() const { return p_; }      // reference p [unit]
  double velocity() const { return v_; }      // reference v [unit/s]
  double acceleration() const { return a_; }  // reference a from now on [unit/s^2]
  double target() const { return target_; }   // [unit]
  double remainingTime() const;               // duration of the current plan [s]; 0 before reset
  double maxVelocity() const { return v_max_; }
  double maxAcceleration() const { return a_max_; }
  // The current plan (its t = 0 is now). Only valid when initialized().
  const TimeOptimalProfile& profile() const { return *profile_; }

 private:
  bool replan(double p, double v, double target, double v_max, double a_max);

  std::optional<TimeOptimalProfile> profile_;
  double p_ = 0.0, v_ = 0.0, a_ = 0.0, target_ = 0.0;
  double v_max_, a_max_;
};

}  // namespace aimpc::tasks
