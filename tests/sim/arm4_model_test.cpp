// The second robot "arm4" (a fixed-base 4-joint arm, no ball): the RobotModel built from its
// planning MJCF (models/planning/arm4.xml) is the truth model's robot (models/truth/arm4.xml):
// mass matrix (mj_fullM), bias forces (qfrc_bias), the grasp site's Jacobian (mj_jacSite) and
// forward dynamics equal MuJoCo's at 200 seeded random states; it has no omniwheels and 4 joint
// inputs with the XML's torque limits; the augmented-Jacobian force estimate works on it (4 arm
// dofs, n_base = 0). The push scene (models/truth/arm4_push.xml) loads, has the inactive "grasp"
// connect, starts with the grasp site at the cart handle, and its cart slides with the declared
// damping and friction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "aimpc/interaction/augmented_jacobian_force.h"
#include "aimpc/model/forward_dynamics.h"
#include "aimpc/model/frame_kinematics.h"
#include "aimpc/model/inverse_dynamics.h"
#include "aimpc/model/kinematics.h"
#include "aimpc/model/mass_matrix.h"
#include "aimpc/model/robot_data.h"
#include "aimpc/sim/mujoco_handle.h"
#include "aimpc/sim/robot_model_builder.h"
#include "ballbot_fixture.h"

