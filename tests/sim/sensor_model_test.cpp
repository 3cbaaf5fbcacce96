// sim::SensorModel: the synthesized readings against independent references: the wheel rates
// against the planning model's omniwheel map J_phi qdot (model::actuationMatrix) at no-slip
// states and against MuJoCo's own body velocities (cvel, mj_objectVelocity) with slip and spin,
// the IMU against xquat; noise statistics and determinism per seed; the torque bias sign; no
// allocation; a robot without omniwheels.
#include "aimpc/sim/sensor_model.h"

#include <gtest/gtest.h>

#include <limits>

#include "aimpc/control/state_estimator.h"
#include "aimpc/model/actuation.h"
#include "aimpc/sim/ballbot_state.h"
#include "allocation_counter.h"
#include "ballbot_fixture.h"
#include "temp_dir.h"

namespace aimpc::sim {
namespace {

using testing::PlanningModel;
using testing::RandomState;

struct TruthSetup {
  PlanningModel p;
  MjModelPtr truth = loadModel(truthModelPath());
  MjDataPtr d = makeData(truth.get());
  BallbotTruthState state{truth.get(), p.robot};
  int nv = p.robot.nv();
  const model::OmniwheelDescription& w = p.robot.omniwheels();
  Eigen::VectorXd zero_tau = Eigen::VectorXd::Zero(p.robot.nu());

  Eigen::VectorXd randomState(RandomState& rs) {
    Eigen::VectorXd x(2 * nv);
    x << rs.q(p.robot), rs.v(p.robot);
    return x;
  }
};

// J_phi(q) qdot: wheel i's rate from the planning model's virtual-power map S^T = J_phi^T.
Eigen::Vector3d wheelMap(PlanningModel& p, const Eigen::VectorXd& x) {
  const int nv = p.robot.nv();
  const Eigen::MatrixXd& st = model::actuationMatrix(p.robot, p.data, x.head(nv));
  Eigen::Vector3d rate = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  for (int k = 0; k < p.robot.nu(); ++k)
    if (p.robot.input(k).kind == model::InputKind::kWheel)
      rate[p.robot.input(k).index] = st.col(k).dot(x.tail(nv));
  return rate;
}

TEST(SensorModel, WheelRatesEqualTheOmniwheelMapAtNoSlipStates) {
  TruthSetup s;
  SensorModel sensors(s.truth.get(), s.p.robot, simProfile("sim"), 1);
  control::SensorReadings r = sensors.makeReadings();
  RandomState rs(21);
  const std::vector<int> arm = control::nonBaseJointDofs(s.p.robot);
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::VectorXd x = s.randomState(rs);
    s.state.write(s.truth.get(), s.d.get(), x);
    sensors.reset(s.d.get());
    sensors.sense(s.truth.get(), s.d.get(), 0.0, s.zero_tau, r);
    const Eigen::Vector3d expected = wheelMap(s.p, x);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(r.wheel_rate[i], expected[i], 1e-9 * (1.0 + std::abs(expected[i])))
          << "trial " << trial << " wheel " << i;
      EXPECT_EQ(r.wheel_rate[i], sensors.trueWheelRate()[i]);
      EXPECT_EQ(r.wheel_angle[i], 0.0);
    }
    ASSERT_EQ(r.joint_position.size(), static_cast<int>(arm.size()));
    for (size_t k = 0; k < arm.size(); ++k) {
      EXPECT_NEAR(r.joint_position[k], x[arm[k]], 1e-15);
      EXPECT_NEAR(r.joint_velocity[k], x[s.nv + arm[k]], 1e-15);
    }
  }
  // DESIGN.md section 4's value of J_phi at q = 0: x row [0, -9.568, 9.568], yaw row -1.381.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * s.nv);
  x[s.nv + s.w.dof_x] = 1.0;
  s.state.write(s.truth.get(), s.d.get(), x);
  sensors.sense(s.truth.get(), s.d.get(), 0.0, s.zero_tau, r);
  EXPECT_NEAR(r.wheel_rate[0], 0.0, 1e-9);
  EXPECT_NEAR(r.wheel_rate[1], -9.568, 1e-3);
  EXPECT_NEAR(r.wheel_rate[2], 9.568, 1e-3);
  x[s.nv + s.w.dof_x] = 0.0;
  x[s.nv + s.w.dof_yaw] = 1.0;
  s.state.write(s.truth.get(), s.d.get(), x);
  sensors.sense(s.truth.get(), s.d.get(), 0.0, s.zero_tau, r);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(r.wheel_rate[i], -1.381, 1e-3);
}

