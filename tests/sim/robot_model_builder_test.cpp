// The RobotModel built from the planning MJCF equals MuJoCo's own dynamics: mass matrix
// (mj_fullM), bias forces (qfrc_bias), site Jacobians (mj_jacSite) and forward dynamics
// (qacc, with the omniwheel map applied through qfrc_applied), at 200 seeded random states.
#include "aimpc/sim/robot_model_builder.h"

#include <gtest/gtest.h>

#include "aimpc/model/forward_dynamics.h"
#include "aimpc/model/frame_kinematics.h"
#include "aimpc/model/inverse_dynamics.h"
#include "aimpc/model/kinematics.h"
#include "aimpc/model/mass_matrix.h"
#include "aimpc/sim/planning_actuation.h"
#include "ballbot_fixture.h"
#include "temp_dir.h"

namespace aimpc::sim {
namespace {

using testing::PlanningModel;
using testing::RandomState;

constexpr int kStates = 200;

void setState(const mjModel* m, mjData* d, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  mju_copy(d->qpos, q.data(), m->nq);
  mju_copy(d->qvel, v.data(), m->nv);
}

TEST(RobotModelBuilder, PlanningModelStructure) {
  PlanningModel p;
  EXPECT_EQ(p.robot.nv(), 8);
  EXPECT_EQ(p.robot.nu(), 6);
  EXPECT_TRUE(p.robot.hasOmniwheels());
  const char* names[] = {"ball_x",    "ball_y",       "base_yaw",       "base_pitch",
                         "base_roll", "shoulder_yaw", "shoulder_pitch", "elbow"};
  for (int i = 0; i < 8; ++i)
    EXPECT_EQ(p.robot.dof(i).name, names[i]);
  EXPECT_NEAR(p.robot.totalMass(), 25.01, 1e-12);
  EXPECT_EQ(p.robot.input(0).kind, model::InputKind::kWheel);
  EXPECT_EQ(p.robot.input(3).kind, model::InputKind::kJoint);
  EXPECT_DOUBLE_EQ(p.robot.input(3).limit, 20.0);
  EXPECT_DOUBLE_EQ(p.robot.input(5).limit, 15.0);  // elbow: holds a 2 kg payload
}

TEST(RobotModelBuilder, MassMatrixEqualsMujoco) {
  PlanningModel p;
  RandomState rs(11);
  Eigen::MatrixXd mj_m(p.robot.nv(), p.robot.nv());
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = rs.q(p.robot), v = rs.v(p.robot);
    setState(p.mj.get(), p.mjd.get(), q, v);
    mj_forward(p.mj.get(), p.mjd.get());
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> full(p.robot.nv(),
                                                                                p.robot.nv());
    mj_fullM(p.mj.get(), full.data(), p.mjd->qM);
    mj_m = full;
    const Eigen::MatrixXd& m = model::massMatrix(p.robot, p.data, q);
    ASSERT_LT((m - mj_m).cwiseAbs().maxCoeff(), 1e-9) << "state " << s << "\n" << m - mj_m;
  }
}

TEST(RobotModelBuilder, BiasForcesEqualMujoco) {
  PlanningModel p;
  RandomState rs(12);
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = rs.q(p.robot), v = rs.v(p.robot);
    setState(p.mj.get(), p.mjd.get(), q, v);
    mj_forward(p.mj.get(), p.mjd.get());
    const Eigen::Map<const Eigen::VectorXd> mj_bias(p.mjd->qfrc_bias, p.robot.nv());
    const Eigen::VectorXd& bias = model::biasForces(p.robot, p.data, q, v);
    ASSERT_LT((bias - mj_bias).cwiseAbs().maxCoeff(), 1e-9) << "state " << s;
  }
}

