// Extended Kalman filter for a hinged door grasped at its handle (paper section IV.B "Door
// Opening": an EKF estimates the door radius, angle and hinge position, which re-plan the
// time-optimal door-angle reference; DESIGN.md section 8).
//
// State (6):  s = [c_x, c_y, r, theta, thetadot, psi]
//   c = hinge position in the world xy plane [m], r = handle radius (hinge axis to the grasp
//   point) [m], theta = door opening angle [rad] (0 = closed), thetadot [rad/s], psi = yaw of
//   the door against the prior [rad] (the whole door turned counterclockwise about z by psi).
// Door geometry of the prior (fixed at construction, world xy, unit vectors):
//   n  = opening direction: the direction the handle moves at theta = 0 (normal to the closed
//        leaf, pointing away from the robot for a door pushed open);
//   u0 = closed-leaf direction from the hinge to the handle, u0 = -hinge_side * R(+90 deg) n, i.e.
//        the hinge lies on the left of n (hinge_side = +1) or on its right (hinge_side = -1).
// Opening by theta turns the leaf by sigma theta in the world (sigma = hinge_side), so the door
// turned by psi has its leaf at phi = theta + sigma psi in the prior's frame:
//   u(phi) = cos(phi) u0 + sin(phi) n,  t(phi) = du/dphi = -sin(phi) u0 + cos(phi) n
//   (t: the unit tangent of the arc, pointing in the opening direction).
// Measurement (2): the gripper's planar world position [m]
//   z = h(s) + w,  h(s) = c + r u(theta + sigma psi),  w ~ N(0, sigma_z^2 I2);
//   H = dh/ds = [I2, u(phi), r t(phi), 0, sigma r t(phi)].
// theta and psi enter h only through phi: the filter separates them through the prior (the door
// is closed when grasped, theta0 +- sigma_theta) and the process model (psi is static). A yaw
// error delta psi shows, at opening angle theta, as a radial offset r theta delta psi of the
// handle, so the direction of the first centimetres of motion fixes the yaw.
// Scene convention (robot faces +x, closed leaf in a plane x = const, hinge on the robot's left,
// door opens away from the robot): n = (1, 0), hinge_side = +1, u0 = (0, -1), hence
//   handle(theta) = c + r [sin(theta), -cos(theta)],  tangent = [cos(theta), sin(theta)].
// Process model over dt [s]: theta += thetadot dt (constant rate), thetadot driven by white
// angular acceleration (PSD q_a), c and r random walks (PSDs q_c, q_r):
//   F = I6 with F(theta, thetadot) = dt;
//   Q = diag(q_c dt, q_c dt, q_r dt, ., ., q_c dt) with the (theta, thetadot) block
//       q_a [dt^3/3, dt^2/2; dt^2/2, dt].
// Prior from the grasp pose (door closed): the hinge is c0 = g - r0 u0 (g the measured grasp
// position, r0 the nominal radius), theta0 = 0 (configurable), psi0 = 0. Its covariance encodes
// that the grasp point is measured: an error of the radius moves the hinge along the leaf, and
// a yaw error turns the hinge about the grasp point:
//   e = [c - c0; r - r0; psi] = delta_r [-u0; 1; 0] + delta_psi [-sigma r0 t0; 0; 1]
//       + [delta_c; 0; 0],   t0 = t(0) = n,
//   delta_r ~ N(0, sigma_r^2),  delta_psi ~ N(0, sigma_psi^2),  delta_c ~ N(0, sigma_c^2 I2),
//   P0(theta, thetadot) = diag(sigma_theta^2, sigma_thetadot^2), uncorrelated with the rest.
// Update: K = P H^T (H P H^T + R)^-1, s += K (z - h(s)), Joseph form
//   P = (I - K H) P (I - K H)^T + K R K^T, then P = (P + P^T) / 2 (exactly symmetric).
// A non-finite measurement (or innovation covariance) skips the update and returns false; the
// state and the covariance are then unchanged. Fixed-size Eigen types only: nothing allocates
// after construction.
//
// Default tuning (tests/tasks/door_ekf_test.cpp: a smooth 0 -> 70 deg opening in 6 s measured
// with 2 mm noise at 1 kHz or 200 Hz, from a prior whose radius, and with it the hinge, is 10 cm
// off):
//   sigma_z = 2 mm; q_c = q_r = 1e-10 m^2/s (the geometry is static; 1e-8 m^2/s already lets c
//   and r drift by 0.2 mm in 2 s and raises sigma_r at 20 deg from 8.5 to 10.3 mm, see below);
//   q_a = 0.01 rad^2/s^3; sigma_r = 0.15 m; sigma_c = 0.03 m; sigma_theta = sigma_psi = 0.01 rad;
//   sigma_thetadot = 0.05 rad/s.
// Information limit: only the radial component of z carries information on (c, r) (the
// tangential one is used up by theta), and the radius shows only through the sagitta
// r (1 - cos theta), 45 mm at 20 deg, whose dependence on r is 0.06 mm per mm. The Cramer-Rao
// bound at 20 deg for that opening is sigma_r = 9.0 mm (1 kHz) and 20 mm (200 Hz): no estimator
// reliably reaches 1 cm on r and c by 20 deg. This filter attains the bound (RMS radius error at
// 20 deg over 20 seeds: 7.8-9.1 mm at 1 kHz, 16-18 mm at 200 Hz); it is within 1 cm / 1 cm / 1 deg
// for good from about 21-22 deg on average (1 kHz; 28-29 deg at 200 Hz), and before 33 deg
// (1 kHz) and 46 deg (200 Hz) in all of 40 seeded runs; the angle alone is within 1 deg at 20 deg
// (RMS 0.14-0.28 deg).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <limits>