// The true ball rotation (free joint), with slip and spin and any ball orientation: the wheels,
// the IMU orientation and rate against MuJoCo's own kinematics after mj_forward.
TEST(SensorModel, WheelsAndImuFollowMujocoKinematicsWithSlip) {
  TruthSetup s;
  const mjModel* m = s.truth.get();
  mjData* d = s.d.get();
  SensorModel sensors(m, s.p.robot, simProfile("sim"), 1);
  control::SensorReadings r = sensors.makeReadings();
  const int ball_body = mj_name2id(m, mjOBJ_BODY, "ball");
  const int base_body = mj_name2id(m, mjOBJ_BODY, "base");
  const int ball_jnt = mj_name2id(m, mjOBJ_JOINT, "ball_free");
  const int base_jnt = mj_name2id(m, mjOBJ_JOINT, "base_ball");
  ASSERT_GE(ball_body, 0);
  ASSERT_GE(base_body, 0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  RandomState rs(6);
  const double g = s.w.ball_radius / s.w.wheel_radius;
  for (int trial = 0; trial < 30; ++trial) {
    s.state.write(m, d, s.randomState(rs));
    // Spoil the no-slip state: any ball orientation, angular velocity (spin included), base rate.
    const Eigen::Quaterniond qb =
        Eigen::Quaterniond(uni(rng), uni(rng), uni(rng), uni(rng)).normalized();
    mjtNum* bq = d->qpos + m->jnt_qposadr[ball_jnt] + 3;
    bq[0] = qb.w(), bq[1] = qb.x(), bq[2] = qb.y(), bq[3] = qb.z();
    for (int i = 0; i < 3; ++i) {
      d->qvel[m->jnt_dofadr[ball_jnt] + 3 + i] = 10.0 * uni(rng);
      d->qvel[m->jnt_dofadr[base_jnt] + i] = 2.0 * uni(rng);
    }
    mj_forward(m, d);
    sensors.reset(d);
    sensors.sense(m, d, 0.0, s.zero_tau, r);
    const Eigen::Vector3d omega_ball(d->cvel + 6 * ball_body);  // world frame
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> r_wb(d->xmat +
                                                                              9 * base_body);
    mjtNum vel[6];
    mj_objectVelocity(m, d, mjOBJ_BODY, base_body, vel, 1);  // [rot; lin] in the body frame
    const Eigen::Vector3d omega_base(vel[0], vel[1], vel[2]);
    const Eigen::Vector3d expected =
        g * s.p.robot.wheelAxes().transpose() * (r_wb.transpose() * omega_ball - omega_base);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(r.wheel_rate[i], expected[i], 1e-9 * (1.0 + std::abs(expected[i])))
          << "trial " << trial << " wheel " << i;
    const Eigen::Quaterniond xquat(d->xquat[4 * base_body], d->xquat[4 * base_body + 1],
                                   d->xquat[4 * base_body + 2], d->xquat[4 * base_body + 3]);
    EXPECT_NEAR(std::abs(r.imu_orientation.dot(xquat)), 1.0, 1e-12) << "trial " << trial;
    EXPECT_LT((r.imu_angular_velocity - omega_base).norm(), 1e-9) << "trial " << trial;
  }
}

// Right after mj_step the readings are of the new state (xquat/cvel are still the old one's).
TEST(SensorModel, ReadingsAreTheCurrentStateAfterMjStep) {
  TruthSetup s;
  const mjModel* m = s.truth.get();
  mjData* d = s.d.get();
  SensorModel sensors(m, s.p.robot, simProfile("sim"), 1);
  control::SensorReadings r = sensors.makeReadings();
  RandomState rs(8);
  s.state.write(m, d, s.randomState(rs));
  const int base_body = mj_name2id(m, mjOBJ_BODY, "base");
  for (int k = 0; k < 3; ++k)
    d->ctrl[k] = 5.0;  // wheel torques: the base accelerates
  for (int step = 0; step < 20; ++step)
    mj_step(m, d);
  sensors.sense(m, d, m->opt.timestep, s.zero_tau, r);
  mj_forward(m, d);
  const Eigen::Quaterniond xquat(d->xquat[4 * base_body], d->xquat[4 * base_body + 1],
                                 d->xquat[4 * base_body + 2], d->xquat[4 * base_body + 3]);
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, base_body, vel, 1);
  EXPECT_NEAR(std::abs(r.imu_orientation.dot(xquat)), 1.0, 1e-12);
  EXPECT_LT((r.imu_angular_velocity - Eigen::Vector3d(vel[0], vel[1], vel[2])).norm(), 1e-9);
  EXPECT_EQ(r.time, d->time);
}

