// FaultInjector (sim/fault_injector.h): each sensor fault changes its channel only, only inside
// its window, as documented (held, missing, frozen, offset, noisy); actuator faults scale, zero
// or limit the torques of the named input; pushes and MPC faults follow their windows; a bad
// input name is rejected naming the fault. No MuJoCo run: readings are made by hand.
#include "aimpc/sim/fault_injector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "aimpc/config/fault_settings.h"
#include "allocation_counter.h"
#include "ballbot_fixture.h"

namespace aimpc::sim {
namespace {

control::SensorReadings readingsAt(double k) {  // distinct, finite values that change with k
  control::SensorReadings r = control::makeSensorReadings(3, 6);
  r.joint_position.setConstant(0.1 * k);
  r.joint_velocity.setConstant(0.2 * k);
  r.wheel_angle.setConstant(0.3 * k);
  r.wheel_rate.setConstant(0.4 * k);
  r.imu_angular_velocity.setConstant(0.5 * k);
  r.joint_torque.setConstant(0.6 * k);
  return r;
}

Fault fault(FaultKind kind, SensorChannel channel, double magnitude = 0.0) {
  Fault f;
  f.kind = kind;
  f.channel = channel;
  f.start = 0.010;
  f.duration = 0.005;
  f.magnitude = magnitude;
  return f;
}

// Feeds ticks k = 0..19 at tau = k ms and returns the readings at tick `at`.
control::SensorReadings corruptedAt(FaultInjector& fi, int at) {
  control::SensorReadings out;
  for (int k = 0; k < 20; ++k) {
    control::SensorReadings r = readingsAt(k);
    fi.corruptReadings(0.001 * k, r);
    if (k == at) out = r;
  }
  return out;
}

TEST(FaultInjector, SensorFaultsActOnTheirChannelInsideTheirWindowOnly) {
  testing::PlanningModel pm;
  using K = FaultKind;
  using C = SensorChannel;
  {  // NaN on the IMU: orientation and rate missing, the encoders untouched
    FaultInjector fi({fault(K::kNan, C::kImu)}, pm.robot, 1);
    const control::SensorReadings in = corruptedAt(fi, 12);
    EXPECT_TRUE(std::isnan(in.imu_angular_velocity.x()));
    EXPECT_TRUE(std::isnan(in.imu_orientation.w()));
    EXPECT_DOUBLE_EQ(in.joint_position[0], 0.1 * 12);
    EXPECT_DOUBLE_EQ(in.wheel_rate[0], 0.4 * 12);
    FaultInjector fi2({fault(K::kNan, C::kImu)}, pm.robot, 1);
    EXPECT_DOUBLE_EQ(corruptedAt(fi2, 9).imu_angular_velocity.x(), 0.5 * 9) << "before";
    FaultInjector fi3({fault(K::kNan, C::kImu)}, pm.robot, 1);
    EXPECT_DOUBLE_EQ(corruptedAt(fi3, 15).imu_angular_velocity.x(), 0.5 * 15) << "after";
  }
  {  // dropout_hold: the value of the tick before the window (9), through the window
    FaultInjector fi({fault(K::kDropoutHold, C::kArmEncoders)}, pm.robot, 1);
    EXPECT_DOUBLE_EQ(corruptedAt(fi, 13).joint_position[1], 0.1 * 9);
  }
  {  // frozen: the value at the window's first tick (10)
    FaultInjector fi({fault(K::kFrozen, C::kWheelEncoders)}, pm.robot, 1);
    const control::SensorReadings in = corruptedAt(fi, 14);
    EXPECT_DOUBLE_EQ(in.wheel_angle[2], 0.3 * 10);
    EXPECT_DOUBLE_EQ(in.wheel_rate[2], 0.4 * 10);
    EXPECT_DOUBLE_EQ(in.joint_position[0], 0.1 * 14) << "other channels live";
  }
  {  // bias on the torque sensors
    FaultInjector fi({fault(K::kBias, C::kTorqueSensors, 2.5)}, pm.robot, 1);
    EXPECT_DOUBLE_EQ(corruptedAt(fi, 11).joint_torque[4], 0.6 * 11 + 2.5);
  }
  {  // a spike on the IMU turns the orientation by magnitude about x
    FaultInjector fi({fault(K::kSpike, C::kImu, 0.2)}, pm.robot, 1);
    const control::SensorReadings in = corruptedAt(fi, 10);
    EXPECT_NEAR(Eigen::AngleAxisd(in.imu_orientation).angle(), 0.2, 1e-12);
  }
  {  // noise: changes the values, seeded (same seed, same draws)
    FaultInjector a({fault(K::kNoise, C::kArmEncoders, 0.01)}, pm.robot, 3);
    FaultInjector b({fault(K::kNoise, C::kArmEncoders, 0.01)}, pm.robot, 3);
    const double va = corruptedAt(a, 12).joint_velocity[0];
    EXPECT_NE(va, 0.2 * 12);
    EXPECT_LT(std::abs(va - 0.2 * 12), 0.06);
    EXPECT_EQ(va, corruptedAt(b, 12).joint_velocity[0]);
  }
}

TEST(FaultInjector, ActuatorFaultsChangeTheNamedInput) {
  testing::PlanningModel pm;
  const std::string elbow = pm.robot.input(pm.robot.nu() - 1).name;
  Fault weak;
  weak.kind = FaultKind::kWeakMotor;
  weak.input = elbow;
  weak.scale = 0.25;
  weak.duration = 1.0;
  Fault sat;
  sat.kind = FaultKind::kSaturation;
  sat.input = "all";
  sat.limit = 1.5;
  sat.start = 2.0;
  sat.duration = 1.0;
  const FaultInjector fi({weak, sat}, pm.robot, 1);
  Eigen::VectorXd u = Eigen::VectorXd::Constant(pm.robot.nu(), 4.0);
  fi.corruptTorques(0.5, u);
  EXPECT_DOUBLE_EQ(u[pm.robot.nu() - 1], 1.0);
  EXPECT_DOUBLE_EQ(u[0], 4.0);
  u.setConstant(-4.0);
  fi.corruptTorques(2.5, u);
  EXPECT_EQ(u, Eigen::VectorXd::Constant(pm.robot.nu(), -1.5));
  Fault dead = weak;
  dead.kind = FaultKind::kDeadMotor;
  const FaultInjector fd({dead}, pm.robot, 1);
  u.setConstant(3.0);
  fd.corruptTorques(0.1, u);
  EXPECT_EQ(u[pm.robot.nu() - 1], 0.0);
}

TEST(FaultInjector, PushesAndMpcFaultsFollowTheirWindows) {
  testing::PlanningModel pm;
  Fault push;
  push.kind = FaultKind::kPush;
  push.target = PushTarget::kBase;
  push.force = Eigen::Vector3d(30.0, 0.0, 0.0);
  push.start = 1.0;
  push.duration = 0.2;
  Fault stall;
  stall.kind = FaultKind::kMpcStall;
  stall.start = 3.0;
  stall.duration = 0.1;
  Fault fail = stall;
  fail.kind = FaultKind::kMpcFailure;
  fail.start = 3.05;
  const FaultInjector fi({push, stall, fail}, pm.robot, 1);
  EXPECT_EQ(fi.basePush(1.1), push.force);
  EXPECT_EQ(fi.basePush(1.2), Eigen::Vector3d::Zero()) << "the window is [start, start + d)";
  EXPECT_EQ(fi.gripperPush(1.1), Eigen::Vector3d::Zero());
  EXPECT_EQ(fi.mpcFault(2.99), control::MpcFault::kNone);
  EXPECT_EQ(fi.mpcFault(3.01), control::MpcFault::kStall);
  EXPECT_EQ(fi.mpcFault(3.06), control::MpcFault::kFail) << "failure wins";
}

TEST(FaultInjector, UnknownInputIsRejectedNamingTheFault) {
  testing::PlanningModel pm;
  Fault f;
  f.kind = FaultKind::kDeadMotor;
  f.input = "knee";
  f.duration = 1.0;
  Fault fine;
  fine.duration = 0.1;
  try {
    FaultInjector fi({fine, f}, pm.robot, 1);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("faults[1] (dead_motor)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("knee"), std::string::npos) << e.what();
  }
}

TEST(FaultInjector, CorruptingReadingsDoesNotAllocateAfterTheFirstTick) {
  testing::PlanningModel pm;
  FaultInjector fi({fault(FaultKind::kDropoutHold, SensorChannel::kImu),
                    fault(FaultKind::kNoise, SensorChannel::kArmEncoders, 0.1)},
                   pm.robot, 1);
  control::SensorReadings r = readingsAt(1);
  fi.corruptReadings(0.0, r);
  const testing::AllocationScope scope;
  for (int k = 1; k < 30; ++k) {
    r.joint_position.setConstant(k);
    fi.corruptReadings(0.001 * k, r);
  }
  EXPECT_EQ(scope.count(), 0u);
}

TEST(FaultSettings, FaultsSectionIsStrictAndNamesTheKey) {
  const auto error = [](const std::string& yaml) {
    try {
      config::readFaults(config::loadYamlString(yaml, "s.yaml").root());
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  const auto faults = config::readFaults(
      config::loadYamlString("faults:\n  - {kind: bias, channel: imu, start: 1, duration: 0.1, "
                             "magnitude: 0.05}\n  - {kind: push, target: gripper, force: [0, 0, "
                             "-20], start: 2, duration: 0.5}\n",
                             "s.yaml")
          .root());
  ASSERT_EQ(faults.size(), 2u);
  EXPECT_EQ(faults[0].kind, FaultKind::kBias);
  EXPECT_EQ(faults[0].channel, SensorChannel::kImu);
  EXPECT_DOUBLE_EQ(faults[0].magnitude, 0.05);
  EXPECT_EQ(faults[1].target, PushTarget::kGripper);
  EXPECT_DOUBLE_EQ(faults[1].force.z(), -20.0);
  EXPECT_NE(error("faults:\n  - {kind: nan, channel: imu, start: 1, duration: 0.1, scale: 2}\n")
                .find("faults[0].scale"),
            std::string::npos);
  EXPECT_NE(error("faults:\n  - {kind: nan, channel: lidar, start: 1, duration: 0.1}\n")
                .find("faults[0].channel"),
            std::string::npos);
  EXPECT_NE(error("faults:\n  - {kind: stall, start: 1, duration: 0.1}\n").find("faults[0].kind"),
            std::string::npos);
  EXPECT_NE(
      error("faults:\n  - {kind: mpc_stall, start: 1, duration: 0}\n").find("faults[0].duration"),
      std::string::npos);
}

}  // namespace
}  // namespace aimpc::sim