namespace aimpc::tasks {

class DoorEkf {
 public:
  static constexpr int kStateSize = 6;
  using State = Eigen::Matrix<double, kStateSize, 1>;
  using Covariance = Eigen::Matrix<double, kStateSize, kStateSize>;
  using MeasurementJacobian = Eigen::Matrix<double, 2, kStateSize>;
  enum Index : int { kHingeX = 0, kHingeY = 1, kRadius = 2, kAngle = 3, kRate = 4, kYaw = 5 };

  struct Prior {
    Eigen::Vector2d grasp_position = Eigen::Vector2d::Zero();  // measured handle, world xy [m]
    // n, world xy, any nonzero length (normalized): handle motion direction at theta = 0.
    Eigen::Vector2d opening_direction = Eigen::Vector2d::UnitX();
    // +1: hinge on the left of n (at +90 deg from n); -1: on its right.
    int hinge_side = +1;
    double radius = 0.75;            // nominal r0 [m], > 0
    double angle = 0.0;              // theta0 [rad] (the door is closed when grasped)
    double angular_rate = 0.0;       // thetadot0 [rad/s]
    double radius_std = 0.15;        // sigma_r [m], > 0 (the hinge moves along -u0 with it)
    double hinge_std = 0.03;         // sigma_c [m], > 0, extra isotropic hinge uncertainty
    double angle_std = 0.01;         // sigma_theta [rad], > 0
    double angular_rate_std = 0.05;  // sigma_thetadot [rad/s], > 0
    // sigma_psi [rad], > 0: how well n is known (1e-6: the door's plane is known).
    double yaw_std = 1e-6;
    // [m], >= 0: 0 trusts opening_direction (up to yaw_std). > 0: the door's yaw is unknown;
    // once the mean of the latest 50 measurements is this far from the mean of the first 50
    // (the closed door), the filter restarts from that chord: n = its direction turned back by
    // half its arc angle, the closed handle = the first mean, theta = the arc angle of the latest
    // measurement, the current rate (a rough prior: the robot knows the hinge side, not where).
    // Until then the updates correct only theta and thetadot (the gain's rows of c, r and psi
    // are zero; the Joseph form keeps P consistent): motion off the prior's tangent would
    // otherwise be explained by a shrinking radius.
    double direction_from_motion = 0.0;
  };

  struct Settings {
    double measurement_std = 0.002;     // sigma_z per world axis [m], > 0
    double hinge_random_walk = 1e-10;   // q_c [m^2/s], >= 0 (also the yaw's, [rad^2/s])
    double radius_random_walk = 1e-10;  // q_r [m^2/s], >= 0
    double angular_accel_psd = 0.01;    // q_a [rad^2/s^3], >= 0
    // Innovation gate on the normalized innovation squared y^T S^-1 y (2 dof) once the opening
    // direction is found: a larger one is not applied (counted in gated()); +inf = no gate.
    double gate_nis = std::numeric_limits<double>::infinity();
    // Re-acquisition: after this many measurements gated in a row the next one over the gate is
    // applied, with the angle's variance raised by the squared innovation along the arc (over
    // r) and the rate's by angular_rate_std^2: a step of the measured angle that lasts is the
    // filter's own error (e.g. a state estimate dragged by a short sensor fault that then
    // recovered), not an outlier. An offset across the arc (an encoder bias) stays over the gate
    // (overGateInARow() grows). 0 = never re-acquire (gated for as long as it lasts).
    int reacquire_after = 20;
  };

  // Throws std::invalid_argument naming the offending field (non-finite, zero opening direction,
  // hinge_side not +-1, radius or a standard deviation <= 0, a noise density < 0).
  DoorEkf(const Prior& prior, const Settings& settings);
  explicit DoorEkf(const Prior& prior) : DoorEkf(prior, Settings{}) {}