// At a constant state velocity (ball rolling straight, base tilted and still, arm still) the
// wheel rates are constant, so the wheel angles are rate * t exactly.
TEST(SensorModel, WheelAnglesIntegrateTheRates) {
  TruthSetup s;
  SensorModel sensors(s.truth.get(), s.p.robot, simProfile("sim"), 1);
  control::SensorReadings r = sensors.makeReadings();
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2 * s.nv);
  x0[s.w.dof_yaw] = 0.7, x0[s.w.dof_pitch] = 0.05, x0[s.w.dof_roll] = -0.03;
  x0[s.nv + s.w.dof_x] = 0.4, x0[s.nv + s.w.dof_y] = -0.25;
  s.state.write(s.truth.get(), s.d.get(), x0);
  sensors.reset(s.d.get());
  const Eigen::Vector3d rate = wheelMap(s.p, x0);
  const double dt = 1e-3;
  const int steps = 500;
  for (int k = 1; k <= steps; ++k) {
    Eigen::VectorXd x = x0;
    x[s.w.dof_x] += k * dt * x0[s.nv + s.w.dof_x];
    x[s.w.dof_y] += k * dt * x0[s.nv + s.w.dof_y];
    s.state.write(s.truth.get(), s.d.get(), x);
    sensors.sense(s.truth.get(), s.d.get(), dt, s.zero_tau, r);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.wheel_angle[i], steps * dt * rate[i], 1e-12) << "wheel " << i;
    EXPECT_EQ(r.wheel_angle[i], sensors.trueWheelAngle()[i]);
  }
  sensors.reset(s.d.get());
  EXPECT_EQ(sensors.trueWheelAngle(), Eigen::Vector3d::Zero());
}

// Sample statistics of one channel's error.
struct Stats {
  double sum = 0, sum2 = 0;
  int n = 0;
  void add(double e) { sum += e, sum2 += e * e, ++n; }
  double mean() const { return sum / n; }
  double std() const { return std::sqrt(sum2 / n - mean() * mean()); }
};

