// The MPC balancing, driving and reaching with the truth model in MuJoCo (synchronous mode),
// in the `sim` and `hardware` profiles, with the acceptance figures; reproducibility.
#include "aimpc/sim/episode.h"
#include "aimpc/sim/recorder.h"
#include "aimpc/sim/world.h"
#include "shipped_scenario.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "aimpc/config/controller_settings.h"
#include "aimpc/config/mpc_settings.h"
#include "aimpc/config/robot_spec.h"
#include "aimpc/config/scenario.h"

namespace aimpc::sim {
namespace {

// The shipped scenario on its robot, with the interaction controller `controller` (pd, miac,
// mrac or none).
RunOptions options(const std::string& scenario, const std::string& profile,
                   const std::string& controller = "none", unsigned seed = 1) {
  return testing::shippedScenario(scenario, profile, controller, seed);
}

RunSummary run(const RunOptions& o) {
  std::ostringstream log, timing;
  const RunSummary r = runEpisode(o, log, timing);
  std::cout << summaryJson(o, r);
  return r;
}

class Episode : public ::testing::TestWithParam<const char*> {};

TEST_P(Episode, BalanceHoldsPositionUpright) {
  const RunSummary r = run(options("balance", GetParam()));
  ASSERT_TRUE(r.succeeded()) << r.fault;
  EXPECT_TRUE(r.sim_warnings.empty());
  EXPECT_LT(r.max_tilt_deg, 2.0);
  EXPECT_LT(r.drift, 0.01);
  EXPECT_NEAR(r.sim_time, 24.0, 1e-9);
}

TEST_P(Episode, DriveMovesOneMetreAndStops) {
  const RunSummary r = run(options("drive", GetParam()));
  ASSERT_TRUE(r.succeeded()) << r.fault;
  EXPECT_LT(r.final_error, 0.02);
  EXPECT_LT(r.overshoot, 0.10);
  EXPECT_GT(r.drift, 0.9);  // it really drove
}

TEST_P(Episode, ReachTracksTheLine) {
  const RunSummary r = run(options("reach", GetParam()));
  ASSERT_TRUE(r.succeeded()) << r.fault;
  EXPECT_LT(r.ee_rmse, 0.01);
  EXPECT_GT(r.ee_rmse, 0.0);  // the metric was collected
}

INSTANTIATE_TEST_SUITE_P(Profiles, Episode, ::testing::Values("sim", "hardware"),
                         [](const auto& info) { return std::string(info.param); });

TEST(EpisodeDeterminism, SameSeedGivesByteIdenticalLog) {
  RunOptions o = options("drive", "hardware", "none", 7);
  o.scenario.duration = 1.0;
  std::ostringstream a, b, c, ta, tb, tc;
  runEpisode(o, a, ta);
  runEpisode(o, b, tb);
  EXPECT_GT(a.str().size(), 1000u);
  EXPECT_EQ(a.str(), b.str());
  o.seed = 8;
  runEpisode(o, c, tc);
  EXPECT_NE(a.str(), c.str());  // the noise does depend on the seed
}

TEST(EpisodeFaults, AFallEndsTheRunAndKeepsTheLog) {
  RunOptions o = options("balance", "sim");
  o.scenario.duration = 2.0;
  o.scenario.settle_time = 0.0;
  o.scenario.initial_pose["base_pitch"] =
      0.3;  // 17 deg: recoverable, but beyond the 10 deg limit below
  o.scenario.fall_tilt_deg = 10.0;
  std::ostringstream log, timing;
  const RunSummary r = runEpisode(o, log, timing);
  ASSERT_TRUE(r.fell);
  EXPECT_FALSE(r.succeeded());
  EXPECT_LT(r.sim_time, 0.01);
  EXPECT_NE(r.fault.find("fell over"), std::string::npos) << r.fault;
  EXPECT_NE(log.str().find('\n'), std::string::npos);  // what was logged is kept
}

}  // namespace
}  // namespace aimpc::sim

