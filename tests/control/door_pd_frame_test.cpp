// The door PD's axes end to end (issue: the gains were swapped against paper V.B): the door task
// runs its EKF on measurements of a true door to 40 deg; the task reference hands the shipped
// pd.yaml controller its interaction task; an error of 1 cm along the MEASURED tangent (the
// handle's direction of motion, from two truth positions) must meet the tangential gain, one
// along the leaf the radial one, and tangential > radial (stiff along the motion).
#include <gtest/gtest.h>

#include <cmath>

#include "aimpc/config/controller_settings.h"
#include "aimpc/config/yaml_config.h"
#include "aimpc/control/task_reference.h"
#include "aimpc/tasks/door_task.h"
#include "ballbot_fixture.h"

namespace aimpc::control {
namespace {

TEST(DoorPdFrame, TangentialGainActsAlongTheMeasuredTangent) {
  testing::PlanningModel p;
  // the true door: hinge 0.75 m to the robot's left of the handle at (0.402, 0, 1.16)
  const Eigen::Vector2d hinge(0.402, 0.75);
  const double r = 0.75, z = 1.16;
  const auto handle = [&](double th) {
    return Eigen::Vector3d(hinge.x() + r * std::sin(th), hinge.y() - r * std::cos(th), z);
  };
  tasks::DoorTaskSettings ds;
  tasks::DoorTask door(ds);
  door.start(handle(0.0), Eigen::Vector2d::Zero());
  // the door follows the task's own reference, measured without noise, to 40 deg
  while (door.desiredAngle() < 40.0 * M_PI / 180.0)
    ASSERT_TRUE(door.update(0.001, handle(door.desiredAngle())));
  const double th = door.desiredAngle();
  const Eigen::Vector3d tangent = (handle(th + 1e-6) - handle(th - 1e-6)).normalized();
  const Eigen::Vector3d leaf = (handle(th) - Eigen::Vector3d(hinge.x(), hinge.y(), z)) / r;

  TaskSettings s;
  s.task = TaskType::kDoor;
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(p.robot.nx());
  TaskReference ref(s, p.robot, x0, handle(0.0), Eigen::Vector4d(1, 0, 0, 0), &door);
  const interaction::InteractionTask task = ref.interactionTask(0.0);
  EXPECT_LT((task.direction - tangent).norm(), 1e-3);  // the EKF found the arc

  const auto pd = config::loadController("pd", 0.001);
  const config::YamlDocument file = config::loadYamlFile(config::controllerPath("pd"));
  const config::YamlNode k = file.root().child("pd").child("stiffness");
  const auto forceFor = [&](const Eigen::Vector3d& error) {
    interaction::InteractionMeasurement meas;
    meas.p = task.p_d - error;  // behind the reference by `error`
    meas.pdot = task.pdot_d;
    model::EnvironmentParameters env;
    EXPECT_TRUE(pd->update(0.001, task, meas, env));
    return env.virtual_force;
  };
  const Eigen::Vector3d f_t = forceFor(0.01 * tangent), f_r = forceFor(0.01 * leaf);
  EXPECT_NEAR(f_t.dot(tangent), 0.01 * k.number("tangential"), 0.01);
  EXPECT_NEAR(f_r.dot(leaf), 0.01 * k.number("radial"), 0.01);
  EXPECT_GT(f_t.dot(tangent), f_r.dot(leaf));
  EXPECT_LT(std::abs(f_t.dot(leaf)), 0.02);  // no cross-coupling in the task frame
}

}  // namespace
}  // namespace aimpc::control
