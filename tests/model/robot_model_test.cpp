// RobotModel validation: each inconsistency is rejected with a message naming the culprit.
#include "aimpc/model/robot_model.h"

#include <gtest/gtest.h>

#include "random_robot.h"

namespace aimpc::model {
namespace {

void expectRejected(const RobotDescription& d, const std::string& fragment) {
  try {
    RobotModel m(d);
    FAIL() << "accepted; expected an error containing: " << fragment;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(RobotModel, AcceptsRandomTrees) {
  for (unsigned s = 0; s < 5; ++s)
    EXPECT_NO_THROW(RobotModel(testing::randomRobot(s, 4, true)));
}

TEST(RobotModel, RejectsBadParentNamingDof) {
  RobotDescription d = testing::randomRobot(1, 3, false);
  d.dofs[1].parent = 2;
  expectRejected(d, "dof 1 'j1': parent 2 must be -1 or a lower dof index");
}

TEST(RobotModel, RejectsNonUnitAxis) {
  RobotDescription d = testing::randomRobot(1, 3, false);
  d.dofs[2].axis *= 2.0;
  expectRejected(d, "dof 2 'j2': axis is not a unit vector");
}

TEST(RobotModel, RejectsNegativeMassAndNaN) {
  RobotDescription d = testing::randomRobot(1, 3, false);
  d.dofs[0].mass = -1.0;
  expectRejected(d, "dof 0 'j0': negative mass");
  d = testing::randomRobot(1, 3, false);
  d.dofs[0].com.x() = std::nan("");
  expectRejected(d, "dof 0 'j0': non-finite value");
}

TEST(RobotModel, RejectsInputProblems) {
  RobotDescription d = testing::randomRobot(1, 3, false);
  d.inputs[0].limit = 0.0;
  expectRejected(d, "input 'u_j0': limit must be finite and > 0");
  d = testing::randomRobot(1, 3, false);
  d.inputs.push_back({"wheel_0", InputKind::kWheel, 0, 1.0, 10.0});
  expectRejected(d, "input 'wheel_0': wheel input without omniwheels");
}

// The omniwheel map S^T(q) reads the ball's x, y as travel and yaw, pitch, roll as angles.
TEST(RobotModel, RejectsOmniwheelBaseDofsOfTheWrongType) {
  RobotDescription d = testing::randomRobot(1, 2, true);
  d.dofs[3].type = JointType::kPrismatic;
  expectRejected(d, "omniwheels: base dof 'base_pitch' must be revolute");
  d = testing::randomRobot(1, 2, true);
  d.dofs[1].type = JointType::kRevolute;
  expectRejected(d, "omniwheels: base dof 'ball_y' must be prismatic");
}

TEST(RobotModel, LooksUpNamesAndAncestry) {
  const RobotModel m(testing::randomRobot(2, 3, true));
  EXPECT_EQ(m.dofIndex("base_pitch"), 3);
  EXPECT_EQ(m.dofIndex("nope"), -1);
  EXPECT_EQ(m.inputIndex("wheel_2"), 2);
  EXPECT_TRUE(m.isAncestorOrSelf(0, 4));
  EXPECT_FALSE(m.isAncestorOrSelf(4, 0));
}

}  // namespace
}  // namespace aimpc::model