TEST(SensorModel, NoiseStatisticsMatchTheProfile) {
  TruthSetup s;
  const SimProfile hw = simProfile("hardware");
  SensorModel exact(s.truth.get(), s.p.robot, simProfile("sim"), 1);
  SensorModel noisy(s.truth.get(), s.p.robot, hw, 5);
  RandomState rs(31);
  s.state.write(s.truth.get(), s.d.get(), s.randomState(rs));
  exact.reset(s.d.get());
  noisy.reset(s.d.get());
  const Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(s.p.robot.nu(), -3.0, 4.0);
  control::SensorReadings truth = exact.makeReadings(), r = noisy.makeReadings();
  exact.sense(s.truth.get(), s.d.get(), 0.0, tau, truth);
  for (int i = 0; i < s.p.robot.nu(); ++i)
    ASSERT_EQ(truth.joint_torque[i], tau[i]);
  const int nj = static_cast<int>(truth.joint_position.size()), nu = s.p.robot.nu();
  std::vector<Stats> joint(nj), joint_rate(nj), torque(nu);
  Stats wheel[3], wheel_rate[3], imu[3], imu_rate[3];
  const int samples = 20000;
  for (int k = 0; k < samples; ++k) {
    noisy.sense(s.truth.get(), s.d.get(), 0.0, tau, r);
    for (int j = 0; j < nj; ++j) {
      joint[j].add(r.joint_position[j] - truth.joint_position[j]);
      joint_rate[j].add(r.joint_velocity[j] - truth.joint_velocity[j]);
    }
    const Eigen::AngleAxisd err(truth.imu_orientation.conjugate() * r.imu_orientation);
    const Eigen::Vector3d eta = err.angle() * err.axis();  // base frame
    for (int i = 0; i < 3; ++i) {
      wheel[i].add(r.wheel_angle[i] - truth.wheel_angle[i]);
      wheel_rate[i].add(r.wheel_rate[i] - truth.wheel_rate[i]);
      imu[i].add(eta[i]);
      imu_rate[i].add(r.imu_angular_velocity[i] - truth.imu_angular_velocity[i]);
    }
    for (int i = 0; i < nu; ++i)
      torque[i].add(r.joint_torque[i] - tau[i] - noisy.torqueBias()[i]);
  }
  auto check = [&](const Stats& st, double sigma, const std::string& what) {
    EXPECT_NEAR(st.std(), sigma, 0.1 * sigma) << what;
    EXPECT_LT(std::abs(st.mean()), 5.0 * sigma / std::sqrt(samples)) << what;
  };
  for (int j = 0; j < nj; ++j) {
    check(joint[j], hw.encoder_noise, "joint angle " + std::to_string(j));
    check(joint_rate[j], hw.encoder_rate_noise, "joint rate " + std::to_string(j));
  }
  for (int i = 0; i < 3; ++i) {
    check(wheel[i], hw.wheel_angle_noise, "wheel angle " + std::to_string(i));
    check(wheel_rate[i], hw.wheel_rate_noise, "wheel rate " + std::to_string(i));
    check(imu[i], hw.imu_angle_noise, "imu angle " + std::to_string(i));
    check(imu_rate[i], hw.imu_rate_noise, "imu rate " + std::to_string(i));
  }
  for (int i = 0; i < nu; ++i)
    check(torque[i], hw.torque_noise, "torque " + std::to_string(i));
}

void expectSameReadings(const control::SensorReadings& a, const control::SensorReadings& b,
                        bool equal) {
  const bool same = a.joint_position == b.joint_position && a.joint_velocity == b.joint_velocity &&
                    a.wheel_angle == b.wheel_angle && a.wheel_rate == b.wheel_rate &&
                    a.imu_orientation.coeffs() == b.imu_orientation.coeffs() &&
                    a.imu_angular_velocity == b.imu_angular_velocity &&
                    a.joint_torque == b.joint_torque;
  EXPECT_EQ(same, equal);
}

TEST(SensorModel, NoiseIsDeterministicPerSeed) {
  TruthSetup s;
  const SimProfile hw = simProfile("hardware");
  SensorModel a(s.truth.get(), s.p.robot, hw, 9), b(s.truth.get(), s.p.robot, hw, 9),
      c(s.truth.get(), s.p.robot, hw, 10);
  RandomState rs(2);
  s.state.write(s.truth.get(), s.d.get(), s.randomState(rs));
  for (SensorModel* sm : {&a, &b, &c})
    sm->reset(s.d.get());
  control::SensorReadings ra = a.makeReadings(), rb = a.makeReadings(), rc = a.makeReadings();
  for (int k = 0; k < 50; ++k) {
    mj_step(s.truth.get(), s.d.get());
    const double dt = s.truth->opt.timestep;
    a.sense(s.truth.get(), s.d.get(), dt, s.zero_tau, ra);
    b.sense(s.truth.get(), s.d.get(), dt, s.zero_tau, rb);
    c.sense(s.truth.get(), s.d.get(), dt, s.zero_tau, rc);
    expectSameReadings(ra, rb, true);
    expectSameReadings(ra, rc, false);
  }
}