  // Back to the prior; clears the counters.
  void reset();

  // Time update over dt [s]. False (nothing changed) when dt is not finite or < 0.
  bool predict(double dt);
  // Measurement update with the gripper's world xy position z [m]. False (nothing changed, the
  // skip counted) when z or the innovation covariance is not finite.
  bool update(const Eigen::Vector2d& z);
  // predict(dt) then update(z); false when either was skipped.
  bool step(double dt, const Eigen::Vector2d& z);

  const State& state() const { return state_; }
  const Covariance& covariance() const { return covariance_; }
  Eigen::Vector2d hinge() const { return state_.head<2>(); }  // c [m]
  double radius() const { return state_[kRadius]; }           // r [m]
  double angle() const { return state_[kAngle]; }             // theta [rad]
  double angularRate() const { return state_[kRate]; }        // thetadot [rad/s]
  // psi [rad] against the prior's opening direction (after a restart from the motion: the
  // restart's direction's yaw plus the state's).
  double yaw() const { return yaw_offset_ + state_[kYaw]; }
  // The opening direction has been taken from the motion (always true when
  // direction_from_motion = 0).
  bool directionFound() const { return direction_found_; }

  // Estimated handle position c + r u(theta) [m] at the current angle / at a given angle [rad]
  // (references on the estimated arc).
  Eigen::Vector2d handlePosition() const { return handlePosition(angle()); }
  Eigen::Vector2d handlePosition(double theta) const;
  // Unit tangent of the estimated arc t(theta) = d(handle)/dtheta / r (world xy, opening
  // direction) at the current angle / at a given angle [rad].
  Eigen::Vector2d openingTangent() const { return openingTangent(angle()); }
  Eigen::Vector2d openingTangent(double theta) const;
  // Unit vector from the hinge to the handle, u(theta + sigma psi), at the current angle.
  Eigen::Vector2d radialDirection() const { return leafDirection(angle()); }

  // h(s) and dh/ds of the measurement model above, for any state.
  Eigen::Vector2d measurementFunction(const State& s) const;
  MeasurementJacobian measurementJacobian(const State& s) const;

  const Eigen::Vector2d& openingDirection() const { return n_; }      // n
  const Eigen::Vector2d& closedLeafDirection() const { return u0_; }  // u0
  const Prior& prior() const { return prior_; }
  const Settings& settings() const { return settings_; }
  // Innovation z - h(s) of the last applied update [m] (zero before the first).
  const Eigen::Vector2d& lastInnovation() const { return last_innovation_; }
  std::size_t skippedNonFinite() const { return skipped_non_finite_; }
  // y^T S^-1 y of the last measurement (applied or gated; NaN before the first) and the
  // measurements gated so far / in a row up to the last one.
  double lastNis() const { return last_nis_; }
  std::size_t gated() const { return gated_; }
  std::size_t gatedInARow() const { return gated_in_a_row_; }
  // Measurements over the gate in a row up to the last one, applied (re-acquired) or not: the
  // measurements have been inconsistent with the door that long. Re-acquisitions so far.
  std::size_t overGateInARow() const { return over_gate_in_a_row_; }
  std::size_t reacquired() const { return reacquired_; }

 private:
  Eigen::Vector2d leafDirection(double theta) const;  // u(theta + sigma psi)
  Eigen::Vector2d leafDirectionAt(double phi) const;  // u(phi)
  Eigen::Vector2d tangentAt(double phi) const;        // t(phi)
  double sigma() const { return prior_.hinge_side; }
  // State and covariance of the prior with the closed handle at grasp, opening direction n,
  // angle and rate.
  void initialize(const Eigen::Vector2d& grasp, const Eigen::Vector2d& n, double angle,
                  double rate);
  void directionFromMotion(const Eigen::Vector2d& z);
  static constexpr int kMotionWindow = 50;  // measurements averaged at each end of the chord

  Prior prior_;
  Settings settings_;
  Eigen::Vector2d n_, u0_;
  State state_;
  Covariance covariance_;
  Eigen::Vector2d last_innovation_ = Eigen::Vector2d::Zero();
  std::size_t skipped_non_finite_ = 0, gated_ = 0, gated_in_a_row_ = 0, over_gate_in_a_row_ = 0;
  std::size_t reacquired_ = 0;
  double last_nis_ = std::numeric_limits<double>::quiet_NaN();
  double yaw_offset_ = 0.0;
  std::array<Eigen::Vector2d, kMotionWindow> window_{};
  Eigen::Vector2d start_sum_ = Eigen::Vector2d::Zero(), window_sum_ = Eigen::Vector2d::Zero();
  std::size_t motion_count_ = 0;
  bool direction_found_ = true;
};

}  // namespace aimpc::tasks