TEST(RobotModelBuilder, GraspJacobiansEqualMujoco) {
  PlanningModel p;
  RandomState rs(13);
  const int site = mj_name2id(p.mj.get(), mjOBJ_SITE, "grasp");
  const int frame = p.robot.frameIndex("grasp");
  ASSERT_GE(frame, 0);
  const int nv = p.robot.nv();
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jp_mj(3, nv), jr_mj(3, nv);
  Eigen::MatrixXd jp(3, nv), jr(3, nv);
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = rs.q(p.robot), v = rs.v(p.robot);
    setState(p.mj.get(), p.mjd.get(), q, v);
    mj_forward(p.mj.get(), p.mjd.get());
    mj_jacSite(p.mj.get(), p.mjd.get(), jp_mj.data(), jr_mj.data(), site);
    model::forwardKinematics(p.robot, p.data, q);
    model::frameJacobians(p.robot, p.data, frame, jp, jr);
    ASSERT_LT((jp - jp_mj).cwiseAbs().maxCoeff(), 1e-9) << "state " << s;
    ASSERT_LT((jr - jr_mj).cwiseAbs().maxCoeff(), 1e-9) << "state " << s;
    const model::FramePose pose = model::framePose(p.robot, p.data, frame);
    const Eigen::Map<const Eigen::Vector3d> xpos(p.mjd->site_xpos + 3 * site);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> xmat(p.mjd->site_xmat +
                                                                              9 * site);
    ASSERT_LT((pose.translation - xpos).norm(), 1e-12);
    ASSERT_LT((pose.rotation - xmat).norm(), 1e-12);
  }
}

TEST(RobotModelBuilder, ForwardDynamicsEqualsMujocoWithWheelMap) {
  PlanningModel p;
  RandomState rs(14);
  PlanningActuation actuation(p.robot);
  ScopedControlCallback callback(actuation);
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = rs.q(p.robot), v = rs.v(p.robot), u = rs.u(p.robot);
    setState(p.mj.get(), p.mjd.get(), q, v);
    mju_copy(p.mjd->ctrl, u.data(), p.robot.nu());
    mj_forward(p.mj.get(), p.mjd.get());
    const Eigen::Map<const Eigen::VectorXd> qacc(p.mjd->qacc, p.robot.nv());
    ASSERT_TRUE(model::forwardDynamics(p.robot, p.data, q, v, u));
    ASSERT_LT((p.data.qdd - qacc).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + qacc.norm()))
        << "state " << s << "\nours " << p.data.qdd.transpose() << "\nmujoco " << qacc.transpose()
        << "\nu " << u.transpose() << " warn " << activeWarning(p.mjd.get());
  }
}

TEST(RobotModelBuilder, RejectsUnsupportedJointNamingIt) {
  const testing::UniqueTempDir dir("builder_ball_joint");
  const std::string path = dir.write(
      "ball_joint.xml", R"(<mujoco><worldbody><body name="b"><joint name="spin" type="ball"/>
    <geom size="0.1" mass="1"/></body></worldbody></mujoco>)");
  const MjModelPtr m = loadModel(path);
  try {
    buildRobotModel(m.get());
    FAIL() << "expected MujocoError";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'spin' is a ball joint"), std::string::npos)
        << e.what();
  }
}

TEST(RobotModelBuilder, RejectsMissingSiteNamingIt) {
  PlanningModel p;
  RobotModelOptions options;
  options.frames = {"no_such_site"};
  try {
    buildRobotModel(p.mj.get(), options);
    FAIL() << "expected MujocoError";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("site 'no_such_site' is missing"), std::string::npos);
  }
}

TEST(LoadModel, MalformedFileNamesPathAndReason) {
  const testing::UniqueTempDir dir("builder_malformed");
  const std::string path = dir.write("malformed.xml", "<mujoco><worldbody><body></worldbody>");
  try {
    loadModel(path);
    FAIL() << "expected MujocoError";
  } catch (const MujocoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("cannot load MJCF"), std::string::npos) << what;
  }
  EXPECT_THROW(loadModel((dir / "does_not_exist.xml").string()), MujocoError);
}

}  // namespace
}  // namespace aimpc::sim