namespace aimpc::sim {
namespace {

using testing::RandomState;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr int kStates = 200;
constexpr const char* kJoints[] = {"shoulder_yaw", "shoulder_pitch", "elbow", "wrist_pitch"};
constexpr const char* kMotors[] = {"shoulder_yaw_motor", "shoulder_pitch_motor", "elbow_motor",
                                   "wrist_pitch_motor"};
constexpr double kLimits[] = {40.0, 40.0, 20.0, 10.0};  // [N m]
// The push scene's initial arm pose (keyframe "push_start") [rad].
constexpr double kPushPose[] = {0.0, 0.3, 1.5, -0.2};

std::string planningPath() {
  return modelsDirectory() + "/planning/arm4.xml";
}
std::string truthPath() {
  return modelsDirectory() + "/truth/arm4.xml";
}
std::string pushPath() {
  return modelsDirectory() + "/truth/arm4_push.xml";
}

// The planning RobotModel and the truth MuJoCo model side by side.
struct Arm4 {
  MjModelPtr planning_mj = loadModel(planningPath());
  model::RobotModel robot = buildRobotModel(planning_mj.get());
  model::RobotData data{robot};
  MjModelPtr truth = loadModel(truthPath());
  MjDataPtr d = makeData(truth.get());
  void setState(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    mju_copy(d->qpos, q.data(), truth->nq);
    mju_copy(d->qvel, v.data(), truth->nv);
  }
};

Eigen::Vector3d siteXpos(const mjData* d, int site) {
  return Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
}

TEST(Arm4Model, PlanningModelStructure) {
  Arm4 a;
  ASSERT_EQ(a.robot.nv(), 4);
  EXPECT_FALSE(a.robot.hasOmniwheels());
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.robot.dof(i).name, kJoints[i]);
    EXPECT_EQ(a.robot.dof(i).type, model::JointType::kRevolute);
    EXPECT_TRUE(a.robot.dof(i).limited) << kJoints[i];
    EXPECT_EQ(a.robot.dof(i).parent, i - 1) << kJoints[i];  // a serial chain on the world
  }
  EXPECT_LT((a.robot.dof(0).axis - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  for (int i = 1; i < 4; ++i)
    EXPECT_LT((a.robot.dof(i).axis - Eigen::Vector3d::UnitY()).norm(), 1e-12) << kJoints[i];
  // shoulder yaw on the pedestal top, shoulder pitch 0.75 above the floor
  EXPECT_LT((a.robot.dof(0).placement_translation - Eigen::Vector3d(0, 0, 0.70)).norm(), 1e-12);
  EXPECT_LT((a.robot.dof(1).placement_translation - Eigen::Vector3d(0, 0, 0.05)).norm(), 1e-12);
  // moving mass: shoulder 1.0 + upper arm 1.5 + forearm 1.0 + wrist/gripper 0.6 (the pedestal
  // is fixed to the world)
  EXPECT_NEAR(a.robot.totalMass(), 4.1, 1e-12);
  ASSERT_EQ(a.robot.nu(), 4);
  for (int k = 0; k < 4; ++k) {
    const auto& in = a.robot.input(k);
    EXPECT_EQ(in.name, kMotors[k]);
    EXPECT_EQ(in.kind, model::InputKind::kJoint);
    EXPECT_EQ(in.index, k);
    EXPECT_DOUBLE_EQ(in.gear, 1.0);
    EXPECT_DOUBLE_EQ(in.limit, kLimits[k]);
  }
  EXPECT_GE(a.robot.frameIndex("grasp"), 0);
  // the planning model has no ballbot pieces at all
  EXPECT_LT(mj_name2id(a.planning_mj.get(), mjOBJ_NUMERIC, "aimpc_ball_radius"), 0);
  EXPECT_EQ(a.planning_mj->nnumeric, 0);
  EXPECT_TRUE(a.planning_mj->opt.disableflags & mjDSBL_CONTACT);

  // the truth model: same joints at the same addresses, same actuators in the same order
  ASSERT_EQ(a.truth->nq, 4);
  ASSERT_EQ(a.truth->nv, 4);
  ASSERT_EQ(a.truth->nu, 4);
  EXPECT_DOUBLE_EQ(a.truth->opt.timestep, 0.001);
  for (int i = 0; i < 4; ++i) {
    const int j = mj_name2id(a.truth.get(), mjOBJ_JOINT, kJoints[i]);
    ASSERT_GE(j, 0) << kJoints[i];
    EXPECT_EQ(a.truth->jnt_qposadr[j], i);
    EXPECT_EQ(a.truth->jnt_dofadr[j], i);
    EXPECT_DOUBLE_EQ(a.truth->jnt_range[2 * j], a.robot.dof(i).lower);
    EXPECT_DOUBLE_EQ(a.truth->jnt_range[2 * j + 1], a.robot.dof(i).upper);
    EXPECT_EQ(mj_name2id(a.truth.get(), mjOBJ_ACTUATOR, kMotors[i]), i);
    EXPECT_DOUBLE_EQ(a.truth->actuator_ctrlrange[2 * i + 1], kLimits[i]);
  }
  EXPECT_GE(mj_name2id(a.truth.get(), mjOBJ_BODY, "gripper"), 0);
  EXPECT_GE(mj_name2id(a.truth.get(), mjOBJ_SITE, "grasp"), 0);
  EXPECT_GE(mj_name2id(a.truth.get(), mjOBJ_GEOM, "floor"), 0);
  // the arm straight up: the grasp point 0.75 + 0.35 + 0.30 + 0.12 above the floor
  mj_forward(a.truth.get(), a.d.get());
  const int site = mj_name2id(a.truth.get(), mjOBJ_SITE, "grasp");
  EXPECT_LT((siteXpos(a.d.get(), site) - Eigen::Vector3d(0, 0, 1.52)).norm(), 1e-12);
  EXPECT_EQ(a.d->ncon, 0);  // the arm never touches the floor
}

TEST(Arm4Model, MassMatrixEqualsTruthMujoco) {
  Arm4 a;
  RandomState rs(41);
  const int nv = a.robot.nv();
  RowMatrix full(nv, nv);
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = rs.q(a.robot), v = rs.v(a.robot);
    a.setState(q, v);
    mj_forward(a.truth.get(), a.d.get());
    mj_fullM(a.truth.get(), full.data(), a.d->qM);
    const Eigen::MatrixXd& m = model::massMatrix(a.robot, a.data, q);
    ASSERT_LT((m - Eigen::MatrixXd(full)).cwiseAbs().maxCoeff(), 1e-9) << "state " << s << "\n"
                                                                       << m - Eigen::MatrixXd(full);
  }
}

TEST(Arm4Model, BiasForcesEqualTruthMujoco) {
  Arm4 a;
  RandomState rs(42);
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = rs.q(a.robot), v = rs.v(a.robot);
    a.setState(q, v);
    mj_forward(a.truth.get(), a.d.get());
    const Eigen::Map<const Eigen::VectorXd> mj_bias(a.d->qfrc_bias, a.robot.nv());
    const Eigen::VectorXd& bias = model::biasForces(a.robot, a.data, q, v);
    ASSERT_LT((bias - mj_bias).cwiseAbs().maxCoeff(), 1e-9)
        << "state " << s << "\nours " << bias.transpose() << "\nmujoco " << mj_bias.transpose();
  }
}

