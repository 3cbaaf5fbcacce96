// The safety supervisor (issue 12), checked by WholeBodyController every control tick. It
// watches what the controller itself can see (never the truth) and answers with an action, the
// most severe that any trigger demands:
//
//   trigger                                        limit (SafetySettings)          action
//   policy in force older than the limit           max_policy_age [s]              fallback
//   MPC updates failed in a row                    max_failed_updates              fallback
//   state estimate, policy control, observer       -                               fallback
//   residual or filter estimate not finite
//   sensor readings unusable (held estimate)       max_bad_reading_time [s]        fallback
//   base tilt |(pitch, roll)| of the estimate      max_tilt_deg [deg]              abort
//   base tilt rate                                 max_tilt_rate_deg_s [deg/s]     abort
//   |end-effector force estimate| over the limit   max_force [N] for force_time    abort
//   ... far over it (a door at its stop)           max_force_peak [N] for
//                                                  force_peak_time [s]             abort
//   an input at its torque limit                   max_saturation_time [s]         abort
//   door EKF measurements over its gate in a row   max_gated_time [s]              abort
//   MIAC Kalman filter samples gated in a row      max_gated_time [s]              abort
//   before the grasp, the momentum observer's      max_free_force [N] for
//   residual shows a force at the free gripper     force_time [s]                  abort
//   (an unplanned contact or a torque-sensor fault)
//   grasp-point tracking error over the limit      max_tracking_error [m] for
//                                                  tracking_time [s]               abort
//   the fallback's own control not finite          -                               stop
//
// Actions, in order of severity:
//   hold      a failed MPC update or an aging policy: keep going with the last good policy
//             (its feedback law); recorded, nothing changes;
//   abort     the task ends: the mode machine releases the grasp and stops, the MPC balances
//             in place with the references frozen (mode_machine.h);
//   fallback  the MPC is not trusted: control::FallbackBalancer (an LQR computed at start)
//             balances and holds the arm, and the task is aborted as above; latched;
//   stop      nothing is trusted: zero torques, the caller must end the run; latched.
// Every trigger's first tick over its limit is an event (time, trigger, action, value, limit);
// up to kMaxEvents are kept, later ones only counted. No allocation after construction.
#pragma once

#include <array>
#include <cstddef>
#include <limits>

namespace aimpc::control {

struct SafetySettings {
  bool enabled = true;
  double max_policy_age = 0.1;         // [s] age of the policy in force (t - its first node)
  int max_failed_updates = 20;         // consecutive MPC updates without a published policy
  double max_bad_reading_time = 0.25;  // [s] unusable readings in a row
  double max_tilt_deg = 27.0;          // [deg] (the metrics' fall is at 30 deg)
  double max_tilt_rate_deg_s = 100.0;  // [deg/s]
  double max_force = 50.0;             // [N] |force estimate at the grasp point|
  double force_time = 0.3;             // [s] over max_force in a row
  double max_force_peak = 70.0;        // [N] a force this large is an abort sooner:
  double force_peak_time = 0.02;       // [s] over max_force_peak in a row
  double max_saturation_time = 0.1;    // [s] any input at its limit in a row
  double max_gated_time = 0.2;         // [s] door EKF or MIAC filter samples gated in a row
  double max_free_force = 20.0;        // [N] |force estimate| before the grasp (the arm free)
  double max_tracking_error = 0.15;    // [m] |grasp point - its reference| while tracked
  double tracking_time = 0.5;          // [s] over max_tracking_error in a row
};

enum class SafetyTrigger {
  kPolicyAge,
  kMpcFailures,
  kNonFinite,
  kBadReadings,
  kTilt,
  kTiltRate,
  kForce,
  kForcePeak,
  kSaturation,
  kDoorInnovation,
  kFilterInnovation,
  kFreeArmForce,
  kTrackingError,
  kFallbackFailed,
};
inline constexpr int kSafetyTriggerCount = 14;
const char* toString(SafetyTrigger trigger);

enum class SafetyAction { kNone, kHold, kAbort, kFallback, kStop };
const char* toString(SafetyAction action);

struct SafetyEvent {
  double time = 0.0;  // [s] controller time
  SafetyTrigger trigger = SafetyTrigger::kPolicyAge;
  SafetyAction action = SafetyAction::kNone;
  double value = 0.0, limit = 0.0;  // in the trigger's unit (s, count, deg, deg/s, N, m)
};

// What the supervisor sees in one tick. NaN = not available this tick (not checked).
struct SafetyInputs {
  double time = 0.0;                                             // [s]
  bool state_finite = true;                                      // the estimate
  bool reading_ok = true;                                        // the readings were usable
  double tilt = 0.0, tilt_rate = 0.0;                            // [rad], [rad/s]
  double policy_age = std::numeric_limits<double>::quiet_NaN();  // [s], NaN: no policy yet
  bool mpc_update_failed = false;  // an MPC update this tick published nothing
  bool mpc_update_ok = false;      // an MPC update this tick published a policy
  double force = std::numeric_limits<double>::quiet_NaN();       // [N] while interacting
  double free_force = std::numeric_limits<double>::quiet_NaN();  // [N] before the grasp
  bool saturated = false;                                        // an input at its limit
  bool door_gated = false;    // the door EKF's grasp point is over its gate (gated or re-acquired)
  bool filter_gated = false;  // the MIAC Kalman filter gated its sample this tick
  double tracking_error = std::numeric_limits<double>::quiet_NaN();  // [m]
  bool fallback_failed = false;  // the fallback's control was not finite
};

class SafetySupervisor {
 public:
  static constexpr std::size_t kMaxEvents = 32;

  // dt [s]: the control period (time limits are counted in ticks of it).
  SafetySupervisor(const SafetySettings& settings, double dt);

  // One tick: the action in force after it (latched actions stay).
  SafetyAction step(const SafetyInputs& in);

  SafetyAction action() const { return action_; }
  bool aborted() const { return action_ >= SafetyAction::kAbort; }
  // The first event with action abort or worse (valid when aborted()).
  const SafetyEvent& reason() const { return reason_; }
  const std::array<SafetyEvent, kMaxEvents>& events() const { return events_; }
  std::size_t eventCount() const { return std::min(event_count_, kMaxEvents); }
  std::size_t eventsSeen() const { return event_count_; }  // including those not kept
  // The trigger of the last event raised in the last step() (or -1 when none).
  int lastEventTrigger() const { return last_trigger_; }
  const SafetySettings& settings() const { return s_; }

 private:
  // Counts a condition's ticks in a row; raises the event when it first exceeds the limit.
  void check(SafetyTrigger trigger, bool over, double value, double limit, int ticks_allowed,
             SafetyAction action);

  SafetySettings s_;
  double dt_;
  double now_ = 0.0;
  SafetyAction action_ = SafetyAction::kNone, tick_action_ = SafetyAction::kNone;
  std::array<int, kSafetyTriggerCount> streak_{};
  std::array<bool, kSafetyTriggerCount> raised_{};
  int failed_updates_ = 0;
  std::array<SafetyEvent, kMaxEvents> events_{};
  std::size_t event_count_ = 0;
  SafetyEvent reason_;
  int last_trigger_ = -1;
};

}  // namespace aimpc::control
