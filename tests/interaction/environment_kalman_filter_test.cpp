// MIAC Kalman filter (paper eqs. 9-11): identification of a simulated, persistently excited
// mass-spring-damper with measurement noise; bounded mass under constant-velocity motion (the
// projection keeps it >= 0); non-finite samples skipped and counted; a 1000 N outlier gated;
// covariance symmetric positive definite throughout; no allocation per update.
#include "aimpc/interaction/environment_kalman_filter.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "allocation_counter.h"

namespace aimpc::interaction {
namespace {

using Settings = EnvironmentKalmanFilter::Settings;

const Eigen::Vector4d kTruth(2.0, 5.0, 40.0, 3.0);  // m, b, k, f_s
constexpr double kTs = 0.001;

struct Sample {
  double x1, x2, lambda;
};

// m xddot + b xdot + k x1 + f_s = lambda(t), lambda a sum of sines (persistent excitation of
// x1, xdot and xddot), integrated by RK4 with 10 substeps per sample; x1 = x - x0, x1(0) = 0,
// xdot(0) = 0. Measurements: lambda + N(0, sigma_lambda), x1 + N(0, sigma_x),
// xdot + N(0, sigma_v). Deterministic for a given seed.
std::vector<Sample> simulate(const Eigen::Vector4d& pi, double duration, unsigned seed,
                             double sigma_lambda, double sigma_x, double sigma_v) {
  const double m = pi[0], b = pi[1], k = pi[2], fs = pi[3];
  auto lambda = [](double t) {
    return 10.0 + 8.0 * std::sin(1.1 * t) + 6.0 * std::sin(3.7 * t + 0.5) +
           4.0 * std::sin(7.3 * t + 1.0);
  };
  auto accel = [&](double t, double x, double v) { return (lambda(t) - b * v - k * x - fs) / m; };
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<Sample> out;
  const int n = static_cast<int>(std::lround(duration / kTs));
  out.reserve(n + 1);
  double x = 0.0, v = 0.0, t = 0.0;
  const int sub = 10;
  const double h = kTs / sub;
  for (int i = 0; i <= n; ++i) {
    t = i * kTs;
    out.push_back({x + sigma_x * noise(rng), v + sigma_v * noise(rng),
                   lambda(t) + sigma_lambda * noise(rng)});
    for (int s = 0; s < sub; ++s) {
      const double ts = t + s * h;
      const double k1x = v, k1v = accel(ts, x, v);
      const double k2x = v + 0.5 * h * k1v, k2v = accel(ts + 0.5 * h, x + 0.5 * h * k1x, k2x);
      const double k3x = v + 0.5 * h * k2v, k3v = accel(ts + 0.5 * h, x + 0.5 * h * k2x, k3x);
      const double k4x = v + h * k3v, k4v = accel(ts + h, x + h * k3x, k4x);
      x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
  }
  return out;
}

Settings identificationSettings() {
  Settings s;
  s.initial_estimate = Eigen::Vector4d(0.5, 1.0, 10.0, 0.0);
  s.initial_covariance = Eigen::Vector4d(10.0, 100.0, 1e4, 100.0);
  s.process_noise = Eigen::Vector4d::Constant(1e-9);
  s.measurement_noise = 0.2 * 0.2;
  s.sample_time = kTs;
  return s;
}

void expectSymmetricPositiveDefinite(const Eigen::Matrix4d& p) {
  ASSERT_TRUE(p.allFinite());
  EXPECT_LE((p - p.transpose()).cwiseAbs().maxCoeff(), 1e-12 * p.cwiseAbs().maxCoeff());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(p);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << p;
}

// (a) recovers m, b, k, f_s within 5 % from 20 s of noisy, persistently excited data; (e) the
// covariance stays symmetric positive definite and m, b, k >= 0 at every sample.
TEST(EnvironmentKalmanFilter, IdentifiesExcitedMassSpringDamper) {
  for (unsigned seed : {42u, 7u}) {
    const std::vector<Sample> data = simulate(kTruth, 20.0, seed, 0.2, 1e-5, 1e-5);
    EnvironmentKalmanFilter kf(identificationSettings());
    std::size_t used = 0;
    for (const Sample& d : data) {
      used += kf.update(d.x1, d.x2, d.lambda) ? 1 : 0;
      expectSymmetricPositiveDefinite(kf.covariance());
      ASSERT_GE(kf.estimate().head<3>().minCoeff(), 0.0);
    }
    const Eigen::Vector4d est = kf.estimate();
    for (int j = 0; j < 4; ++j)
      EXPECT_LT(std::abs(est[j] - kTruth[j]), 0.05 * kTruth[j])
          << "seed " << seed << " parameter " << j << ": " << est.transpose();
    EXPECT_EQ(kf.skippedNonFinite(), 0u);
    // the 99.9 % gate rejects about 0.1 % of consistent samples, not more
    EXPECT_LT(kf.rejectedByGate(), data.size() / 200);
    EXPECT_EQ(used + kf.rejectedByGate() + 1, data.size());  // the first sample only initializes
    // the filter is confident where the data are informative
    EXPECT_LT(std::sqrt(kf.covariance()(0, 0)), 0.01 * kTruth[0]);
  }
}

// The same data from a far, wrong start (all zero, P_0 large): the projection keeps m, b, k >= 0
// during the transient and the filter still converges (clipping the estimate without regard to
// the correlations in P would instead drive this filter unstable).
TEST(EnvironmentKalmanFilter, ConvergesFromZeroThroughTheProjection) {
  const std::vector<Sample> data = simulate(kTruth, 20.0, 3, 0.2, 1e-5, 1e-5);
  Settings s = identificationSettings();
  s.initial_estimate.setZero();
  EnvironmentKalmanFilter kf(s);
  for (const Sample& d : data) {
    kf.update(d.x1, d.x2, d.lambda);
    ASSERT_GE(kf.estimate().head<3>().minCoeff(), 0.0);
    ASSERT_TRUE(kf.estimate().allFinite());
  }
  for (int j = 0; j < 4; ++j)
    EXPECT_LT(std::abs(kf.estimate()[j] - kTruth[j]), 0.05 * kTruth[j])
        << kf.estimate().transpose();
}

// (b) constant velocity: xddot = 0, so m is not observable. The mass regressor is only the
// differentiated velocity noise, which carries no force: the estimate of m is pulled toward 0
// and the projection must keep it >= 0; it stays bounded, everything stays finite.
TEST(EnvironmentKalmanFilter, MassStaysBoundedWithoutAcceleration) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  Settings s = identificationSettings();
  s.initial_estimate = Eigen::Vector4d(0.5, 1.0, 10.0, 0.0);
  EnvironmentKalmanFilter kf(s);
  const double v = 0.1;  // [m/s]
  double m_max = 0.0;
  int at_bound = 0;
  for (int i = 0; i <= 20000; ++i) {
    const double x1 = -0.5 + v * i * kTs;
    const double lambda = kTruth[1] * v + kTruth[2] * x1 + kTruth[3];
    kf.update(x1 + 1e-5 * noise(rng), v + 1e-5 * noise(rng), lambda + 0.2 * noise(rng));
    const double m = kf.estimate()[0];
    ASSERT_TRUE(std::isfinite(m));
    ASSERT_GE(m, 0.0) << "sample " << i;
    m_max = std::max(m_max, m);
    at_bound += m == 0.0 ? 1 : 0;
    expectSymmetricPositiveDefinite(kf.covariance());
  }
  EXPECT_LT(m_max, 2.0);   // bounded: never far from its start (0.5 kg)
  EXPECT_GT(at_bound, 0);  // the projection was active (the test exercises it)
  // b v + f_s is identified (b and f_s separately are not: v is constant), and k
  EXPECT_NEAR(kf.estimate()[1] * v + kf.estimate()[3], kTruth[1] * v + kTruth[3], 0.05);
  EXPECT_NEAR(kf.estimate()[2], kTruth[2], 0.05 * kTruth[2]);
}

// Without noise on the velocity the mass regressor is exactly 0: m^ keeps its value and its
// variance grows by Q_mm per sample (random walk, no information).
TEST(EnvironmentKalmanFilter, UnexcitedMassKeepsItsValueAndGrowsItsVariance) {
  Settings s = identificationSettings();
  s.process_noise = Eigen::Vector4d(1e-6, 1e-9, 1e-9, 1e-9);
  EnvironmentKalmanFilter kf(s);
  const double v = 0.1;
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    const double x1 = v * i * kTs;
    ASSERT_EQ(kf.update(x1, v, kTruth[1] * v + kTruth[2] * x1 + kTruth[3]), i > 0);
  }
  EXPECT_EQ(kf.estimate()[0], s.initial_estimate[0]);
  EXPECT_NEAR(kf.covariance()(0, 0), s.initial_covariance[0] + n * 1e-6, 1e-9);
}

// (c) a non-finite sample is skipped and counted; the estimate does not move and the covariance
// only receives the prediction Q.
TEST(EnvironmentKalmanFilter, SkipsAndCountsNonFiniteSamples) {
  const std::vector<Sample> data = simulate(kTruth, 2.0, 5, 0.2, 1e-5, 1e-5);
  Settings s = identificationSettings();
  EnvironmentKalmanFilter kf(s);
  for (std::size_t i = 0; i < 1000; ++i)
    kf.update(data[i].x1, data[i].x2, data[i].lambda);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Sample& d = data[1000];
  const std::array<Sample, 4> bad = {
      {{d.x1, d.x2, nan}, {nan, d.x2, d.lambda}, {d.x1, d.x2, -inf}, {d.x1, inf, d.lambda}}};
  std::size_t count = 0;
  for (const Sample& b : bad) {
    const Eigen::Vector4d before = kf.estimate();
    const Eigen::Matrix4d p_before = kf.covariance();
    EXPECT_FALSE(kf.update(b.x1, b.x2, b.lambda));
    EXPECT_EQ(kf.skippedNonFinite(), ++count);
    EXPECT_EQ(kf.estimate(), before);
    Eigen::Matrix4d p_expected = p_before;
    p_expected.diagonal() += s.process_noise;
    EXPECT_EQ(kf.covariance(), p_expected);
    EXPECT_TRUE(kf.covariance().allFinite());
  }
  // after a non-finite velocity the next sample only re-initializes x2[k-1] ...
  EXPECT_FALSE(kf.update(data[1001].x1, data[1001].x2, data[1001].lambda));
  EXPECT_EQ(kf.skippedNonFinite(), count);
  // ... and then the filter carries on
  for (std::size_t i = 1002; i < data.size(); ++i)
    kf.update(data[i].x1, data[i].x2, data[i].lambda);
  EXPECT_TRUE(kf.estimate().allFinite());
  EXPECT_LT(std::abs(kf.estimate()[2] - kTruth[2]), 0.1 * kTruth[2]);
  EXPECT_LT(kf.rejectedByGate(), 20u);
}

// (d) a single 1000 N outlier is rejected by the gate (without the gate it would wreck the
// estimate); the next good sample is accepted again.
TEST(EnvironmentKalmanFilter, GateRejectsAnOutlier) {
  const std::vector<Sample> data = simulate(kTruth, 5.0, 9, 0.2, 1e-5, 1e-5);
  Settings gated = identificationSettings();
  Settings open = gated;
  open.gate_threshold = std::numeric_limits<double>::infinity();
  EnvironmentKalmanFilter kf(gated), kf_open(open);
  const std::size_t k = 4000;
  for (std::size_t i = 0; i < k; ++i) {
    kf.update(data[i].x1, data[i].x2, data[i].lambda);
    kf_open.update(data[i].x1, data[i].x2, data[i].lambda);
  }
  const std::size_t rejected = kf.rejectedByGate();
  const Eigen::Vector4d before = kf.estimate();
  EXPECT_FALSE(kf.update(data[k].x1, data[k].x2, data[k].lambda + 1000.0));
  EXPECT_EQ(kf.rejectedByGate(), rejected + 1);
  EXPECT_GT(kf.lastNis(), 10.83);
  EXPECT_EQ(kf.estimate(), before);
  EXPECT_TRUE(kf_open.update(data[k].x1, data[k].x2, data[k].lambda + 1000.0));
  EXPECT_GT((kf_open.estimate() - before).cwiseQuotient(kTruth).cwiseAbs().maxCoeff(), 0.05)
      << "the outlier must matter without the gate, or this test proves nothing";
  EXPECT_TRUE(kf.update(data[k + 1].x1, data[k + 1].x2, data[k + 1].lambda));
  for (std::size_t i = k + 2; i < data.size(); ++i)
    kf.update(data[i].x1, data[i].x2, data[i].lambda);
  for (int j = 0; j < 4; ++j)
    EXPECT_LT(std::abs(kf.estimate()[j] - kTruth[j]), 0.05 * kTruth[j])
        << kf.estimate().transpose();
}

TEST(EnvironmentKalmanFilter, FirstSampleOnlyInitializes) {
  EnvironmentKalmanFilter kf(identificationSettings());
  EXPECT_FALSE(kf.update(0.0, 1.0, 100.0));
  EXPECT_EQ(kf.estimate(), identificationSettings().initial_estimate);
  EXPECT_EQ(kf.skippedNonFinite() + kf.rejectedByGate(), 0u);
  EXPECT_TRUE(kf.update(0.001, 1.0, 12.0));
  kf.reset();
  EXPECT_EQ(kf.estimate(), identificationSettings().initial_estimate);
  EXPECT_FALSE(kf.update(0.0, 1.0, 12.0));  // first sample again after reset()
}

// The measurement row is [(x2[k] - x2[k-1]) / Ts, x2[k], x1[k], 1]: one exact sample moves the
// estimate along P H^T by the Kalman gain (closed form with P_0 = I, R = 1, Q = 0).
TEST(EnvironmentKalmanFilter, SingleUpdateClosedForm) {
  Settings s;
  s.initial_estimate = Eigen::Vector4d(1.0, 1.0, 1.0, 1.0);
  s.initial_covariance = Eigen::Vector4d::Ones();
  s.process_noise.setZero();
  s.measurement_noise = 1.0;
  s.gate_threshold = std::numeric_limits<double>::infinity();
  s.sample_time = 0.01;
  EnvironmentKalmanFilter kf(s);
  kf.update(0.0, 0.5, 0.0);
  ASSERT_TRUE(kf.update(0.2, 0.52, 10.0));
  const Eigen::Vector4d h(2.0, 0.52, 0.2, 1.0);
  const double sv = h.squaredNorm() + 1.0, y = 10.0 - h.sum();
  const Eigen::Vector4d expected = s.initial_estimate + h * (y / sv);
  EXPECT_LT((kf.estimate() - expected).cwiseAbs().maxCoeff(), 1e-12) << kf.estimate().transpose();
  const Eigen::Matrix4d p_expected = Eigen::Matrix4d::Identity() - h * h.transpose() / sv;
  EXPECT_LT((kf.covariance() - p_expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(EnvironmentKalmanFilter, RejectsBadSettings) {
  auto message = [](const Settings& s) -> std::string {
    try {
      EnvironmentKalmanFilter kf(s);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  const Settings ok = identificationSettings();
  EXPECT_EQ(message(ok), "");
  Settings s = ok;
  s.initial_estimate[0] = -1.0;
  EXPECT_NE(message(s).find("initial_estimate[0]"), std::string::npos);
  s = ok;
  s.initial_estimate[3] = -5.0;  // f_s is free
  EXPECT_EQ(message(s), "");
  s.initial_estimate[3] = std::nan("");
  EXPECT_NE(message(s).find("initial_estimate[3]"), std::string::npos);
  s = ok;
  s.initial_covariance[2] = 0.0;
  EXPECT_NE(message(s).find("initial_covariance[2]"), std::string::npos);
  s = ok;
  s.process_noise[1] = -1e-9;
  EXPECT_NE(message(s).find("process_noise[1]"), std::string::npos);
  s = ok;
  s.measurement_noise = 0.0;
  EXPECT_NE(message(s).find("measurement_noise"), std::string::npos);
  s = ok;
  s.gate_threshold = std::nan("");
  EXPECT_NE(message(s).find("gate_threshold"), std::string::npos);
  s = ok;
  s.sample_time = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(s).find("sample_time"), std::string::npos);
}

TEST(EnvironmentKalmanFilter, UpdateDoesNotAllocate) {
  const std::vector<Sample> data = simulate(kTruth, 1.0, 1, 0.2, 1e-5, 1e-5);
  Settings s = identificationSettings();
  s.initial_estimate.setZero();  // the projection runs during the transient
  EnvironmentKalmanFilter kf(s);
  testing::AllocationScope scope;
  for (const Sample& d : data)
    kf.update(d.x1, d.x2, d.lambda);
  kf.update(std::nan(""), 0.0, 0.0);
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace aimpc::interaction