namespace aimpc::sim {
namespace {

// A known constant force at the gripper, applied by the truth world, is recovered by the
// momentum observer (measured torques) plus the augmented Jacobian while the robot balances.
TEST(ForceEstimate, RecoversAConstantForceAtTheGripper) {
  RunOptions o = options("balance", "sim");
  o.scenario.initial_pose = {{"shoulder_yaw", 0.0},
                             {"shoulder_pitch", 0.3},
                             {"elbow", 0.6}};  // away from the arm's singularity
  o.scenario.duration = 4.0;
  o.scenario.settle_time = 2.0;
  o.scenario.disturbance_force = Eigen::Vector3d(6.0, -3.0, -8.0);
  o.scenario.disturbance_start = 0.0;
  const RunSummary r = run(o);
  ASSERT_TRUE(r.succeeded()) << r.fault;
  EXPECT_EQ(r.ee_force_applied, o.scenario.disturbance_force);
  const double err = (r.ee_force_estimate - r.ee_force_applied).norm();
  EXPECT_LT(err, 0.02 * r.ee_force_applied.norm())
      << "estimate " << r.ee_force_estimate.transpose();
}

}  // namespace
}  // namespace aimpc::sim

namespace aimpc::sim {
namespace {

// Sign and value of the MIAC identification: a 2 kg payload held rigidly at the gripper (in the
// truth model only) is identified as f_s = +19.6 N (the force the robot applies, upwards along
// v = up), and with the estimate in its model the MPC holds the grasp point up, where the
// payload-unaware MPC lets it sag.
TEST(Miac, IdentifiesAHeldPayloadWithTheRightSign) {
  RunOptions o = options("balance", "sim", "miac");
  o.scenario.initial_pose = {{"shoulder_yaw", 0.0}, {"shoulder_pitch", 0.3}, {"elbow", 0.6}};
  o.scenario.duration = 6.0;
  o.scenario.settle_time = 0.0;
  o.scenario.offset_observer_gain = 0.0;  // the payload is the environment, not a model error
  o.scenario.payload_mass = 2.0;
  o.scenario.interaction_direction = Eigen::Vector3d::UnitZ();
  const RunSummary r = run(o);
  ASSERT_TRUE(r.succeeded()) << r.fault;
  EXPECT_NEAR(r.environment.static_force, 2.0 * 9.81, 0.5);
  EXPECT_NEAR(r.ee_force_estimate.z(), -2.0 * 9.81, 0.5);  // on the robot: downwards
}

}  // namespace
}  // namespace aimpc::sim

namespace aimpc::sim {
namespace {

// The push comparison: the cart of models/truth/push.xml (mass, rail damping and Coulomb
// friction unknown to every controller) pushed 0.5 m through the connect grasp along its
// time-optimal profile. Every controller keeps the robot balanced; MIAC and MRAC track the grasp
// point at least 3 times better (RMSE) than the PD baseline, in both profiles.
RunSummary push(const std::string& profile, const std::string& controller) {
  return run(options("push", profile, controller));
}

class Push : public ::testing::TestWithParam<const char*> {};

// PD is stiff along the push (300 N/m tangential, pd.yaml); the adaptive controllers model the
// cart and track at least twice as well.
TEST_P(Push, AdaptiveControllersTrackTwiceAsWellAsPd) {
  const RunSummary pd = push(GetParam(), "pd");
  const RunSummary miac = push(GetParam(), "miac");
  const RunSummary mrac = push(GetParam(), "mrac");
  for (const RunSummary* r : {&pd, &miac, &mrac}) {
    ASSERT_TRUE(r->succeeded()) << r->fault;
    EXPECT_LT(r->max_tilt_deg, 10.0);
    EXPECT_GT(r->ee_rmse, 0.0);
  }
  EXPECT_GT(pd.ee_rmse, 2.0 * miac.ee_rmse) << pd.ee_rmse << " vs " << miac.ee_rmse;
  EXPECT_GT(pd.ee_rmse, 2.0 * mrac.ee_rmse) << pd.ee_rmse << " vs " << mrac.ee_rmse;
  // MIAC has identified a load along the rail (2 kg cart, 10 N s/m, 3 N friction).
  EXPECT_GT(miac.environment.damping, 5.0);
  EXPECT_LT(miac.environment.damping, 30.0);
}

INSTANTIATE_TEST_SUITE_P(Profiles, Push, ::testing::Values("sim", "hardware"),
                         [](const auto& info) { return std::string(info.param); });

// Why the scenario gives the MPC the rail's guide: without it the MPC leans on the handle, the
// rail carries the robot's weight and the PD-controlled push falls over. The safety supervisor
// sees it coming and aborts the task before the fall (here too late to save the robot: after
// the release the MPC fails and the fallback LQR does not recover from beyond 20 deg).
TEST(PushWithoutGuide, PdFallsAndTheSupervisorAbortsFirst) {
  RunOptions o = options("push", "sim", "pd");
  o.scenario.guide_mass = o.scenario.guide_stiffness = o.scenario.guide_damping = 0.0;
  const RunSummary supervised = run(o);
  EXPECT_TRUE(supervised.safety_aborted);
  EXPECT_FALSE(supervised.succeeded());
  ASSERT_FALSE(supervised.safety_events.empty());
  EXPECT_EQ(supervised.safety_events[0].action, "abort");
  // about 0.11 s before the fall (the tilt rate's abort; how long before depends on the plan's
  // discretization in this falling run)
  EXPECT_LT(supervised.safety_events[0].time, supervised.sim_time - 0.05) << "before the fall";
  o.scenario.safety.enabled = false;
  const RunSummary r = run(o);
  EXPECT_TRUE(r.fell);
  EXPECT_TRUE(r.safety_events.empty());
}

}  // namespace
}  // namespace aimpc::sim