TEST(SensorModel, TorqueBiasHasAFixedSignPerActuator) {
  TruthSetup s;
  const SimProfile hw = simProfile("hardware");
  const int nu = s.p.robot.nu();
  int positive = 0, negative = 0;
  for (unsigned seed = 0; seed < 10; ++seed) {
    SensorModel sensors(s.truth.get(), s.p.robot, hw, seed);
    // The signs the former MeasurementModel drew: the generator's first draws, one fair coin
    // per input.
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> coin(0, 1);
    for (int i = 0; i < nu; ++i) {
      EXPECT_EQ(sensors.torqueBias()[i], (coin(rng) ? 1.0 : -1.0) * hw.torque_bias)
          << "seed " << seed << " input " << i;
      (sensors.torqueBias()[i] > 0 ? positive : negative) += 1;
    }
    sensors.reset(s.d.get());
    control::SensorReadings r = sensors.makeReadings();
    std::vector<Stats> offset(nu);
    for (int k = 0; k < 2000; ++k) {
      sensors.sense(s.truth.get(), s.d.get(), 0.0, s.zero_tau, r);
      for (int i = 0; i < nu; ++i)
        offset[i].add(r.joint_torque[i]);
    }
    for (int i = 0; i < nu; ++i)  // the measured offset is the bias, never its opposite
      EXPECT_NEAR(offset[i].mean(), sensors.torqueBias()[i],
                  5.0 * hw.torque_noise / std::sqrt(2000))
          << "seed " << seed << " input " << i;
  }
  EXPECT_GT(positive, 0);
  EXPECT_GT(negative, 0);
  const SensorModel perfect(s.truth.get(), s.p.robot, simProfile("sim"), 3);
  EXPECT_EQ(perfect.torqueBias(), Eigen::VectorXd::Zero(nu));
}

TEST(SensorModel, SenseDoesNotAllocate) {
  TruthSetup s;
  SensorModel sensors(s.truth.get(), s.p.robot, simProfile("hardware"), 4);
  RandomState rs(12);
  s.state.write(s.truth.get(), s.d.get(), s.randomState(rs));
  sensors.reset(s.d.get());
  control::SensorReadings r = sensors.makeReadings();
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(s.p.robot.nu(), 0.5);
  const double dt = s.truth->opt.timestep;
  sensors.sense(s.truth.get(), s.d.get(), dt, tau, r);  // warm-up
  testing::AllocationScope scope;
  for (int k = 0; k < 100; ++k) {
    mj_step(s.truth.get(), s.d.get());
    sensors.sense(s.truth.get(), s.d.get(), dt, tau, r);
  }
  EXPECT_EQ(scope.count(), 0u);
}

TEST(SensorModel, RejectsAWrongTorqueSize) {
  TruthSetup s;
  SensorModel sensors(s.truth.get(), s.p.robot, simProfile("sim"), 1);
  control::SensorReadings r;  // empty: sense() sizes it
  EXPECT_THROW(sensors.sense(s.truth.get(), s.d.get(), 0.0, Eigen::VectorXd::Zero(2), r),
               std::invalid_argument);
  sensors.sense(s.truth.get(), s.d.get(), 0.0, s.zero_tau, r);
  EXPECT_EQ(r.joint_position.size(), 3);
  EXPECT_EQ(r.joint_torque.size(), s.p.robot.nu());
}

// A fixed-base arm: truth joints [extra, j_b, j_a] (extra not planned, damped), planning
// [j_b, j_a]: readings are the truth joints by name, the torques; no wheels, no IMU.
constexpr const char* kArmTruth = R"(<mujoco model="arm_truth">
  <option timestep="0.001"/>
  <worldbody>
    <body name="l0" pos="0 0 0.5">
      <joint name="extra" type="hinge" axis="0 0 1" damping="0.5"/>
      <geom type="capsule" size="0.03" fromto="0 0 0 0.3 0 0" mass="1"/>
      <body name="l1" pos="0.3 0 0">
        <joint name="j_b" type="slide" axis="1 0 0"/>
        <geom type="box" size="0.05 0.05 0.05" mass="0.5"/>
        <body name="l2" pos="0.1 0 0">
          <joint name="j_a" type="hinge" axis="0 1 0"/>
          <geom type="capsule" size="0.02" fromto="0 0 0 0.2 0 0" mass="0.3"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="m_b" joint="j_b" ctrllimited="true" ctrlrange="-5 5"/>
    <motor name="m_a" joint="j_a" ctrllimited="true" ctrlrange="-5 5"/>
  </actuator>
