#include "aimpc/control/safety_supervisor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aimpc::control {

const char* toString(SafetyTrigger trigger) {
  switch (trigger) {
    case SafetyTrigger::kPolicyAge:
      return "policy_age";
    case SafetyTrigger::kMpcFailures:
      return "mpc_failures";
    case SafetyTrigger::kNonFinite:
      return "non_finite";
    case SafetyTrigger::kBadReadings:
      return "bad_readings";
    case SafetyTrigger::kTilt:
      return "tilt";
    case SafetyTrigger::kTiltRate:
      return "tilt_rate";
    case SafetyTrigger::kForce:
      return "force";
    case SafetyTrigger::kForcePeak:
      return "force_peak";
    case SafetyTrigger::kSaturation:
      return "saturation";
    case SafetyTrigger::kDoorInnovation:
      return "door_innovation";
    case SafetyTrigger::kFilterInnovation:
      return "filter_innovation";
    case SafetyTrigger::kFreeArmForce:
      return "free_arm_force";
    case SafetyTrigger::kTrackingError:
      return "tracking_error";
    case SafetyTrigger::kFallbackFailed:
      return "fallback_failed";
  }
  return "unknown";
}

const char* toString(SafetyAction action) {
  switch (action) {
    case SafetyAction::kNone:
      return "none";
    case SafetyAction::kHold:
      return "hold";
    case SafetyAction::kAbort:
      return "abort";
    case SafetyAction::kFallback:
      return "fallback";
    case SafetyAction::kStop:
      return "stop";
  }
  return "unknown";
}

SafetySupervisor::SafetySupervisor(const SafetySettings& s, double dt) : s_(s), dt_(dt) {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0))
      throw std::invalid_argument(std::string("SafetySettings.") + name + " = " +
                                  std::to_string(v) + ": must be > 0");
  };
  positive(dt, "dt (the control period)");
  positive(s.max_policy_age, "max_policy_age");
  positive(s.max_bad_reading_time, "max_bad_reading_time");
  positive(s.max_tilt_deg, "max_tilt_deg");
  positive(s.max_tilt_rate_deg_s, "max_tilt_rate_deg_s");
  positive(s.max_force, "max_force");
  positive(s.force_time, "force_time");
  positive(s.max_force_peak, "max_force_peak");
  positive(s.force_peak_time, "force_peak_time");
  positive(s.max_saturation_time, "max_saturation_time");
  positive(s.max_gated_time, "max_gated_time");
  positive(s.max_free_force, "max_free_force");
  positive(s.max_tracking_error, "max_tracking_error");
  positive(s.tracking_time, "tracking_time");
  if (s.max_failed_updates < 1)
    throw std::invalid_argument("SafetySettings.max_failed_updates = " +
                                std::to_string(s.max_failed_updates) + ": must be >= 1");
}

void SafetySupervisor::check(SafetyTrigger trigger, bool over, double value, double limit,
                             int ticks_allowed, SafetyAction action) {
  const int i = static_cast<int>(trigger);
  if (!over) {
    streak_[i] = 0;
    raised_[i] = false;
    return;
  }
  ++streak_[i];
  if (streak_[i] <= ticks_allowed) return;
  tick_action_ = std::max(tick_action_, action);
  if (raised_[i]) return;
  raised_[i] = true;
  if (std::isnan(value)) value = streak_[i] * dt_;  // a time in a row
  const SafetyEvent e{now_, trigger, action, value, limit};
  if (event_count_ < kMaxEvents) events_[event_count_] = e;
  ++event_count_;
  last_trigger_ = i;
  if (action >= SafetyAction::kAbort && reason_.action < SafetyAction::kAbort) reason_ = e;
}

SafetyAction SafetySupervisor::step(const SafetyInputs& in) {
  now_ = in.time;
  last_trigger_ = -1;
  if (!s_.enabled) return action_;
  tick_action_ = SafetyAction::kNone;
  const auto ticks = [&](double seconds) {
    return std::max(0, static_cast<int>(std::floor(seconds / dt_ + 1e-9)));
  };
  constexpr double kDeg = 180.0 / 3.14159265358979323846;

  check(SafetyTrigger::kPolicyAge, in.policy_age > s_.max_policy_age, in.policy_age,
        s_.max_policy_age, 0, SafetyAction::kFallback);
  if (in.mpc_update_ok) failed_updates_ = 0;
  if (in.mpc_update_failed) ++failed_updates_;
  // one failed update: hold (no event); max_failed_updates in a row: fallback
  if (failed_updates_ >= 1) tick_action_ = std::max(tick_action_, SafetyAction::kHold);
  check(SafetyTrigger::kMpcFailures, failed_updates_ >= s_.max_failed_updates, failed_updates_,
        s_.max_failed_updates, 0, SafetyAction::kFallback);
  check(SafetyTrigger::kNonFinite, !in.state_finite, 1.0, 0.0, 0, SafetyAction::kFallback);
  constexpr double kInRow = std::numeric_limits<double>::quiet_NaN();
  check(SafetyTrigger::kBadReadings, !in.reading_ok, kInRow, s_.max_bad_reading_time,
        ticks(s_.max_bad_reading_time), SafetyAction::kFallback);
  check(SafetyTrigger::kTilt, in.tilt * kDeg > s_.max_tilt_deg, in.tilt * kDeg, s_.max_tilt_deg, 0,
        SafetyAction::kAbort);
  check(SafetyTrigger::kTiltRate, in.tilt_rate * kDeg > s_.max_tilt_rate_deg_s, in.tilt_rate * kDeg,
        s_.max_tilt_rate_deg_s, 0, SafetyAction::kAbort);
  check(SafetyTrigger::kForce, in.force > s_.max_force, in.force, s_.max_force,
        ticks(s_.force_time), SafetyAction::kAbort);
  check(SafetyTrigger::kForcePeak, in.force > s_.max_force_peak, in.force, s_.max_force_peak,
        ticks(s_.force_peak_time), SafetyAction::kAbort);
  check(SafetyTrigger::kSaturation, in.saturated, kInRow, s_.max_saturation_time,
        ticks(s_.max_saturation_time), SafetyAction::kAbort);
  check(SafetyTrigger::kDoorInnovation, in.door_gated, kInRow, s_.max_gated_time,
        ticks(s_.max_gated_time), SafetyAction::kAbort);
  check(SafetyTrigger::kFilterInnovation, in.filter_gated, kInRow, s_.max_gated_time,
        ticks(s_.max_gated_time), SafetyAction::kAbort);
  check(SafetyTrigger::kFreeArmForce, in.free_force > s_.max_free_force, in.free_force,
        s_.max_free_force, ticks(s_.force_time), SafetyAction::kAbort);
  check(SafetyTrigger::kTrackingError, in.tracking_error > s_.max_tracking_error, in.tracking_error,
        s_.max_tracking_error, ticks(s_.tracking_time), SafetyAction::kAbort);
  check(SafetyTrigger::kFallbackFailed, in.fallback_failed, 1.0, 0.0, 0, SafetyAction::kStop);

  // abort, fallback and stop latch; hold lasts as long as its cause
  if (tick_action_ >= SafetyAction::kAbort) action_ = std::max(action_, tick_action_);
  if (action_ >= SafetyAction::kAbort) return action_;
  return tick_action_;
}

}  // namespace aimpc::control
