// SafetySupervisor (control/safety_supervisor.h): each trigger's action after its limit and not
// before (counted in control ticks), the event's value and limit, which actions latch, the
// reason of an abort, the event store's bound, and settings rejected by name.
#include "aimpc/control/safety_supervisor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace aimpc::control {
namespace {

constexpr double kDt = 0.001;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Runs `ticks` ticks with `in` (time advanced), returns the last action.
SafetyAction run(SafetySupervisor& s, SafetyInputs in, int ticks, double& t) {
  SafetyAction a = SafetyAction::kNone;
  for (int i = 0; i < ticks; ++i) {
    in.time = t;
    a = s.step(in);
    t += kDt;
  }
  return a;
}

TEST(SafetySupervisor, HealthyInputsRaiseNothing) {
  SafetySupervisor s({}, kDt);
  SafetyInputs in;
  in.policy_age = 0.004;
  in.force = 20.0;
  in.tilt = 10.0 * kDeg;
  in.tracking_error = 0.01;
  in.mpc_update_ok = true;
  double t = 0.0;
  EXPECT_EQ(run(s, in, 2000, t), SafetyAction::kNone);
  EXPECT_EQ(s.eventCount(), 0u);
  EXPECT_FALSE(s.aborted());
}

TEST(SafetySupervisor, TimeLimitedTriggersActAfterTheirTimeAndNotBefore) {
  struct Case {
    const char* name;
    void (*set)(SafetyInputs&);
    double seconds;  // the default limit in time
    SafetyTrigger trigger;
    SafetyAction action;
  };
  const Case cases[] = {
      {"force", [](SafetyInputs& in) { in.force = 55.0; }, 0.3, SafetyTrigger::kForce,
       SafetyAction::kAbort},
      {"force peak", [](SafetyInputs& in) { in.force = 75.0; }, 0.02, SafetyTrigger::kForcePeak,
       SafetyAction::kAbort},
      {"saturation", [](SafetyInputs& in) { in.saturated = true; }, 0.1, SafetyTrigger::kSaturation,
       SafetyAction::kAbort},
      {"door gated", [](SafetyInputs& in) { in.door_gated = true; }, 0.2,
       SafetyTrigger::kDoorInnovation, SafetyAction::kAbort},
      {"filter gated", [](SafetyInputs& in) { in.filter_gated = true; }, 0.2,
       SafetyTrigger::kFilterInnovation, SafetyAction::kAbort},
      {"free arm force", [](SafetyInputs& in) { in.free_force = 25.0; }, 0.3,
       SafetyTrigger::kFreeArmForce, SafetyAction::kAbort},
      {"tracking", [](SafetyInputs& in) { in.tracking_error = 0.2; }, 0.5,
       SafetyTrigger::kTrackingError, SafetyAction::kAbort},
      {"bad readings", [](SafetyInputs& in) { in.reading_ok = false; }, 0.25,
       SafetyTrigger::kBadReadings, SafetyAction::kFallback},
  };
  for (const Case& c : cases) {
    SafetySupervisor s({}, kDt);
    SafetyInputs in;
    c.set(in);
    double t = 0.0;
    const int allowed = static_cast<int>(std::lround(c.seconds / kDt));
    EXPECT_EQ(run(s, in, allowed, t), SafetyAction::kNone) << c.name << ": within the limit";
    EXPECT_EQ(run(s, in, 1, t), c.action) << c.name << ": one tick over";
    ASSERT_EQ(s.eventCount(), 1u) << c.name;
    EXPECT_EQ(s.events()[0].trigger, c.trigger) << c.name;
    EXPECT_EQ(s.events()[0].action, c.action) << c.name;
    EXPECT_NEAR(s.events()[0].time, allowed * kDt, 1e-9) << c.name;
    EXPECT_TRUE(s.aborted()) << c.name;
    EXPECT_EQ(s.reason().trigger, c.trigger) << c.name;
  }
}

TEST(SafetySupervisor, AShortConditionResetsItsCount) {
  SafetySupervisor s({}, kDt);
  SafetyInputs over, clear;
  over.force = 60.0;  // over max_force, under max_force_peak
  double t = 0.0;
  for (int i = 0; i < 5; ++i) {  // 5 x (0.29 s over, 1 tick clear): never 0.3 s in a row
    EXPECT_EQ(run(s, over, 290, t), SafetyAction::kNone);
    EXPECT_EQ(run(s, clear, 1, t), SafetyAction::kNone);
  }
  EXPECT_EQ(s.eventCount(), 0u);
}

TEST(SafetySupervisor, InstantTriggersCarryTheirValueAndLimit) {
  {
    SafetySupervisor s({}, kDt);
    SafetyInputs in;
    in.tilt = 28.0 * kDeg;
    double t = 1.5;
    EXPECT_EQ(run(s, in, 1, t), SafetyAction::kAbort);
    EXPECT_EQ(s.events()[0].trigger, SafetyTrigger::kTilt);
    EXPECT_NEAR(s.events()[0].value, 28.0, 1e-9);
    EXPECT_NEAR(s.events()[0].limit, 27.0, 1e-12);
    EXPECT_NEAR(s.events()[0].time, 1.5, 1e-12);
  }
  {
    SafetySupervisor s({}, kDt);
    SafetyInputs in;
    in.tilt_rate = 120.0 * kDeg;
    double t = 0.0;
    EXPECT_EQ(run(s, in, 1, t), SafetyAction::kAbort);
    EXPECT_EQ(s.events()[0].trigger, SafetyTrigger::kTiltRate);
    EXPECT_NEAR(s.events()[0].value, 120.0, 1e-9);
  }
  {
    SafetySupervisor s({}, kDt);
    SafetyInputs in;
    in.policy_age = 0.1001;
    double t = 0.0;
    EXPECT_EQ(run(s, in, 1, t), SafetyAction::kFallback);
    EXPECT_EQ(s.events()[0].trigger, SafetyTrigger::kPolicyAge);
    EXPECT_NEAR(s.events()[0].value, 0.1001, 1e-12);
  }
  {
    SafetySupervisor s({}, kDt);
    SafetyInputs in;
    in.state_finite = false;
    double t = 0.0;
    EXPECT_EQ(run(s, in, 1, t), SafetyAction::kFallback);
    EXPECT_EQ(s.events()[0].trigger, SafetyTrigger::kNonFinite);
  }
}

TEST(SafetySupervisor, FailedUpdatesHoldThenFallBackAndAPublishedOneClearsThem) {
  SafetySupervisor s({}, kDt);
  SafetyInputs failed, ok, quiet;
  failed.mpc_update_failed = true;
  ok.mpc_update_ok = true;
  double t = 0.0;
  EXPECT_EQ(run(s, failed, 1, t), SafetyAction::kHold);
  EXPECT_EQ(run(s, quiet, 1, t), SafetyAction::kHold) << "until an update succeeds";
  EXPECT_EQ(run(s, ok, 1, t), SafetyAction::kNone) << "hold does not latch";
  EXPECT_EQ(run(s, failed, 19, t), SafetyAction::kHold);
  EXPECT_EQ(run(s, failed, 1, t), SafetyAction::kFallback) << "the 20th in a row";
  EXPECT_EQ(s.events()[0].trigger, SafetyTrigger::kMpcFailures);
  EXPECT_EQ(s.events()[0].value, 20.0);
  EXPECT_EQ(run(s, ok, 100, t), SafetyAction::kFallback) << "fallback latches";
}

TEST(SafetySupervisor, SevererActionsWinAndTheFirstAbortIsTheReason) {
  SafetySupervisor s({}, kDt);
  SafetyInputs in;
  in.tilt = 28.0 * kDeg;
  double t = 0.0;
  EXPECT_EQ(run(s, in, 1, t), SafetyAction::kAbort);
  in.tilt = 0.0;
  EXPECT_EQ(run(s, in, 10, t), SafetyAction::kAbort) << "abort latches";
  in.policy_age = 1.0;
  EXPECT_EQ(run(s, in, 1, t), SafetyAction::kFallback) << "fallback is severer";
  in.fallback_failed = true;
  EXPECT_EQ(run(s, in, 1, t), SafetyAction::kStop);
  EXPECT_EQ(s.reason().trigger, SafetyTrigger::kTilt);
  EXPECT_EQ(s.eventCount(), 3u);
}

TEST(SafetySupervisor, KeepsAtMostKMaxEventsAndCountsTheRest) {
  SafetySupervisor s({}, kDt);
  SafetyInputs over, clear;
  over.mpc_update_failed = false;
  over.tilt = 30.0 * kDeg;
  double t = 0.0;
  for (std::size_t i = 0; i < SafetySupervisor::kMaxEvents + 8; ++i) {
    run(s, over, 1, t);
    run(s, clear, 1, t);
  }
  EXPECT_EQ(s.eventCount(), SafetySupervisor::kMaxEvents);
  EXPECT_EQ(s.eventsSeen(), SafetySupervisor::kMaxEvents + 8);
}

TEST(SafetySupervisor, DisabledSupervisorNeverActs) {
  SafetySettings off;
  off.enabled = false;
  SafetySupervisor s(off, kDt);
  SafetyInputs in;
  in.tilt = 80.0 * kDeg;
  in.state_finite = false;
  double t = 0.0;
  EXPECT_EQ(run(s, in, 10, t), SafetyAction::kNone);
  EXPECT_EQ(s.eventCount(), 0u);
}

TEST(SafetySupervisor, BadSettingsAreRejectedByName) {
  const auto message = [](SafetySettings s) -> std::string {
    try {
      SafetySupervisor sup(s, kDt);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no exception)";
  };
  SafetySettings s;
  s.max_force = -1.0;
  EXPECT_NE(message(s).find("max_force"), std::string::npos) << message(s);
  s = {};
  s.max_policy_age = NAN;
  EXPECT_NE(message(s).find("max_policy_age"), std::string::npos) << message(s);
  s = {};
  s.max_failed_updates = 0;
  EXPECT_NE(message(s).find("max_failed_updates"), std::string::npos) << message(s);
}

}  // namespace
}  // namespace aimpc::control
