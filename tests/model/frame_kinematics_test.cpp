// Frame (end-effector) Jacobians and the velocity-product acceleration Jdot v against finite
// differences of the frame pose on random trees.
#include "aimpc/model/frame_kinematics.h"

#include <gtest/gtest.h>

#include "aimpc/model/kinematics.h"
#include "finite_difference.h"
#include "random_robot.h"

namespace aimpc::model {
namespace {

using testing::randomRobot;

Eigen::Vector3d vee(const Eigen::Matrix3d& s) {
  return 0.5 * Eigen::Vector3d(s(2, 1) - s(1, 2), s(0, 2) - s(2, 0), s(1, 0) - s(0, 1));
}

TEST(FrameKinematics, JacobiansAndBiasMatchFiniteDifferences) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const RobotModel model(randomRobot(seed, 5, seed % 2 == 0));
    RobotData data(model);
    const int nv = model.nv(), f = model.frameIndex("tip");
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    Eigen::VectorXd q(nv), v(nv);
    for (int i = 0; i < nv; ++i)
      q[i] = uni(rng), v[i] = uni(rng);
    forwardKinematics(model, data, q, v);
    Eigen::MatrixXd jp(3, nv), jr(3, nv);
    frameJacobians(model, data, f, jp, jr);
    const FramePose pose = framePose(model, data, f);
    const FrameAcceleration bias = frameBiasAcceleration(model, data, f);
    const double h = 1e-6;
    Eigen::MatrixXd jp_fd(3, nv), jr_fd(3, nv);
    for (int j = 0; j < nv; ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      forwardKinematics(model, data, qp);
      const FramePose pp = framePose(model, data, f);
      forwardKinematics(model, data, qm);
      const FramePose pm = framePose(model, data, f);
      jp_fd.col(j) = (pp.translation - pm.translation) / (2 * h);
      jr_fd.col(j) = vee((pp.rotation - pm.rotation) / (2 * h) * pose.rotation.transpose());
    }
    EXPECT_LT((jp - jp_fd).cwiseAbs().maxCoeff(), 1e-7) << seed;
    EXPECT_LT((jr - jr_fd).cwiseAbs().maxCoeff(), 1e-7) << seed;
    // Jdot v = d/dt (J(q) v) along q(t) = q + t v.
    Eigen::MatrixXd jpp(3, nv), jrp(3, nv), jpm(3, nv), jrm(3, nv);
    forwardKinematics(model, data, q + h * v);
    frameJacobians(model, data, f, jpp, jrp);
    forwardKinematics(model, data, q - h * v);
    frameJacobians(model, data, f, jpm, jrm);
    const Eigen::Vector3d lin_fd = (jpp - jpm) * v / (2 * h);
    const Eigen::Vector3d ang_fd = (jrp - jrm) * v / (2 * h);
    EXPECT_LT((bias.linear - lin_fd).norm(), 1e-6) << seed;
    EXPECT_LT((bias.angular - ang_fd).norm(), 1e-6) << seed;
  }
}

}  // namespace
}  // namespace aimpc::model