TEST(Arm4Model, GraspJacobianAndPoseEqualTruthMujoco) {
  Arm4 a;
  RandomState rs(43);
  const int site = mj_name2id(a.truth.get(), mjOBJ_SITE, "grasp");
  const int frame = a.robot.frameIndex("grasp");
  ASSERT_GE(site, 0);
  ASSERT_GE(frame, 0);
  const int nv = a.robot.nv();
  RowMatrix jp_mj(3, nv), jr_mj(3, nv);
  Eigen::MatrixXd jp(3, nv), jr(3, nv);
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = rs.q(a.robot), v = rs.v(a.robot);
    a.setState(q, v);
    mj_forward(a.truth.get(), a.d.get());
    mj_jacSite(a.truth.get(), a.d.get(), jp_mj.data(), jr_mj.data(), site);
    model::forwardKinematics(a.robot, a.data, q);
    model::frameJacobians(a.robot, a.data, frame, jp, jr);
    ASSERT_LT((jp - Eigen::MatrixXd(jp_mj)).cwiseAbs().maxCoeff(), 1e-9) << "state " << s;
    ASSERT_LT((jr - Eigen::MatrixXd(jr_mj)).cwiseAbs().maxCoeff(), 1e-9) << "state " << s;
    const model::FramePose pose = model::framePose(a.robot, a.data, frame);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> xmat(a.d->site_xmat +
                                                                              9 * site);
    ASSERT_LT((pose.translation - siteXpos(a.d.get(), site)).norm(), 1e-12) << "state " << s;
    ASSERT_LT((pose.rotation - xmat).norm(), 1e-12) << "state " << s;
  }
}

TEST(Arm4Model, ForwardDynamicsEqualsTruthMujoco) {
  Arm4 a;
  a.truth->opt.disableflags |= mjDSBL_LIMIT;  // joint ranges are not part of the planning model
  RandomState rs(44);
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = rs.q(a.robot), v = rs.v(a.robot), u = rs.u(a.robot);
    a.setState(q, v);
    mju_copy(a.d->ctrl, u.data(), a.truth->nu);  // same actuator order, gear 1
    mj_forward(a.truth.get(), a.d.get());
    EXPECT_EQ(activeWarning(a.d.get()), "");
    const Eigen::Map<const Eigen::VectorXd> qacc(a.d->qacc, a.robot.nv());
    ASSERT_TRUE(model::forwardDynamics(a.robot, a.data, q, v, u));
    ASSERT_LT((a.data.qdd - qacc).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + qacc.norm()))
        << "state " << s << "\nours " << a.data.qdd.transpose() << "\nmujoco " << qacc.transpose();
  }
}

// A force on the grasp point, mapped to joint torques by MuJoCo (mj_applyFT), is recovered by the
// augmented-Jacobian estimate with 4 arm dofs and no base (least squares, exact for J^T f).
TEST(Arm4Model, AugmentedJacobianForceRecoversAGraspForce) {
  Arm4 a;
  RandomState rs(45);
  const int site = mj_name2id(a.truth.get(), mjOBJ_SITE, "grasp");
  const int gripper = mj_name2id(a.truth.get(), mjOBJ_BODY, "gripper");
  const int frame = a.robot.frameIndex("grasp");
  const int nv = a.robot.nv();
  Eigen::MatrixXd jp(3, nv), jr(3, nv);
  Eigen::VectorXd tau(nv);
  int tested = 0;
  for (int s = 0; s < 50; ++s) {
    const Eigen::VectorXd q = rs.q(a.robot);
    a.setState(q, Eigen::VectorXd::Zero(nv));
    mj_forward(a.truth.get(), a.d.get());
    Eigen::Vector3d f(10.0 * rs.uni(rs.rng), 10.0 * rs.uni(rs.rng), 10.0 * rs.uni(rs.rng));
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
    Eigen::Vector3d point = siteXpos(a.d.get(), site);
    tau.setZero();
    mj_applyFT(a.truth.get(), a.d.get(), f.data(), torque.data(), point.data(), gripper,
               tau.data());
    model::forwardKinematics(a.robot, a.data, q);
    model::frameJacobians(a.robot, a.data, frame, jp, jr);
    ASSERT_LT((tau - jp.transpose() * f).cwiseAbs().maxCoeff(), 1e-9) << "state " << s;
    Eigen::Vector3d lambda;
    if (!interaction::augmentedJacobianForce(jp, tau, 0, lambda)) continue;  // near-singular
    ++tested;
    EXPECT_LT((lambda - f).cwiseAbs().maxCoeff(), 1e-8) << "state " << s;
  }
  EXPECT_GT(tested, 45);
}

