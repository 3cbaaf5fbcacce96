// The three interaction controllers behind one interface: what each hands to the MPC model,
// MIAC identifying a synthetic environment along an oblique direction, and input rejection.
#include "aimpc/interaction/interaction_controller.h"

#include <gtest/gtest.h>

#include <vector>

namespace aimpc::interaction {
namespace {

std::vector<std::unique_ptr<InteractionController>> all() {
  const ImpedancePd pd(Eigen::Vector3d(200, 400, 300), Eigen::Vector3d(20, 40, 30));
  EnvironmentKalmanFilter::Settings kf;
  std::vector<std::unique_ptr<InteractionController>> c;
  c.push_back(std::make_unique<PdInteraction>(pd));
  c.push_back(std::make_unique<MiacInteraction>(pd, kf));
  c.push_back(std::make_unique<MracInteraction>(MracLaw::Settings{}));
  return c;
}

InteractionTask task() {
  InteractionTask t;
  t.direction = Eigen::Vector3d(0.6, 0.8, 0.0);
  t.x_d = 0.5;
  t.xdot_d = 0.1;
  t.x0 = 0.2;
  t.p_d = Eigen::Vector3d(0.3, 0.4, 1.0);
  t.pdot_d = 0.1 * t.direction;
  return t;
}

TEST(InteractionController, EveryControllerRejectsNonFiniteInputAndKeepsItsOutput) {
  for (auto& c : all()) {
    model::EnvironmentParameters out;
    out.mass = 7.0;
    InteractionMeasurement m;
    m.p = Eigen::Vector3d(0.29, 0.39, 1.0);
    m.pdot[1] = std::nan("");
    EXPECT_FALSE(c->update(0.001, task(), m, out)) << c->name();
    EXPECT_EQ(out.mass, 7.0) << c->name();
    InteractionTask bad = task();
    bad.direction *= 2.0;
    m.pdot.setZero();
    EXPECT_FALSE(c->update(0.001, bad, m, out)) << c->name();
    EXPECT_TRUE(c->update(0.001, task(), m, out)) << c->name();
    EXPECT_EQ(out.direction, task().direction) << c->name();
    EXPECT_EQ(out.equilibrium, task().x0) << c->name();
  }
}

TEST(InteractionController, PdAndMracGiveNoEnvironmentModelButAForce) {
  InteractionMeasurement m;
  m.p = Eigen::Vector3d(0.28, 0.37, 1.01);
  m.pdot = Eigen::Vector3d(0.05, 0.05, 0.0);
  for (auto& c : all()) {
    if (c->name() == "miac") continue;
    model::EnvironmentParameters out;
    ASSERT_TRUE(c->update(0.001, task(), m, out));
    EXPECT_EQ(out.mass, 0.0);
    EXPECT_EQ(out.damping, 0.0);
    EXPECT_EQ(out.stiffness, 0.0);
    EXPECT_EQ(out.static_force, 0.0);
    EXPECT_GT(out.virtual_force.norm(), 0.0) << c->name();
  }
  // PD, eq. 6 by hand (identity task frame): K (p_d - p) + D (pdot_d - pdot) with
  // p_d - p = (0.02, 0.03, -0.01), pdot_d - pdot = (0.01, 0.03, 0).
  const ImpedancePd pd(Eigen::Vector3d(200, 400, 300), Eigen::Vector3d(20, 40, 30));
  PdInteraction pdc(pd);
  model::EnvironmentParameters out;
  ASSERT_TRUE(pdc.update(0.001, task(), m, out));
  EXPECT_LT((out.virtual_force - Eigen::Vector3d(4.0 + 0.2, 12.0 + 1.2, -3.0)).norm(), 1e-9)
      << out.virtual_force.transpose();
  // MRAC's first tick from pi^ = 0, eqs. 12-15 by hand: along v = (0.6, 0.8, 0), x = v.p = 0.464,
  // xdot = v.pdot = 0.07, so x~ = 0.036, xdot~ = 0.03, sigma = 0.03 + 3 * 0.036 = 0.138 and
  // lambda = k_s sigma = 13.8 N; f_ee = lambda v.
  MracInteraction mrac{MracLaw::Settings{}};
  ASSERT_TRUE(mrac.update(0.001, task(), m, out));
  EXPECT_LT((out.virtual_force - 13.8 * task().direction).norm(), 1e-9)
      << out.virtual_force.transpose();
}

TEST(InteractionController, MiacIdentifiesAnEnvironmentAlongAnObliqueDirection) {
  const double m = 2.0, b = 6.0, k = 30.0, fs = 4.0, dt = 0.001;
  EnvironmentKalmanFilter::Settings kf;
  kf.sample_time = dt;
  kf.measurement_noise = 0.01;
  MiacInteraction miac(ImpedancePd(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), kf);
  InteractionTask t = task();
  model::EnvironmentParameters out;
  for (int i = 0; i < 20000; ++i) {
    const double time = i * dt;
    const double x1 = 0.05 * std::sin(2.0 * time) + 0.02 * std::sin(7.0 * time);
    const double xd = 0.1 * std::cos(2.0 * time) + 0.14 * std::cos(7.0 * time);
    const double xdd = -0.2 * std::sin(2.0 * time) - 0.98 * std::sin(7.0 * time);
    InteractionMeasurement meas;
    // The filter differentiates x2 itself; give it x2 and the exact force at this sample.
    meas.p = (t.x0 + x1) * t.direction + Eigen::Vector3d(0, 0, 1.0);
    meas.p -= t.direction.dot(Eigen::Vector3d(0, 0, 1.0)) * t.direction;
    meas.pdot = xd * t.direction;
    // Backward-difference acceleration is what eq. 9 regresses on; use the consistent force.
    const double xd_prev = 0.1 * std::cos(2.0 * (time - dt)) + 0.14 * std::cos(7.0 * (time - dt));
    const double a = i > 0 ? (xd - xd_prev) / dt : xdd;
    meas.force_applied = (m * a + b * xd + k * x1 + fs) * t.direction;
    ASSERT_TRUE(miac.update(dt, t, meas, out));
  }
  EXPECT_NEAR(out.mass, m, 0.05 * m);
  EXPECT_NEAR(out.damping, b, 0.05 * b);
  EXPECT_NEAR(out.stiffness, k, 0.05 * k);
  EXPECT_NEAR(out.static_force, fs, 0.05 * fs);
}

// MIAC reports a sample its Kalman filter's innovation gate rejected (for the safety
// supervisor's filter_innovation trigger), and only that sample.
TEST(InteractionController, MiacReportsAGatedSample) {
  const double dt = 0.001, k = 30.0;
  EnvironmentKalmanFilter::Settings kf;
  kf.sample_time = dt;
  kf.measurement_noise = 0.01;
  MiacInteraction miac(ImpedancePd(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), kf);
  PdInteraction pd(ImpedancePd(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
  const InteractionTask t = task();
  model::EnvironmentParameters out;
  InteractionMeasurement meas;
  const auto sample = [&](double time, double extra_force) {
    const double x1 = 0.05 * std::sin(3.0 * time);
    meas.p = (t.x0 + x1) * t.direction;
    meas.pdot = 0.15 * std::cos(3.0 * time) * t.direction;
    meas.force_applied = (k * x1 + extra_force) * t.direction;
    EXPECT_TRUE(miac.update(dt, t, meas, out));
    EXPECT_TRUE(pd.update(dt, t, meas, out));
  };
  for (int i = 0; i < 5000; ++i) {
    sample(i * dt, 0.0);
    ASSERT_FALSE(miac.lastSampleGated()) << "sample " << i;
  }
  sample(5.0, 500.0);  // a force spike far outside the filter's innovation covariance
  EXPECT_TRUE(miac.lastSampleGated());
  EXPECT_EQ(miac.filter().rejectedByGate(), 1u);
  EXPECT_FALSE(pd.lastSampleGated());
  sample(5.001, 0.0);
  EXPECT_FALSE(miac.lastSampleGated());
}

}  // namespace
}  // namespace aimpc::interaction