namespace aimpc::sim {
namespace {

// The light door (issue 6, the short CI version: sim profile, PD and MRAC): the door EKF and the
// re-planned time-optimal profile open it to 70 deg without a fall or a frame contact; MRAC
// tracks the door angle at least twice as well as the PD baseline and ends within 1 deg.
RunSummary door(const std::string& scenario, const std::string& controller) {
  return run(options(scenario, "sim", controller));
}

TEST(Door, LightDoorOpensWithMracTwiceAsWellAsPd) {
  const RunSummary pd = door("door_light", "pd"), mrac = door("door_light", "mrac");
  for (const RunSummary* r : {&pd, &mrac}) {
    ASSERT_TRUE(r->succeeded()) << r->fault;
    EXPECT_FALSE(r->frame_contact);
    EXPECT_GT(r->door_rmse_estimated_deg, 0.0);
  }
  EXPECT_LT(std::abs(mrac.door_final_error_true_deg), 1.0);
  EXPECT_LT(mrac.door_rmse_true_deg, 1.5);  // the goal for the light door
  EXPECT_GT(pd.door_rmse_estimated_deg, 2.0 * mrac.door_rmse_estimated_deg);
  // the light door needs 10-15 N at the handle (models/truth/door.xml)
  EXPECT_GT(mrac.grasp_force_mean, 8.0);
  EXPECT_LT(mrac.grasp_force_mean, 20.0);
}

// Door pose and hinge side are task inputs (issue 11): the truth door turned by +25 deg (hinge
// left), by -25 deg with the hinge on the right, and right-hinged square; the robot knows only
// the hinge side and a nominal radius, the EKF takes the opening direction from the first 4 cm
// of motion. MRAC opens each to 70 deg within 1 deg, and the EKF finds the yaw within 1 deg.
TEST(Door, TurnedAndRightHingedDoorsOpenFromARoughPrior) {
  for (const auto& [side, yaw_deg] :
       std::vector<std::pair<int, double>>{{1, 25.0}, {-1, -25.0}, {-1, 0.0}}) {
    RunOptions o = options("door_light", "sim", "mrac");
    o.scenario.door_overrides.hinge_side = side;
    o.scenario.door_overrides.yaw = yaw_deg * M_PI / 180.0;
    o.scenario.door_hinge_side = side;
    const RunSummary r = run(o);
    const std::string what = "side " + std::to_string(side) + " yaw " + std::to_string(yaw_deg);
    ASSERT_TRUE(r.succeeded()) << what << ": " << r.fault;
    EXPECT_FALSE(r.frame_contact) << what;
    EXPECT_LT(std::abs(r.door_final_error_true_deg), 1.0) << what;
    EXPECT_LT(r.door_rmse_true_deg, 1.5) << what;
    EXPECT_NEAR(r.door_yaw_estimated_deg, yaw_deg, 1.0) << what;
  }
}

// The handle 0.2 m below the gripper's start (door.scene.handle_height): told the height, the
// task approaches it with the gripper open, grasps at the end of the approach (the logged
// grasp point is at the handle when the robot first interacts) and opens the door as the
// nominal one; not told, the gripper closes on air and the run ends with a fault naming the
// miss and both heights.
TEST(Door, HandleAtAnotherHeightIsApproachedThenOpened) {
  RunOptions o = options("door_light", "sim", "mrac");
  o.scenario.door_overrides.handle_height = 0.96;
  o.scenario.door_handle_height = 0.96;
  o.scenario.duration += o.scenario.door_approach_time;
  std::ostringstream log, timing;
  const RunSummary r = runEpisode(o, log, timing);
  ASSERT_TRUE(r.succeeded()) << r.fault;
  EXPECT_LT(std::abs(r.door_final_error_true_deg), 1.0);
  EXPECT_LT(r.door_rmse_true_deg, 1.5);
  EXPECT_GT(r.door_max_angle_deg, 69.0);

  std::istringstream in(log.str());
  std::string header, line;
  std::getline(in, header);
  const auto column = [&](const std::string& name) {
    int i = 0;
    for (std::size_t a = 0, b; a <= header.size(); a = b + 1, ++i) {
      b = std::min(header.find(',', a), header.size());
      if (header.substr(a, b - a) == name) return i;
    }
    return -1;
  };
  const int ee_z = column("ee_z_m"), mode = column("mode");
  ASSERT_GE(ee_z, 0);
  double z_start = NAN, z_grasp = NAN;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
      b = std::min(line.find(',', a), line.size());
      f.push_back(line.substr(a, b - a));
    }
    if (f[mode] == "approach" && std::isnan(z_start)) z_start = std::stod(f[ee_z]);
    if (f[mode] == "interact") {
      z_grasp = std::stod(f[ee_z]);
      break;
    }
  }
  EXPECT_NEAR(z_start, 1.16, 0.02) << "the approach starts at the gripper's height";
  EXPECT_NEAR(z_grasp, 0.96, kHandleCaptureRadius) << "and grasps at the handle's";