TEST(Arm4Push, LoadsWithInactiveGraspAndStartsAtTheHandle) {
  const MjModelPtr m = loadModel(pushPath());
  const MjDataPtr d = makeData(m.get());
  ASSERT_EQ(m->nq, 5);
  ASSERT_EQ(m->nv, 5);
  ASSERT_EQ(m->nu, 4);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
  // the arm as in truth/arm4.xml: joints first, actuators in the planning input order
  for (int i = 0; i < 4; ++i) {
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, kJoints[i]);
    ASSERT_GE(j, 0) << kJoints[i];
    EXPECT_EQ(m->jnt_qposadr[j], i);
    EXPECT_EQ(mj_name2id(m.get(), mjOBJ_ACTUATOR, kMotors[i]), i);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * i + 1], kLimits[i]);
  }
  // the cart on its rail
  const int slide = mj_name2id(m.get(), mjOBJ_JOINT, "cart_slide");
  const int cart = mj_name2id(m.get(), mjOBJ_BODY, "cart");
  ASSERT_GE(slide, 0);
  ASSERT_GE(cart, 0);
  EXPECT_EQ(m->jnt_type[slide], mjJNT_SLIDE);
  EXPECT_EQ(m->jnt_qposadr[slide], 4);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[slide]], 10.0);
  EXPECT_DOUBLE_EQ(m->dof_frictionloss[m->jnt_dofadr[slide]], 3.0);
  EXPECT_DOUBLE_EQ(m->body_mass[cart], 2.0);
  // the grasp equality: connect, gripper -> cart, anchor = the grasp site, off when compiled
  const int eq = mj_name2id(m.get(), mjOBJ_EQUALITY, "grasp");
  const int gripper = mj_name2id(m.get(), mjOBJ_BODY, "gripper");
  const int grasp = mj_name2id(m.get(), mjOBJ_SITE, "grasp");
  const int handle = mj_name2id(m.get(), mjOBJ_SITE, "cart_handle");
  ASSERT_GE(eq, 0);
  ASSERT_GE(grasp, 0);
  ASSERT_GE(handle, 0);
  EXPECT_EQ(m->eq_type[eq], mjEQ_CONNECT);
  EXPECT_EQ(m->eq_obj1id[eq], gripper);
  EXPECT_EQ(m->eq_obj2id[eq], cart);
  EXPECT_EQ(m->eq_active[eq], 0);
  EXPECT_EQ(m->site_bodyid[grasp], gripper);
  for (int k = 0; k < 3; ++k)
    EXPECT_DOUBLE_EQ(m->eq_data[mjNEQDATA * eq + k], m->site_pos[3 * grasp + k]);
  // the initial pose: keyframe "push_start", grasp site at the handle
  const int key = mj_name2id(m.get(), mjOBJ_KEY, "push_start");
  ASSERT_GE(key, 0);
  for (int i = 0; i < 4; ++i)
    EXPECT_DOUBLE_EQ(m->key_qpos[m->nq * key + i], kPushPose[i]);
  EXPECT_DOUBLE_EQ(m->key_qpos[m->nq * key + 4], 0.0);
  mj_resetDataKeyframe(m.get(), d.get(), key);
  mj_forward(m.get(), d.get());
  const double gap = (siteXpos(d.get(), grasp) - siteXpos(d.get(), handle)).norm();
  EXPECT_LT(gap, 1e-3);
  std::cout << "grasp site at the push pose: " << siteXpos(d.get(), grasp).transpose()
            << ", handle gap " << gap << " m\n";
  EXPECT_EQ(d->ncon, 0);  // nothing touches: the cart, handle and rail are visual only
}