</mujoco>
)";
constexpr const char* kArmPlanning = R"(<mujoco model="arm_planning">
  <option timestep="0.001"/>
  <worldbody>
    <body name="l1" pos="0.3 0 0.5">
      <joint name="j_b" type="slide" axis="1 0 0"/>
      <geom type="box" size="0.05 0.05 0.05" mass="0.5"/>
      <body name="l2" pos="0.1 0 0">
        <joint name="j_a" type="hinge" axis="0 1 0"/>
        <geom type="capsule" size="0.02" fromto="0 0 0 0.2 0 0" mass="0.3"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="m_b" joint="j_b" ctrllimited="true" ctrlrange="-5 5"/>
    <motor name="m_a" joint="j_a" ctrllimited="true" ctrlrange="-5 5"/>
  </actuator>
</mujoco>
)";

TEST(SensorModel, WithoutOmniwheelsOnlyJointEncodersAndTorques) {
  const aimpc::testing::UniqueTempDir tmp("sensor_model");
  const MjModelPtr truth = loadModel(tmp.write("arm_truth.xml", kArmTruth));
  const MjModelPtr planning_mj = loadModel(tmp.write("arm_planning.xml", kArmPlanning));
  RobotModelOptions options;
  options.frames.clear();
  const model::RobotModel planning = buildRobotModel(planning_mj.get(), options);
  ASSERT_FALSE(planning.hasOmniwheels());
  ASSERT_EQ(planning.nv(), 2);
  const SimProfile p = simProfile("sim");
  SensorModel sensors(truth.get(), planning, p, 1);
  const MjDataPtr d = makeData(truth.get());
  const double qpos[3] = {0.3, -0.05, 0.8}, qvel[3] = {-1.0, 0.2, 1.5};
  for (int i = 0; i < 3; ++i)
    d->qpos[i] = qpos[i], d->qvel[i] = qvel[i];
  mj_forward(truth.get(), d.get());
  sensors.reset(d.get());
  control::SensorReadings r = sensors.makeReadings();
  const Eigen::Vector2d tau(1.5, -2.0);
  sensors.sense(truth.get(), d.get(), 1e-3, tau, r);
  const int jb = planning.dofIndex("j_b"), ja = planning.dofIndex("j_a");
  EXPECT_EQ(r.joint_position[jb], qpos[1]);
  EXPECT_EQ(r.joint_position[ja], qpos[2]);
  EXPECT_EQ(r.joint_velocity[jb], qvel[1]);
  EXPECT_EQ(r.joint_velocity[ja], qvel[2]);
  EXPECT_EQ(r.joint_torque, Eigen::VectorXd(tau));
  EXPECT_EQ(r.wheel_angle, Eigen::Vector3d::Zero());
  EXPECT_EQ(r.wheel_rate, Eigen::Vector3d::Zero());
  EXPECT_EQ(r.imu_orientation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_FALSE(r.has_wrist_wrench);
  // The estimator turns these readings into x = (q, qdot).
  control::StateEstimator est(planning);
  est.reset(Eigen::Vector2d::Zero(), r);
  Eigen::VectorXd x(4);
  x << qpos[1], qpos[2], qvel[1], qvel[2];
  EXPECT_EQ(est.state(), x);
  // The ballbot planning model needs the truth's ball joints: named in the error.
  PlanningModel ballbot;
  try {
    SensorModel wrong(truth.get(), ballbot.robot, p, 1);
    ADD_FAILURE() << "no error for a truth model without the ball";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("ball_free"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aimpc::sim
