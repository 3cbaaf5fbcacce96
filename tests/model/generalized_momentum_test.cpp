// C(q, v)^T v for the momentum observer against Mdot v - C v (DESIGN.md section 7), with Mdot v
// from finite differences of the mass matrix and C v = n(q, v) - g(q).
#include "aimpc/model/generalized_momentum.h"

#include <gtest/gtest.h>

#include "aimpc/model/inverse_dynamics.h"
#include "aimpc/model/mass_matrix.h"
#include "random_robot.h"

namespace aimpc::model {
namespace {

TEST(GeneralizedMomentum, CoriolisTransposeEqualsMdotMinusC) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const RobotModel model(testing::randomRobot(seed, 5, seed % 2 == 1));
    RobotData data(model);
    const int nv = model.nv();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    Eigen::VectorXd q(nv), v(nv);
    for (int i = 0; i < nv; ++i)
      q[i] = uni(rng), v[i] = 2 * uni(rng);
    const double h = 1e-6;
    const Eigen::MatrixXd mp = massMatrix(model, data, q + h * v);
    const Eigen::MatrixXd mm = massMatrix(model, data, q - h * v);
    const Eigen::VectorXd mdot_v = (mp - mm) / (2 * h) * v;
    const Eigen::VectorXd c_v = biasForces(model, data, q, v) - gravityForces(model, data, q);
    const Eigen::VectorXd expected = mdot_v - c_v;
    const Eigen::VectorXd& ctv = coriolisTransposeVelocity(model, data, q, v);
    EXPECT_LT((ctv - expected).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, expected.norm()))
        << seed;
  }
}

}  // namespace
}  // namespace aimpc::model