  o.scenario.door_handle_height = std::numeric_limits<double>::quiet_NaN();
  const RunSummary missed = run(o);
  EXPECT_FALSE(missed.succeeded());
  EXPECT_NE(missed.fault.find("grasp missed"), std::string::npos) << missed.fault;
  EXPECT_NE(missed.fault.find("0.960 m"), std::string::npos) << missed.fault;
  EXPECT_LT(missed.sim_time, o.scenario.settle_time + 0.01) << "it ends at the grasp";
}

}  // namespace
}  // namespace aimpc::sim

namespace aimpc::sim {
namespace {

// The lift (issue 6, CI version: sim profile): a 2 kg payload unknown to every controller is
// grasped at task start and raised 0.3 m. The PD baseline ends with a sag at least 3 times
// MRAC's final height error; MRAC tracks the height within 1 cm RMSE.
TEST(Lift, MracHoldsTheUnknownPayloadWherePdSags) {
  const auto lift = [](const std::string& controller) {
    return run(options("lift", "sim", controller));
  };
  const RunSummary pd = lift("pd"), mrac = lift("mrac");
  ASSERT_TRUE(pd.succeeded()) << pd.fault;
  ASSERT_TRUE(mrac.succeeded()) << mrac.fault;
  EXPECT_GT(pd.lift_final_error, 0.01);  // the payload pulls the grasp point below its reference
  EXPECT_GT(std::abs(pd.lift_final_error), 3.0 * std::abs(mrac.lift_final_error));
  EXPECT_LT(mrac.lift_rmse, 0.01);
  EXPECT_GT(mrac.lift_rmse, 0.0);
}

}  // namespace
}  // namespace aimpc::sim

