// The safety supervisor and the fault injector in closed loop (CI's short subset of `aimpc bench
// faults`): a 100 ms sensor fault is survived with the door opened; an MPC stall beyond the
// policy-age limit hands the robot to the fallback LQR, aborts the task and does not fall; a task
// beyond the robot (a 6 kg payload) is aborted before a fall, with the grasp force bounded; a
// push on the base is recovered from; a push on the free gripper and frozen arm encoders are
// caught by the observer residual and the door EKF's gate.
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>

#include "aimpc/sim/episode.h"
#include "shipped_scenario.h"

namespace aimpc::sim {
namespace {

RunOptions options(const std::string& scenario, const std::string& controller) {
  return testing::shippedScenario(scenario, "sim", controller);
}

struct Outcome {
  RunSummary summary;
  std::string log;
};

Outcome run(const RunOptions& o) {
  std::ostringstream log, timing;
  Outcome out{runEpisode(o, log, timing), log.str()};
  for (const auto& e : out.summary.safety_events)
    std::cout << "  safety event t=" << e.time << " " << e.trigger << " -> " << e.action << " ("
              << e.value << " / " << e.limit << ")\n";
  return out;
}

// The run stayed up and the supervisor aborted it, for `trigger` first.
::testing::AssertionResult abortedBy(const Outcome& r, const std::string& trigger) {
  if (r.summary.fell) return ::testing::AssertionFailure() << "fell: " << r.summary.fault;
  if (!r.summary.safety_aborted)
    return ::testing::AssertionFailure() << "not aborted: " << r.summary.fault;
  if (r.summary.safety_reason.find(trigger) == std::string::npos)
    return ::testing::AssertionFailure() << "aborted for " << r.summary.safety_reason;
  return ::testing::AssertionSuccess();
}

Fault window(FaultKind kind, double start, double duration) {
  Fault f;
  f.kind = kind;
  f.start = start;
  f.duration = duration;
  return f;
}

TEST(SafetyEpisode, ImuDropoutOfOneHundredMillisecondsIsSurvivedAndTheDoorOpens) {
  RunOptions o = options("door_light", "mrac");
  Fault f = window(FaultKind::kDropout, 2.0, 0.1);  // missing values mid-opening
  f.channel = SensorChannel::kImu;
  o.scenario.faults = {f};
  const Outcome r = run(o);
  ASSERT_TRUE(r.summary.succeeded()) << r.summary.fault << r.summary.safety_reason;
  EXPECT_LT(std::abs(r.summary.door_final_error_true_deg), 1.0);
  EXPECT_FALSE(r.summary.safety_aborted);
}

TEST(SafetyEpisode, MpcStallBeyondThePolicyAgeFallsBackAbortsAndDoesNotFall) {
  RunOptions o = options("door_light", "mrac");
  o.scenario.faults = {window(FaultKind::kMpcStall, 2.0, 0.5)};
  o.scenario.duration = 5.0;
  const Outcome r = run(o);
  EXPECT_FALSE(r.summary.fell) << r.summary.fault;
  EXPECT_TRUE(r.summary.safety_aborted);
  EXPECT_FALSE(r.summary.succeeded()) << "an aborted run never reports success";
  ASSERT_FALSE(r.summary.safety_events.empty());
  EXPECT_EQ(r.summary.safety_events[0].trigger, "policy_age");
  EXPECT_EQ(r.summary.safety_events[0].action, "fallback");
  // the stall starts at task time 2.0 (t = 4.0 s); the policy is 0.1 s old about 0.1 s later
  EXPECT_NEAR(r.summary.safety_events[0].time, o.scenario.settle_time + 2.1, 0.01);
  EXPECT_NE(r.summary.safety_reason.find("policy_age"), std::string::npos);
  EXPECT_EQ(r.summary.final_mode, "stop");
  EXPECT_NE(r.log.find(",fallback,stop\n"), std::string::npos) << "the log shows the fallback";
  EXPECT_LT(r.summary.max_tilt_deg, 20.0);
}

TEST(SafetyEpisode, PayloadBeyondTheRobotIsAbortedBeforeAFall) {
  RunOptions o = options("lift", "mrac");
  o.scenario.payload_mass = 6.0;
  const Outcome r = run(o);
  EXPECT_FALSE(r.summary.fell) << r.summary.fault;
  EXPECT_TRUE(r.summary.safety_aborted);
  EXPECT_FALSE(r.summary.succeeded());
  EXPECT_EQ(r.summary.final_mode, "stop");
}

TEST(SafetyEpisode, PushOnTheBaseIsRecoveredFrom) {
  RunOptions o = options("balance", "none");
  Fault push = window(FaultKind::kPush, 1.0, 0.2);
  push.target = PushTarget::kBase;
  push.force = Eigen::Vector3d(60.0, 0.0, 0.0);  // 12 N s
  o.scenario.faults = {push};
  o.scenario.duration = 4.0;
  const Outcome r = run(o);
  ASSERT_TRUE(r.summary.succeeded()) << r.summary.fault << r.summary.safety_reason;
  EXPECT_GT(r.summary.max_tilt_deg, 1.0) << "the push tilted the robot";
}

// The arm is free during the approach to a low handle: a push on the gripper there shows in
// the momentum observer's residual as a force at a free gripper, an unplanned contact, and the
// task is aborted before the grasp.
TEST(SafetyEpisode, GripperPushedDuringTheApproachIsAbortedAsAnUnplannedContact) {
  RunOptions o = options("door_light", "mrac");
  o.scenario.door_overrides.handle_height = 0.96;
  o.scenario.door_handle_height = 0.96;
  Fault push = window(FaultKind::kPush, 0.5, 0.6);  // task time: during the 2 s approach
  push.target = PushTarget::kGripper;
  push.force = Eigen::Vector3d(0.0, 0.0, -25.0);
  o.scenario.faults = {push};
  o.scenario.duration = 4.0;
  const Outcome r = run(o);
  ASSERT_TRUE(abortedBy(r, "free_arm_force"));
  // 0.3 s over 20 N after the push began (the observer's lag adds a few ms)
  EXPECT_GT(r.summary.safety_events[0].time, o.scenario.settle_time + 0.8);
  EXPECT_LT(r.summary.safety_events[0].time, o.scenario.settle_time + 0.9);
  EXPECT_EQ(r.log.find(",grasp,"), std::string::npos) << "the gripper never closed";
}

// Arm encoders with a bias step mid-opening (0.1 rad on every joint): the measured grasp point
// leaves the door's arc for good, the door EKF's gate rejects it in a row, and the supervisor
// aborts: the gripper lets go and the robot balances.
TEST(SafetyEpisode, ArmEncoderBiasIsGatedByTheDoorEkfAndTheTaskAborted) {
  RunOptions o = options("door_light", "mrac");
  Fault f = window(FaultKind::kBias, 2.0, 3.0);
  f.channel = SensorChannel::kArmEncoders;
  f.magnitude = 0.1;
  o.scenario.faults = {f};
  o.scenario.duration = 5.0;
  const Outcome r = run(o);
  ASSERT_TRUE(abortedBy(r, "door_innovation"));
  EXPECT_NEAR(r.summary.safety_events[0].time, o.scenario.settle_time + 2.2, 0.01);
}

// A robot that falls while settling reports the fall's tilt (not 0: the task metrics had not
// started).
TEST(SafetyEpisode, FallWhileSettlingReportsItsTilt) {
  RunOptions o = options("balance", "none");
  o.scenario.initial_pose["base_pitch"] = 0.6;  // 34 deg: beyond the 30 deg fall limit at once
  const Outcome r = run(o);
  EXPECT_TRUE(r.summary.fell);
  EXPECT_LT(r.summary.sim_time, o.scenario.settle_time);
  EXPECT_GT(r.summary.max_tilt_deg, 30.0);
}

}  // namespace
}  // namespace aimpc::sim