// Gravity compensation of the arm through its motors (ctrl = the arm part of qfrc_bias).
void holdArm(mjData* d) {
  for (int i = 0; i < 4; ++i)
    d->ctrl[i] = d->qfrc_bias[i];
}

// A constant force F along the rail: steady speed (F - frictionloss) / damping, within 5 %; a
// force below the Coulomb friction leaves the cart (almost) at rest.
TEST(Arm4Push, CartSlidesWithTheDeclaredDampingAndFriction) {
  const MjModelPtr m = loadModel(pushPath());
  const int slide = mj_name2id(m.get(), mjOBJ_JOINT, "cart_slide");
  const int dof = m->jnt_dofadr[slide];
  const double damping = m->dof_damping[dof], friction = m->dof_frictionloss[dof];
  for (const double force : {5.0, 8.0, 13.0, 2.0}) {
    const MjDataPtr d = makeData(m.get());
    mj_resetDataKeyframe(m.get(), d.get(), mj_name2id(m.get(), mjOBJ_KEY, "push_start"));
    mj_forward(m.get(), d.get());
    const int steps = 3000;  // 3 s = 15 time constants (2 kg / 10 N s/m = 0.2 s)
    double v_mean = 0.0;
    int n_mean = 0;
    for (int k = 0; k < steps; ++k) {
      holdArm(d.get());
      d->qfrc_applied[dof] = force;
      mj_step(m.get(), d.get());
      ASSERT_EQ(activeWarning(d.get()), "") << "F " << force;
      if (k >= steps - 500) {
        v_mean += d->qvel[dof];
        ++n_mean;
      }
    }
    v_mean /= n_mean;
    const double expected = std::max(force - friction, 0.0) / damping;
    std::cout << "F " << force << " N: steady speed " << v_mean << " m/s, expected " << expected
              << "\n";
    if (expected > 0.0)
      EXPECT_NEAR(v_mean, expected, 0.05 * expected) << "F " << force;
    else
      EXPECT_LT(std::abs(v_mean), 0.01) << "F " << force;
  }
}

// With the grasp activated as aimpc does (eq_data's cart-frame point filled from the current
// poses), the grasp point follows the handle while the cart is pushed.
TEST(Arm4Push, ActivatedGraspHoldsTheHandle) {
  const MjModelPtr m = loadModel(pushPath());
  const MjDataPtr d = makeData(m.get());
  mj_resetDataKeyframe(m.get(), d.get(), mj_name2id(m.get(), mjOBJ_KEY, "push_start"));
  mj_forward(m.get(), d.get());
  const int eq = mj_name2id(m.get(), mjOBJ_EQUALITY, "grasp");
  const int cart = mj_name2id(m.get(), mjOBJ_BODY, "cart");
  const int grasp = mj_name2id(m.get(), mjOBJ_SITE, "grasp");
  const int handle = mj_name2id(m.get(), mjOBJ_SITE, "cart_handle");
  const int dof = m->jnt_dofadr[mj_name2id(m.get(), mjOBJ_JOINT, "cart_slide")];
  // the grasp point in the cart frame
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r_cart(d->xmat + 9 * cart);
  const Eigen::Map<const Eigen::Vector3d> p_cart(d->xpos + 3 * cart);
  Eigen::Map<Eigen::Vector3d>(m->eq_data + mjNEQDATA * eq + 3) =
      r_cart.transpose() * (siteXpos(d.get(), grasp) - p_cart);
  m->eq_active[eq] = 1;
  double max_gap = 0.0;
  for (int k = 0; k < 1000; ++k) {
    holdArm(d.get());
    d->qfrc_applied[dof] = 5.0;  // pushes the cart away; the arm follows
    mj_step(m.get(), d.get());
    ASSERT_EQ(activeWarning(d.get()), "");
    max_gap = std::max(max_gap, (siteXpos(d.get(), grasp) - siteXpos(d.get(), handle)).norm());
  }
  EXPECT_GT(d->qpos[4], 0.02);  // the cart moved
  EXPECT_LT(max_gap, 2e-3);
}

}  // namespace
}  // namespace aimpc::sim