namespace aimpc::sim {
namespace {

// The second robot (models/robots/arm4.yaml, a fixed-base 4-joint arm): the same controller
// and scenarios format, another robot description. Its reach tracks the line; its push moves
// the unknown cart 0.15 m with PD, MIAC and MRAC, and MIAC identifies the cart (2 kg, 10 N s/m).
TEST(Arm4, ReachTracksTheLine) {
  const RunOptions o = options("arm4_reach", "sim");
  ASSERT_EQ(o.robot.name, "arm4");
  const RunSummary r = run(o);
  ASSERT_TRUE(r.succeeded()) << r.fault;
  EXPECT_EQ(r.max_tilt_deg, 0.0) << "no base, no tilt";
  EXPECT_GT(r.ee_rmse, 0.0);
  EXPECT_LT(r.ee_rmse, 0.015);
  EXPECT_EQ(r.final_mode, "hold");
}

TEST(Arm4, PushMovesTheCartWithEveryController) {
  for (const char* c : {"pd", "miac", "mrac"}) {
    RunOptions o = options("arm4_push", "sim", c);
    std::ostringstream log, timing;
    const RunSummary r = runEpisode(o, log, timing);
    ASSERT_TRUE(r.succeeded()) << c << ": " << r.fault;
    EXPECT_GT(r.ee_rmse, 0.0) << c;
    EXPECT_LT(r.ee_rmse, 0.015) << c;
    EXPECT_GT(r.grasp_force_mean, 1.0) << c << ": the grasp pushed the cart";
    if (std::string(c) == "miac") {
      EXPECT_GT(r.environment.damping, 5.0);
      EXPECT_LT(r.environment.damping, 20.0);
      EXPECT_GT(r.environment.mass, 1.0);
      EXPECT_LT(r.environment.mass, 4.0);
    }
  }
}

// Every log row carries the controller's mode: a push goes balance -> grasp -> interact.
TEST(EpisodeLog, EveryRowCarriesTheControllersMode) {
  RunOptions o = options("arm4_push", "sim", "mrac");
  o.scenario.duration = 0.5;
  std::ostringstream log, timing;
  ASSERT_TRUE(runEpisode(o, log, timing).succeeded());
  std::istringstream in(log.str());
  std::string header, line;
  std::getline(in, header);
  ASSERT_EQ(header.substr(header.rfind(',') + 1), "mode");
  std::set<std::string> modes;
  while (std::getline(in, line))
    modes.insert(line.substr(line.rfind(',') + 1));
  EXPECT_EQ(modes, (std::set<std::string>{"balance", "grasp", "interact"}));
}

}  // namespace
// An observer's World::setPerturbation (the viewer's mouse push) acts in the world: 80 N on
// the base for 0.2 s of task time tilts the robot and drives it off its spot; the same run
// without it stays near its start. The observer's tick sees the task time.
TEST(EpisodeObservers, APerturbationFromAnObserverPushesTheRobot) {
  struct Push : EpisodeObserver {
    int body = -1;
    long ticks = 0;
    void tick(const EpisodeTick& tick, World& world, const control::WholeBodyController&) override {
      ++ticks;
      if (body < 0) body = mj_name2id(world.model(), mjOBJ_BODY, "base");
      const bool on = tick.task_time >= 0.5 && tick.task_time < 0.7;
      world.setPerturbation(body, Eigen::Vector3d(on ? 80.0 : 0.0, 0.0, 0.0),
                            Eigen::Vector3d::Zero());
    }
  };
  RunOptions o = options("balance", "sim");
  o.scenario.duration = 2.0;
  std::ostringstream log, timing;
  const RunSummary calm = runEpisode(o, log, timing);
  Push push;
  o.observers = {&push};
  const RunSummary pushed = runEpisode(o, log, timing);
  ASSERT_TRUE(calm.succeeded() && pushed.succeeded()) << pushed.fault;
  EXPECT_GT(push.body, 0);
  EXPECT_GT(push.ticks, 2000);  // every tick of the 2 s task and the settling
  EXPECT_GT(pushed.max_tilt_deg, calm.max_tilt_deg + 2.0);
  EXPECT_GT(pushed.drift, calm.drift + 0.05);
}

}  // namespace aimpc::sim
