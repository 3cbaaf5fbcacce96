// No heap allocation in the hot-path algorithms after RobotData is constructed.
#include <gtest/gtest.h>

#include "aimpc/model/environment_dynamics.h"
#include "aimpc/model/forward_dynamics.h"
#include "aimpc/model/frame_kinematics.h"
#include "aimpc/model/generalized_momentum.h"
#include "aimpc/model/inverse_dynamics_derivatives.h"
#include "aimpc/model/kinematics.h"
#include "allocation_counter.h"
#include "random_robot.h"

namespace aimpc::model {
namespace {

TEST(Allocation, DynamicsAndLinearizationAllocateNothing) {
  const RobotModel model(testing::randomRobot(3, 3, true));
  RobotData data(model);
  const int nv = model.nv(), nx = model.nx(), nu = model.nu();
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(nx, -0.5, 0.5), u = Eigen::VectorXd::Ones(nu);
  Eigen::MatrixXd a(nx, nx), b(nx, nu), jp(3, nv), jr(3, nv);
  const int f = model.frameIndex("tip");
  EnvironmentParameters env;  // with the guide: every term of the robot-environment model
  env.frame = f;
  env.mass = 2.0, env.damping = 13.0, env.stiffness = 40.0, env.static_force = -2.0;
  env.guide_mass = 20.0, env.guide_stiffness = 300.0, env.guide_damping = 30.0;
  const auto run = [&] {
    forwardDynamics(model, data, x.head(nv), x.tail(nv), u);
    stateSpaceJacobians(model, data, x, u, a, b);
    inverseDynamicsDerivatives(model, data, x.head(nv), x.tail(nv), x.head(nv));
    coriolisTransposeVelocity(model, data, x.head(nv), x.tail(nv));
    forwardKinematics(model, data, x.head(nv), x.tail(nv));
    frameJacobians(model, data, f, jp, jr);
    frameBiasAcceleration(model, data, f);
    environmentForwardDynamics(model, data, env, x.head(nv), x.tail(nv), u);
    environmentForwardDynamicsDerivatives(model, data, env, x.head(nv), x.tail(nv), u);
  };
  run();
  testing::AllocationScope scope;
  for (int i = 0; i < 10; ++i)
    run();
  EXPECT_EQ(scope.count(), 0u);
  // The counter works: an allocation is seen.
  testing::AllocationScope probe;
  auto* p = new std::vector<double>(100);
  EXPECT_GE(probe.count(), 1u);
  delete p;
}

// Eigen's dynamic-size temporaries come from std::malloc, not operator new: the counter sees
// them too (it once did not, and a temporary per Riccati step and per rollout node went unseen).
TEST(Allocation, TheCounterSeesEigenTemporaries) {
  const Eigen::MatrixXd k = Eigen::MatrixXd::Ones(6, 16);
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(16), x_ref = Eigen::VectorXd::Zero(16);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
  testing::AllocationScope scope;
  u.noalias() += k * (x - x_ref);  // the difference is evaluated into a heap temporary
  EXPECT_GE(scope.count(), 1u);
  EXPECT_DOUBLE_EQ(u[0], 16.0);
  testing::AllocationScope none;
  u.noalias() += k * x;  // a plain product into an existing vector does not allocate
  EXPECT_EQ(none.count(), 0u);
  EXPECT_DOUBLE_EQ(u[0], 32.0);
}

}  // namespace
}  // namespace aimpc::model
