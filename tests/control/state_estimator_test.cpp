// control::StateEstimator against the MuJoCo truth: readings synthesized by sim::SensorModel
// from models/truth/ballbot.xml, the estimate compared with sim::BallbotTruthState::read (the
// truth planning state). Static no-slip states, a kinematic 1 m trajectory (noise-free and with
// the hardware wheel-encoder and IMU noise), non-finite readings, no allocation, and a robot
// without omniwheels.
#include "aimpc/control/state_estimator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "aimpc/model/euler_zyx.h"
#include "aimpc/sim/ballbot_state.h"
#include "aimpc/sim/sensor_model.h"
#include "allocation_counter.h"
#include "ballbot_fixture.h"
#include "random_robot.h"

namespace aimpc::control {
namespace {

using testing::PlanningModel;
using testing::RandomState;

// The shipped truth and planning models, the truth state accessor and a truth mjData.
struct TruthSetup {
  PlanningModel p;
  sim::MjModelPtr truth = sim::loadModel(sim::truthModelPath());
  sim::MjDataPtr d = sim::makeData(truth.get());
  sim::BallbotTruthState state{truth.get(), p.robot};
  int nv = p.robot.nv();
  const model::OmniwheelDescription& w = p.robot.omniwheels();
};

// r_w sqrt(2/3) / cos(a): ball-centre noise per horizontal axis per unit wheel noise [m/rad]
// (sim_profile.h), from the model's geometry.
double wheelNoiseFactor(const model::RobotModel& robot) {
  const auto& w = robot.omniwheels();
  return w.wheel_radius * std::sqrt(2.0 / 3.0) / std::cos(w.zenith);
}

TEST(StateEstimator, NonBaseJointDofsAreTheArm) {
  TruthSetup s;
  const std::vector<int> expected{s.p.robot.dofIndex("shoulder_yaw"),
                                  s.p.robot.dofIndex("shoulder_pitch"),
                                  s.p.robot.dofIndex("elbow")};
  EXPECT_EQ(nonBaseJointDofs(s.p.robot), expected);
  EXPECT_EQ(StateEstimator(s.p.robot).jointDofs(), expected);
}

TEST(StateEstimator, EqualsTheTruthStateAtRandomNoSlipStates) {
  TruthSetup s;
  RandomState rs(11);
  const sim::SensorModel sensors_template(s.truth.get(), s.p.robot, sim::simProfile("sim"), 1);
  for (int trial = 0; trial < 30; ++trial) {
    Eigen::VectorXd x(2 * s.nv);
    x << rs.q(s.p.robot), rs.v(s.p.robot);
    s.state.write(s.truth.get(), s.d.get(), x);
    Eigen::VectorXd x_truth(2 * s.nv);
    s.state.read(s.truth.get(), s.d.get(), x_truth);
    sim::SensorModel sensors = sensors_template;
    sensors.reset(s.d.get());
    SensorReadings r = sensors.makeReadings();
    sensors.sense(s.truth.get(), s.d.get(), 0.0, Eigen::VectorXd::Zero(s.p.robot.nu()), r);
    StateEstimator est(s.p.robot);
    const Eigen::Vector2d ball(x_truth[s.w.dof_x], x_truth[s.w.dof_y]);
    est.reset(ball, r);
    for (int pass = 0; pass < 2; ++pass) {  // the reset estimate, then one update (no motion)
      if (pass == 1) {
        ASSERT_TRUE(est.update(r));
      }
      const Eigen::VectorXd& xe = est.state();
      ASSERT_EQ(xe.size(), 2 * s.nv);
      for (int i = 0; i < 2 * s.nv; ++i)
        EXPECT_NEAR(xe[i], x_truth[i], 1e-9) << "trial " << trial << " pass " << pass << " x[" << i
                                             << "] (" << s.p.robot.dof(i % s.nv).name << ")";
    }
  }
}

// A smooth prescribed motion of the truth: the ball centre moves (0.8, 0.6) m = 1 m on a curved
// path in T = 4 s (minimum-jerk timing) rolling without slip, the base yaws by 1 rad and tilts by
// up to 0.06 rad, the arm swings. Returns x(t) (planning state, rates the exact derivatives).
Eigen::VectorXd pathState(const TruthSetup& s, double t) {
  const double T = 4.0, tau = std::clamp(t / T, 0.0, 1.0);
  const double sp = ((6 * tau - 15) * tau + 10) * tau * tau * tau;  // s(t)
  const double sd = 30 * tau * tau * (tau - 1) * (tau - 1) / T;     // ds/dt
  const double w1 = 2 * M_PI / 1.3, w2 = 2 * M_PI / 0.9, w3 = 2 * M_PI / 1.7;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * s.nv);
  auto q = x.head(s.nv);
  auto v = x.tail(s.nv);
  q[s.w.dof_x] = 0.3 + 0.8 * sp - 0.15 * std::sin(M_PI * sp);
  v[s.w.dof_x] = (0.8 - 0.15 * M_PI * std::cos(M_PI * sp)) * sd;
  q[s.w.dof_y] = -0.2 + 0.6 * sp + 0.2 * std::sin(M_PI * sp);
  v[s.w.dof_y] = (0.6 + 0.2 * M_PI * std::cos(M_PI * sp)) * sd;
  q[s.w.dof_yaw] = 0.4 + 1.0 * sp;
  v[s.w.dof_yaw] = 1.0 * sd;
  q[s.w.dof_pitch] = 0.06 * std::sin(w1 * t);
  v[s.w.dof_pitch] = 0.06 * w1 * std::cos(w1 * t);
  q[s.w.dof_roll] = 0.05 * std::sin(w2 * t + 0.5);
  v[s.w.dof_roll] = 0.05 * w2 * std::cos(w2 * t + 0.5);
  const std::vector<int> arm = nonBaseJointDofs(s.p.robot);
  for (size_t k = 0; k < arm.size(); ++k) {
    const double a = 0.3 + 0.1 * k, ph = 0.7 * k;
    q[arm[k]] = 0.2 * k + a * std::sin(w3 * t + ph);
    v[arm[k]] = a * w3 * std::cos(w3 * t + ph);
  }
  return x;
}

struct PathErrors {
  double max_position = 0.0;    // max_t |p_est - p_true| [m]
  double final_position = 0.0;  // at the end [m]
  double max_velocity = 0.0;    // max_t |v_est - v_true| (ball) [m/s]
  double max_angle = 0.0;       // max_t over yaw, pitch, roll [rad]
  double max_joint = 0.0;       // arm encoders [rad]
  double std_position_x = 0.0;  // std over time of the x-position error [m]
  double std_velocity_x = 0.0;  // std over time of the x-velocity error [m/s]
};

// Drives the truth along pathState at 1 kHz with mj_forward (BallbotTruthState::write), senses
// with `profile`, estimates; errors against BallbotTruthState::read.
PathErrors runPath(const sim::SimProfile& profile, unsigned seed) {
  TruthSetup s;
  const double dt = 1e-3, T = 4.0;
  const int steps = static_cast<int>(std::lround(T / dt));
  sim::SensorModel sensors(s.truth.get(), s.p.robot, profile, seed);
  StateEstimator est(s.p.robot);
  SensorReadings r = sensors.makeReadings();
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(s.p.robot.nu());
  Eigen::VectorXd x_truth(2 * s.nv);
  s.state.write(s.truth.get(), s.d.get(), pathState(s, 0.0));
  s.state.read(s.truth.get(), s.d.get(), x_truth);
  sensors.reset(s.d.get());
  sensors.sense(s.truth.get(), s.d.get(), 0.0, tau, r);
  est.reset(Eigen::Vector2d(x_truth[s.w.dof_x], x_truth[s.w.dof_y]), r);
  PathErrors e;
  double sum_p = 0, sum_p2 = 0, sum_v = 0, sum_v2 = 0;
  const std::vector<int> arm = nonBaseJointDofs(s.p.robot);
  for (int k = 1; k <= steps; ++k) {
    s.d->time = k * dt;
    s.state.write(s.truth.get(), s.d.get(), pathState(s, k * dt));
    s.state.read(s.truth.get(), s.d.get(), x_truth);
    sensors.sense(s.truth.get(), s.d.get(), dt, tau, r);
    EXPECT_TRUE(est.update(r)) << "tick " << k;
    const Eigen::VectorXd& xe = est.state();
    const Eigen::Vector2d dp(xe[s.w.dof_x] - x_truth[s.w.dof_x],
                             xe[s.w.dof_y] - x_truth[s.w.dof_y]);
    const Eigen::Vector2d dv(xe[s.nv + s.w.dof_x] - x_truth[s.nv + s.w.dof_x],
                             xe[s.nv + s.w.dof_y] - x_truth[s.nv + s.w.dof_y]);
    e.max_position = std::max(e.max_position, dp.norm());
    e.max_velocity = std::max(e.max_velocity, dv.norm());
    for (int i : {s.w.dof_yaw, s.w.dof_pitch, s.w.dof_roll})
      e.max_angle = std::max(e.max_angle, std::abs(xe[i] - x_truth[i]));
    for (int i : arm)
      e.max_joint = std::max(e.max_joint, std::abs(xe[i] - x_truth[i]));
    e.final_position = dp.norm();
    sum_p += dp.x(), sum_p2 += dp.x() * dp.x(), sum_v += dv.x(), sum_v2 += dv.x() * dv.x();
  }
  const double n = steps;
  e.std_position_x = std::sqrt(std::max(0.0, sum_p2 / n - (sum_p / n) * (sum_p / n)));
  e.std_velocity_x = std::sqrt(std::max(0.0, sum_v2 / n - (sum_v / n) * (sum_v / n)));
  return e;
}

TEST(StateEstimator, IntegratesTheBallPositionAlongA1mPathNoiseFree) {
  const PathErrors e = runPath(sim::simProfile("sim"), 1);
  std::cout << "noise-free: max position error " << e.max_position << " m, final "
            << e.final_position << " m, max velocity error " << e.max_velocity << " m/s\n";
  EXPECT_LT(e.max_position, 1e-3);
  EXPECT_LT(e.max_position, 1e-5);  // in fact: second-order integration error only
  EXPECT_LT(e.max_velocity, 1e-9);  // instantaneous inversion of the wheel map
  EXPECT_LT(e.max_angle, 1e-9);
  EXPECT_LT(e.max_joint, 1e-12);
}

// Only the hardware wheel-encoder noise: the estimated ball noise is r_w sqrt(2/3) / cos(a) times
// the wheel noise (sim_profile.h), about 5e-4 m and 5e-3 m/s (sim_profile.h).
TEST(StateEstimator, HardwareWheelNoiseGivesTheOdometryNoise) {
  const sim::SimProfile hw = sim::simProfile("hardware");
  sim::SimProfile p = sim::simProfile("sim");
  p.wheel_angle_noise = hw.wheel_angle_noise;
  p.wheel_rate_noise = hw.wheel_rate_noise;
  const PathErrors e = runPath(p, 7);
  TruthSetup s;
  const double f = wheelNoiseFactor(s.p.robot);
  std::cout << "wheel noise: position error std " << e.std_position_x << " m (expected "
            << f * p.wheel_angle_noise << "), velocity " << e.std_velocity_x << " m/s (expected "
            << f * p.wheel_rate_noise << "), max position error " << e.max_position << " m\n";
  EXPECT_NEAR(e.std_position_x, f * p.wheel_angle_noise, 0.1 * f * p.wheel_angle_noise);
  EXPECT_NEAR(e.std_velocity_x, f * p.wheel_rate_noise, 0.1 * f * p.wheel_rate_noise);
  EXPECT_NEAR(e.std_position_x, 5e-4, 0.1 * 5e-4);
  EXPECT_NEAR(e.std_velocity_x, 5e-3, 0.1 * 5e-3);
}

// All hardware sensor noise (wheels, IMU, encoders). The position error is the white noise of
// the newest and of the reset readings, sigma = sqrt(2 ((f sigma_phi)^2 + (R_b sigma_imu)^2))
// = 7.3e-4 m per axis, not a random walk (that would reach sqrt(4000) * 5e-4 m = 3 cm after the
// 4000 ticks): bound 6 sigma per axis, so |error| < 6 sqrt(2) sigma + 1 mm.
TEST(StateEstimator, PositionErrorStaysBoundedWithHardwareNoise) {
  const sim::SimProfile hw = sim::simProfile("hardware");
  TruthSetup s;
  const double f = wheelNoiseFactor(s.p.robot);
  const double sigma = std::sqrt(2.0 * (std::pow(f * hw.wheel_angle_noise, 2) +
                                        std::pow(s.w.ball_radius * hw.imu_angle_noise, 2)));
  const double bound = 6.0 * std::sqrt(2.0) * sigma + 1e-3;
  for (unsigned seed : {3u, 4u}) {
    const PathErrors e = runPath(hw, seed);
    std::cout << "hardware noise, seed " << seed << ": max position error " << e.max_position
              << " m (bound " << bound << "), final " << e.final_position << " m\n";
    EXPECT_LT(e.max_position, bound);
    EXPECT_LT(e.max_angle, 6.0 * hw.imu_angle_noise * std::sqrt(3.0));
    EXPECT_LT(e.max_joint, 6.0 * hw.encoder_noise);
  }
}

// Readings at a fixed truth state, noise-free.
SensorReadings readingsAt(TruthSetup& s, unsigned seed, sim::SensorModel& sensors) {
  RandomState rs(seed);
  Eigen::VectorXd x(2 * s.nv);
  x << rs.q(s.p.robot), rs.v(s.p.robot);
  s.state.write(s.truth.get(), s.d.get(), x);
  sensors.reset(s.d.get());
  SensorReadings r = sensors.makeReadings();
  sensors.sense(s.truth.get(), s.d.get(), 0.0, Eigen::VectorXd::Zero(s.p.robot.nu()), r);
  return r;
}

TEST(StateEstimator, RejectsNonFiniteReadingsAndKeepsTheState) {
  TruthSetup s;
  sim::SensorModel sensors(s.truth.get(), s.p.robot, sim::simProfile("sim"), 1);
  const SensorReadings good = readingsAt(s, 5, sensors);
  StateEstimator est(s.p.robot);
  EXPECT_FALSE(est.update(good)) << "update before reset";
  est.reset(Eigen::Vector2d(0.1, -0.2), good);
  SensorReadings moved = good;
  moved.wheel_angle += Eigen::Vector3d(0.01, -0.02, 0.015);
  ASSERT_TRUE(est.update(moved));
  const Eigen::VectorXd before = est.state();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::pair<std::string, SensorReadings>> bad;
  auto add = [&](const std::string& what, auto&& spoil) {
    SensorReadings r = moved;
    r.wheel_angle += Eigen::Vector3d(0.03, 0.01, -0.02);  // would move the ball if accepted
    spoil(r);
    bad.emplace_back(what, r);
  };
  add("joint_position NaN", [&](SensorReadings& r) { r.joint_position[1] = nan; });
  add("joint_velocity Inf", [&](SensorReadings& r) { r.joint_velocity[0] = inf; });
  add("wheel_angle NaN", [&](SensorReadings& r) { r.wheel_angle[2] = nan; });
  add("wheel_rate -Inf", [&](SensorReadings& r) { r.wheel_rate[1] = -inf; });
  add("imu_orientation NaN", [&](SensorReadings& r) { r.imu_orientation.x() = nan; });
  add("imu_orientation zero", [&](SensorReadings& r) { r.imu_orientation.coeffs().setZero(); });
  add("imu_angular_velocity NaN", [&](SensorReadings& r) { r.imu_angular_velocity[2] = nan; });
  add("joint_position size", [&](SensorReadings& r) { r.joint_position.resize(2); });
  for (const auto& [what, r] : bad) {
    EXPECT_FALSE(est.update(r)) << what;
    for (int i = 0; i < before.size(); ++i)
      EXPECT_EQ(est.state()[i], before[i]) << what << ", x[" << i << "]";
  }
  // The rejected ticks are skipped: the next good tick integrates from the last accepted one.
  SensorReadings next = moved;
  next.wheel_angle += Eigen::Vector3d(0.02, 0.0, 0.0);
  StateEstimator reference(s.p.robot);
  reference.reset(Eigen::Vector2d(0.1, -0.2), good);
  ASSERT_TRUE(reference.update(moved));
  ASSERT_TRUE(reference.update(next));
  ASSERT_TRUE(est.update(next));
  for (int i = 0; i < before.size(); ++i)
    EXPECT_EQ(est.state()[i], reference.state()[i]) << "x[" << i << "]";
  // A reset with unusable readings leaves the estimator stopped.
  est.reset(Eigen::Vector2d(0.0, 0.0), bad.front().second);
  EXPECT_FALSE(est.update(good));
}

// Yaw stays continuous across +-pi (the truth's atan2 yaw jumps by 2 pi there).
TEST(StateEstimator, YawIsContinuousAcrossPi) {
  TruthSetup s;
  StateEstimator est(s.p.robot);
  SensorReadings r = makeSensorReadings(3, s.p.robot.nu());
  auto at = [&](double yaw) {
    r.imu_orientation = Eigen::Quaterniond(model::rotationFromEulerZyx(yaw, 0.02, -0.01));
    return r;
  };
  est.reset(Eigen::Vector2d::Zero(), at(3.0));
  EXPECT_NEAR(est.state()[s.w.dof_yaw], 3.0, 1e-12);
  for (double yaw : {3.1, 3.2, 3.5, 5.0, 6.0, 6.5, 4.0, 3.0, 1.0, -0.5}) {  // steps < pi
    ASSERT_TRUE(est.update(at(yaw)));
    EXPECT_NEAR(est.state()[s.w.dof_yaw], yaw, 1e-12);
    EXPECT_NEAR(est.state()[s.w.dof_pitch], 0.02, 1e-12);
    EXPECT_NEAR(est.state()[s.w.dof_roll], -0.01, 1e-12);
  }
}

TEST(StateEstimator, UpdateDoesNotAllocate) {
  TruthSetup s;
  sim::SensorModel sensors(s.truth.get(), s.p.robot, sim::simProfile("hardware"), 2);
  SensorReadings r = readingsAt(s, 9, sensors);
  StateEstimator est(s.p.robot);
  est.reset(Eigen::Vector2d(0.0, 0.0), r);
  ASSERT_TRUE(est.update(r));  // warm-up
  std::vector<SensorReadings> inputs(50, r);
  for (size_t k = 0; k < inputs.size(); ++k) {
    inputs[k].wheel_angle += Eigen::Vector3d::Constant(0.01 * k);
    inputs[k].joint_position.array() += 0.001 * k;
  }
  SensorReadings nan_reading = r;
  nan_reading.wheel_rate[0] = std::numeric_limits<double>::quiet_NaN();
  testing::AllocationScope scope;
  for (const SensorReadings& in : inputs)
    ASSERT_TRUE(est.update(in));
  EXPECT_FALSE(est.update(nan_reading));
  EXPECT_EQ(scope.count(), 0u);
}

TEST(StateEstimator, WithoutOmniwheelsTheStateIsTheJointEncoders) {
  const model::RobotModel robot(testing::randomRobot(4, 5, false));
  ASSERT_FALSE(robot.hasOmniwheels());
  StateEstimator est(robot);
  ASSERT_EQ(est.jointDofs().size(), 5u);
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(est.jointDofs()[i], i);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  SensorReadings r = makeSensorReadings(5, robot.nu());
  // The wheel and IMU fields are not read: garbage there must not matter.
  r.wheel_angle.setConstant(std::numeric_limits<double>::quiet_NaN());
  r.imu_orientation.coeffs().setZero();
  for (int tick = 0; tick < 5; ++tick) {
    for (int i = 0; i < 5; ++i)
      r.joint_position[i] = uni(rng), r.joint_velocity[i] = 3.0 * uni(rng);
    if (tick == 0)
      est.reset(Eigen::Vector2d(1.0, 2.0), r);
    else
      ASSERT_TRUE(est.update(r));
    Eigen::VectorXd expected(10);
    expected << r.joint_position, r.joint_velocity;
    EXPECT_EQ(est.state(), expected) << "tick " << tick;
  }
  r.joint_velocity[3] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(est.update(r));
}

}  // namespace
}  // namespace aimpc::control
