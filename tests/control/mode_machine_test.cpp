// ModeMachine (control/mode_machine.h): the transitions the tasks use and the abort path.
#include "aimpc/control/mode_machine.h"

#include <gtest/gtest.h>

#include <string>

namespace aimpc::control {
namespace {

TEST(ModeMachine, GraspingTaskBalancesThenGraspsForOneTickThenInteractsThenHolds) {
  ModeMachine m;
  EXPECT_EQ(m.step(-0.5, true, false), Mode::kBalance);
  EXPECT_FALSE(m.grasping());
  EXPECT_FALSE(m.taskActive());
  EXPECT_EQ(m.step(0.0, true, false), Mode::kGrasp);
  EXPECT_TRUE(m.grasping());
  EXPECT_TRUE(m.taskActive());
  EXPECT_EQ(m.step(0.001, true, false), Mode::kInteract);
  EXPECT_EQ(m.step(0.002, true, false), Mode::kInteract);
  EXPECT_EQ(m.step(5.0, true, true), Mode::kHold);
  EXPECT_TRUE(m.grasping()) << "the object stays held";
  EXPECT_EQ(m.step(6.0, true, true), Mode::kHold);
}

TEST(ModeMachine, TaskWithoutGraspApproachesThenHoldsWithTheGripperOpen) {
  ModeMachine m;
  EXPECT_EQ(m.step(-1e-3, false, false), Mode::kBalance);
  EXPECT_EQ(m.step(0.0, false, false), Mode::kApproach);
  EXPECT_FALSE(m.grasping());
  EXPECT_EQ(m.step(4.0, false, true), Mode::kHold);
  EXPECT_FALSE(m.grasping());
}

TEST(ModeMachine, GraspLaterApproachesWithTheGripperOpenThenGraspsAtItsTime) {
  ModeMachine m;
  EXPECT_EQ(m.step(-1e-3, true, false, 2.0), Mode::kBalance);
  EXPECT_EQ(m.step(0.0, true, false, 2.0), Mode::kApproach);
  EXPECT_FALSE(m.grasping());
  EXPECT_TRUE(m.taskActive());
  // a motion that is "done" before the grasp (nothing started yet) does not end the approach
  EXPECT_EQ(m.step(1.999, true, true, 2.0), Mode::kApproach);
  EXPECT_FALSE(m.grasping());
  EXPECT_EQ(m.step(2.0, true, false, 2.0), Mode::kGrasp);
  EXPECT_TRUE(m.grasping());
  EXPECT_EQ(m.step(2.001, true, false, 2.0), Mode::kInteract);
  EXPECT_EQ(m.step(8.0, true, true, 2.0), Mode::kHold);
  EXPECT_TRUE(m.grasping());
}

TEST(ModeMachine, AbortDuringTheApproachStopsWithoutEverGrasping) {
  ModeMachine m;
  m.step(0.0, true, false, 2.0);
  m.abort();
  EXPECT_EQ(m.step(0.5, true, false, 2.0), Mode::kStop);
  EXPECT_EQ(m.step(3.0, true, false, 2.0), Mode::kStop);
  EXPECT_FALSE(m.grasping());
}

TEST(ModeMachine, AbortWhileHoldingReleasesForOneTickThenStops) {
  ModeMachine m;
  m.step(0.0, true, false);
  m.step(0.1, true, false);
  m.abort();
  EXPECT_TRUE(m.aborted());
  EXPECT_EQ(m.mode(), Mode::kInteract) << "takes effect at the next tick";
  EXPECT_EQ(m.step(0.15, true, false), Mode::kRelease);
  EXPECT_FALSE(m.grasping()) << "release opens the gripper";
  EXPECT_FALSE(m.taskActive());
  EXPECT_EQ(m.step(0.2, true, false), Mode::kStop);
  EXPECT_EQ(m.step(9.0, true, true), Mode::kStop) << "nothing leaves stop";
  m.abort();
  EXPECT_EQ(m.step(9.1, true, true), Mode::kStop);
}

TEST(ModeMachine, AbortWithoutAGraspStopsAtTheNextTick) {
  ModeMachine m;
  m.step(-1.0, true, false);
  m.abort();
  EXPECT_EQ(m.step(-0.999, true, false), Mode::kStop);
  EXPECT_EQ(m.step(0.0, true, false), Mode::kStop) << "an aborted task never starts";
}

TEST(ModeMachine, EveryModeHasAName) {
  for (Mode mode : {Mode::kBalance, Mode::kApproach, Mode::kGrasp, Mode::kInteract, Mode::kHold,
                    Mode::kRelease, Mode::kStop})
    EXPECT_NE(std::string(toString(mode)), "unknown");
}

}  // namespace
}  // namespace aimpc::control
