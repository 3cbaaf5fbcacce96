// The door scene (models/truth/door.xml) and its overrides: the light and heavy doors need
// 10-15 N and 20-25 N at the handle to open at the nominal speed (a time-optimal 70 deg profile,
// 0.25 rad/s, 0.25 rad/s^2, tracked by a stiff PD force on the handle with the robot held
// still); applyDoorParameters changes what it claims and rejects bad values; doorTruth;
// frameContacts; the grasp site starts at the handle.
#include "aimpc/sim/door_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "aimpc/sim/mujoco_handle.h"

namespace aimpc::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTarget = 70.0 * kPi / 180.0;  // [rad]
constexpr double kMaxRate = 0.25;               // [rad/s]
constexpr double kMaxAcc = 0.25;                // [rad/s^2]

// Rest-to-rest time-optimal (bang-coast-bang) profile from 0 to distance.
struct Trapezoid {
  double distance, vmax, amax, ta = 0.0, tc = 0.0;
  Trapezoid(double d, double v, double a) : distance(d), vmax(v), amax(a) {
    ta = vmax / amax;
    if (amax * ta * ta > distance) {  // triangular
      ta = std::sqrt(distance / amax);
      vmax = amax * ta;
    } else {
      tc = (distance - amax * ta * ta) / vmax;
    }
  }
  double duration() const { return 2.0 * ta + tc; }
  void at(double t, double& p, double& v) const {
    const double T = duration();
    if (t <= 0.0) {
      p = v = 0.0;
    } else if (t < ta) {
      p = 0.5 * amax * t * t;
      v = amax * t;
    } else if (t < ta + tc) {
      p = 0.5 * amax * ta * ta + vmax * (t - ta);
      v = vmax;
    } else if (t < T) {
      const double s = T - t;
      p = distance - 0.5 * amax * s * s;
      v = amax * s;
    } else {
      p = distance;
      v = 0.0;
    }
  }
};

int jointQpos(const mjModel* m, const char* name) {
  const int j = mj_name2id(m, mjOBJ_JOINT, name);
  EXPECT_GE(j, 0) << name;
  return m->jnt_qposadr[j];
}

// Ball at the origin, base upright, arm 0 / 0.3 / 0.6, door closed, at rest; mj_forward.
void setStart(const mjModel* m, mjData* d) {
  mj_resetData(m, d);
  const int ball = jointQpos(m, "ball_free");
  d->qpos[ball + 0] = 0.0;
  d->qpos[ball + 1] = 0.0;
  d->qpos[ball + 2] = 0.125;
  d->qpos[jointQpos(m, "shoulder_yaw")] = 0.0;
  d->qpos[jointQpos(m, "shoulder_pitch")] = 0.3;
  d->qpos[jointQpos(m, "elbow")] = 0.6;
  mj_forward(m, d);
}

struct OpeningResult {
  double mean_coast_force = 0.0;  // [N] mean tangential handle force, constant-velocity phase
  double peak_force = 0.0;        // [N] max |force| over the motion
  double final_angle = 0.0;       // [rad] 1 s after the profile ends
  double max_error = 0.0;         // [rad] max |reference - angle| over the motion
  std::string warning;
};

// Drives the door along the nominal profile with a PD force applied at the handle (tangential,
// through xfrc_applied on the leaf); the robot is held at its start state every step (the door
// is independent of it: the grasp is inactive and the leaf collides with nothing).
OpeningResult openDoor(const mjModel* m) {
  MjDataPtr data = makeData(m);
  mjData* d = data.get();
  setStart(m, d);
  const int leaf = mj_name2id(m, mjOBJ_BODY, "door_leaf");
  const int hinge = mj_name2id(m, mjOBJ_JOINT, "door_hinge");
  const int handle = mj_name2id(m, mjOBJ_SITE, "door_handle");
  const int qa = m->jnt_qposadr[hinge], va = m->jnt_dofadr[hinge];
  const std::vector<double> q0(d->qpos, d->qpos + m->nq);

  constexpr double kp = 3000.0, kd = 300.0;  // [N/rad], [N s/rad] at the handle
  const Trapezoid profile(kTarget, kMaxRate, kMaxAcc);
  const double T = profile.duration();
  OpeningResult r;
  double coast_sum = 0.0;
  int coast_n = 0;
  while (d->time < T + 1.0) {
    mj_step1(m, d);  // kinematics at the current qpos
    double ref = 0.0, rate_ref = 0.0;
    profile.at(d->time, ref, rate_ref);
    const double theta = d->qpos[qa], rate = d->qvel[va];
    const double f = kp * (ref - theta) + kd * (rate_ref - rate);
    // tangential direction at the handle: z x (handle - hinge) / r
    const mjtNum* p = d->site_xpos + 3 * handle;
    const mjtNum* c = d->xanchor + 3 * hinge;
    const double rx = p[0] - c[0], ry = p[1] - c[1], rn = std::hypot(rx, ry);
    const mjtNum force[3] = {-ry / rn * f, rx / rn * f, 0.0};
    mjtNum arm[3], torque[3];
    mju_sub3(arm, p, d->xipos + 3 * leaf);
    mju_cross(torque, arm, force);
    mju_zero(d->xfrc_applied, 6 * m->nbody);
    mju_copy3(d->xfrc_applied + 6 * leaf, force);
    mju_copy3(d->xfrc_applied + 6 * leaf + 3, torque);
    if (d->time <= T) {
      r.peak_force = std::max(r.peak_force, std::abs(f));
      r.max_error = std::max(r.max_error, std::abs(ref - theta));
      if (d->time > profile.ta + 0.1 && d->time < profile.ta + profile.tc) {
        coast_sum += f;
        ++coast_n;
      }
    }
    mj_step2(m, d);
    if (r.warning.empty()) r.warning = activeWarning(d);
    // hold the robot where it started
    for (int i = 0; i < m->nq; ++i)
      if (i != qa) d->qpos[i] = q0[i];
    for (int i = 0; i < m->nv; ++i)
      if (i != va) d->qvel[i] = 0.0;
  }
  r.mean_coast_force = coast_sum / coast_n;
  r.final_angle = d->qpos[qa];
  return r;
}

void expectOpens(const char* name, const mjModel* m, double lo, double hi) {
  const OpeningResult r = openDoor(m);
  std::cout << name << " door: mean coast force " << r.mean_coast_force << " N, peak "
            << r.peak_force << " N, max tracking error " << r.max_error * 180.0 / kPi
            << " deg, final angle " << r.final_angle * 180.0 / kPi << " deg\n";
  EXPECT_TRUE(r.warning.empty()) << r.warning;
  EXPECT_NEAR(r.final_angle, kTarget, 0.5 * kPi / 180.0);
  EXPECT_LT(r.max_error, 1.0 * kPi / 180.0);
  EXPECT_GE(r.mean_coast_force, lo);
  EXPECT_LE(r.mean_coast_force, hi);
  // the peak (end of the acceleration phase, friction + damping + inertia) stays near the band
  EXPECT_GE(r.peak_force, r.mean_coast_force);
  EXPECT_LE(r.peak_force, hi + 1.0);
}

TEST(DoorScene, LightDoorNeedsTenToFifteenNewtons) {
  MjModelPtr m = loadModel(doorModelPath());
  expectOpens("light", m.get(), 10.0, 15.0);
}

TEST(DoorScene, HeavyDoorNeedsTwentyToTwentyFiveNewtons) {
  MjModelPtr m = loadModel(doorModelPath());
  applyDoorParameters(m.get(), heavyDoorParameters());
  expectOpens("heavy", m.get(), 20.0, 25.0);
}

// The hinge-axis entry of MuJoCo's joint-space inertia at the start state.
double hingeInertia(const mjModel* m) {
  MjDataPtr d = makeData(m);
  setStart(m, d.get());
  std::vector<mjtNum> full(m->nv * m->nv);
  mj_fullM(m, full.data(), d->qM);
  const int dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "door_hinge")];
  return full[dof * m->nv + dof];
}

// Squared xy distance of a body's COM from the hinge axis at the start state.
double axisDistance2(const mjModel* m, const char* body) {
  MjDataPtr d = makeData(m);
  setStart(m, d.get());
  const int b = mj_name2id(m, mjOBJ_BODY, body);
  const int j = mj_name2id(m, mjOBJ_JOINT, "door_hinge");
  const double dx = d->xipos[3 * b] - d->xanchor[3 * j];
  const double dy = d->xipos[3 * b + 1] - d->xanchor[3 * j + 1];
  return dx * dx + dy * dy;
}

TEST(DoorScene, BoxAndLeafMassChangeTheHingeInertiaByMassTimesDistanceSquared) {
  MjModelPtr m = loadModel(doorModelPath());
  const double i0 = hingeInertia(m.get());
  // box: uniform 0.2 m cube, its own inertia about a vertical axis m (0.1^2 + 0.1^2) / 3
  const double d2_box = axisDistance2(m.get(), "door_box");
  DoorSceneParameters p;
  p.box_mass = 4.2;
  applyDoorParameters(m.get(), p);
  const int box = mj_name2id(m.get(), mjOBJ_BODY, "door_box");
  EXPECT_DOUBLE_EQ(m->body_mass[box], 4.2);
  const double i1 = hingeInertia(m.get());
  EXPECT_NEAR(i1 - i0, (4.2 - 1.5) * (d2_box + 0.02 / 3.0), 1e-9);
  // leaf: uniform slab 0.04 x 0.85 x 2.0, own inertia m (0.02^2 + 0.425^2) / 3
  const double d2_leaf = axisDistance2(m.get(), "door_leaf");
  p = {};
  p.leaf_mass = 15.0;
  applyDoorParameters(m.get(), p);
  const double i2 = hingeInertia(m.get());
  EXPECT_NEAR(i2 - i1, (15.0 - 10.0) * (d2_leaf + (0.02 * 0.02 + 0.425 * 0.425) / 3.0), 1e-9);
  const int leaf = mj_name2id(m.get(), mjOBJ_BODY, "door_leaf");
  EXPECT_NEAR(m->body_subtreemass[leaf], 15.0 + 4.2, 1e-12);
  EXPECT_NEAR(m->body_subtreemass[0], m->body_subtreemass[1] + 19.2, 1e-12);  // ball + door
}

TEST(DoorScene, HingeParametersAndBoxPosition) {
  MjModelPtr m = loadModel(doorModelPath());
  const int j = mj_name2id(m.get(), mjOBJ_JOINT, "door_hinge");
  const int dof = m->jnt_dofadr[j];
  EXPECT_DOUBLE_EQ(m->dof_damping[dof], 18.0);
  EXPECT_DOUBLE_EQ(m->dof_frictionloss[dof], 5.0);
  EXPECT_DOUBLE_EQ(m->jnt_stiffness[j], 0.0);
  DoorSceneParameters p;
  p.hinge_damping = 7.0;
  p.hinge_frictionloss = 2.0;
  p.hinge_stiffness = 3.0;
  p.box_position = Eigen::Vector3d(0.2, -0.3, 1.4);
  applyDoorParameters(m.get(), p);
  EXPECT_DOUBLE_EQ(m->dof_damping[dof], 7.0);
  EXPECT_DOUBLE_EQ(m->dof_frictionloss[dof], 2.0);
  EXPECT_DOUBLE_EQ(m->jnt_stiffness[j], 3.0);
  MjDataPtr d = makeData(m.get());
  setStart(m.get(), d.get());
  const int box = mj_name2id(m.get(), mjOBJ_BODY, "door_box");
  const int leaf = mj_name2id(m.get(), mjOBJ_BODY, "door_leaf");
  EXPECT_NEAR(d->xpos[3 * box + 0] - d->xpos[3 * leaf + 0], 0.2, 1e-12);
  EXPECT_NEAR(d->xpos[3 * box + 1] - d->xpos[3 * leaf + 1], -0.3, 1e-12);
  EXPECT_NEAR(d->xpos[3 * box + 2] - d->xpos[3 * leaf + 2], 1.4, 1e-12);
  // the spring pulls an open door back (stiffness 3 N m/rad at 0.5 rad: -1.5 N m)
  d->qpos[m->jnt_qposadr[j]] = 0.5;
  mj_forward(m.get(), d.get());
  EXPECT_NEAR(d->qfrc_passive[dof], -1.5, 1e-12);
}

double geomY(const mjModel* m, const char* name, double sign) {
  const int g = mj_name2id(m, mjOBJ_GEOM, name);
  return m->geom_pos[3 * g + 1] + sign * m->geom_size[3 * g + 1];
}

TEST(DoorScene, GeometryOverridesMoveLeafHingeAndFrameTogether) {
  MjModelPtr m = loadModel(doorModelPath());
  MjDataPtr d0 = makeData(m.get());
  setStart(m.get(), d0.get());
  const DoorTruth t0 = doorTruth(m.get(), d0.get());
  const double latch_inner0 = geomY(m.get(), "door_frame_post_right", +1.0);
  const double hinge_inner0 = geomY(m.get(), "door_frame_post_left", -1.0);
  const int lintel = mj_name2id(m.get(), mjOBJ_GEOM, "door_frame_lintel");
  const double lintel_bottom0 = m->geom_pos[3 * lintel + 2] - m->geom_size[3 * lintel + 2];
  const double lintel_top0 = m->geom_pos[3 * lintel + 2] + m->geom_size[3 * lintel + 2];

  DoorSceneParameters p;
  p.leaf_width = 0.95;
  p.leaf_height = 2.1;
  p.handle_radius = 0.80;
  applyDoorParameters(m.get(), p);
  MjDataPtr d = makeData(m.get());
  setStart(m.get(), d.get());
  const DoorTruth t = doorTruth(m.get(), d.get());
  // the handle stays, the hinge moves 5 cm further left
  EXPECT_NEAR((t.handle - t0.handle).norm(), 0.0, 1e-12);
  EXPECT_NEAR(t.radius, 0.80, 1e-12);
  EXPECT_NEAR(t.hinge.x(), t0.hinge.x(), 1e-12);
  EXPECT_NEAR(t.hinge.y(), t0.hinge.y() + 0.05, 1e-12);
  // the frame follows the leaf: hinge post +5 cm, latch post +5 cm - 10 cm, lintel +10 cm
  EXPECT_NEAR(geomY(m.get(), "door_frame_post_left", -1.0), hinge_inner0 + 0.05, 1e-12);
  EXPECT_NEAR(geomY(m.get(), "door_frame_post_right", +1.0), latch_inner0 - 0.05, 1e-12);
  EXPECT_NEAR(geomY(m.get(), "door_frame_lintel", -1.0), latch_inner0 - 0.05, 1e-12);
  EXPECT_NEAR(geomY(m.get(), "door_frame_lintel", +1.0), hinge_inner0 + 0.05, 1e-12);
  EXPECT_NEAR(m->geom_pos[3 * lintel + 2] - m->geom_size[3 * lintel + 2], lintel_bottom0 + 0.1,
              1e-12);
  EXPECT_NEAR(m->geom_pos[3 * lintel + 2] + m->geom_size[3 * lintel + 2], lintel_top0 + 0.1, 1e-12);
  // the leaf slab spans the new width from the (moved) hinge edge, and the frame geoms'
  // world positions (mj_kinematics) follow the model
  const int slab = mj_name2id(m.get(), mjOBJ_GEOM, "door_leaf_geom");
  EXPECT_NEAR(d->geom_xpos[3 * slab + 1], t.hinge.y() - 0.475, 1e-12);
  EXPECT_NEAR(m->geom_size[3 * slab + 1], 0.475, 1e-12);
  EXPECT_NEAR(d->geom_xpos[3 * lintel + 2], m->geom_pos[3 * lintel + 2], 1e-12);
  // the leaf's inertia is the new slab's (10 kg, 0.04 x 0.95 x 2.1)
  const int leaf = mj_name2id(m.get(), mjOBJ_BODY, "door_leaf");
  EXPECT_NEAR(m->body_inertia[3 * leaf + 2], 10.0 * (0.02 * 0.02 + 0.475 * 0.475) / 3.0, 1e-12);
  EXPECT_NEAR(m->body_ipos[3 * leaf + 1], -0.475, 1e-12);
  EXPECT_NEAR(m->body_ipos[3 * leaf + 2], 0.01 + 1.05, 1e-12);
  // the robot at its start still touches nothing
  EXPECT_EQ(frameContacts(m.get(), d.get()), 0);
}

TEST(DoorScene, HandleHeightMovesTheHandleAlongTheLeafOnly) {
  MjModelPtr m = loadModel(doorModelPath());
  MjDataPtr d0 = makeData(m.get());
  setStart(m.get(), d0.get());
  const DoorTruth t0 = doorTruth(m.get(), d0.get());
  const int bar = mj_name2id(m.get(), mjOBJ_GEOM, "door_handle_bar");
  ASSERT_GE(bar, 0);
  const double bar_z0 = d0->geom_xpos[3 * bar + 2];
  const int leaf = mj_name2id(m.get(), mjOBJ_BODY, "door_leaf");
  const double inertia0 = m->body_inertia[3 * leaf + 2];

  DoorSceneParameters p;
  p.handle_height = 0.96;
  applyDoorParameters(m.get(), p);
  MjDataPtr d = makeData(m.get());
  setStart(m.get(), d.get());
  const DoorTruth t = doorTruth(m.get(), d.get());
  EXPECT_NEAR(t0.handle.z(), 1.16, 1e-12) << "door.xml's handle";
  EXPECT_NEAR(t.handle.z(), 0.96, 1e-12);
  EXPECT_NEAR(t.handle.x(), t0.handle.x(), 1e-12);
  EXPECT_NEAR(t.handle.y(), t0.handle.y(), 1e-12);
  EXPECT_NEAR(d->geom_xpos[3 * bar + 2], bar_z0 - 0.2, 1e-12) << "the visual handle follows";
  EXPECT_NEAR((t.hinge - t0.hinge).norm(), 0.0, 1e-12);
  EXPECT_NEAR(t.radius, t0.radius, 1e-12);
  EXPECT_DOUBLE_EQ(m->body_inertia[3 * leaf + 2], inertia0) << "the handle is massless";

  // a handle off the 2 m leaf (bottom edge 0.01 m) is rejected, naming the field
  MjModelPtr m2 = loadModel(doorModelPath());
  for (const double z : {0.005, 2.05}) {
    p.handle_height = z;
    try {
      applyDoorParameters(m2.get(), p);
      ADD_FAILURE() << z << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("handle_height"), std::string::npos) << e.what();
    }
  }
}

TEST(DoorScene, RejectsBadValuesNamingTheFieldAndChangesNothing) {
  MjModelPtr m = loadModel(doorModelPath());
  const int dof = m->jnt_dofadr[mj_name2id(m.get(), mjOBJ_JOINT, "door_hinge")];
  const auto message = [&](const DoorSceneParameters& p) -> std::string {
    try {
      applyDoorParameters(m.get(), p);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no exception)";
  };
  DoorSceneParameters p;
  p.hinge_frictionloss = 1.0;  // valid, must not be applied when another field is bad
  p.hinge_damping = -1.0;
  EXPECT_NE(message(p).find("hinge_damping"), std::string::npos) << message(p);
  EXPECT_DOUBLE_EQ(m->dof_frictionloss[dof], 5.0);
  p = {};
  p.box_mass = std::nan("");
  EXPECT_NE(message(p).find("box_mass"), std::string::npos) << message(p);
  p = {};
  p.leaf_mass = 0.0;
  EXPECT_NE(message(p).find("leaf_mass"), std::string::npos) << message(p);
  p = {};
  p.hinge_stiffness = INFINITY;
  EXPECT_NE(message(p).find("hinge_stiffness"), std::string::npos) << message(p);
  p = {};
  p.box_position = Eigen::Vector3d(0.0, std::nan(""), 0.0);
  EXPECT_NE(message(p).find("box_position"), std::string::npos) << message(p);
  p = {};
  p.handle_radius = 0.9;  // beyond the 0.85 m leaf
  EXPECT_NE(message(p).find("handle_radius"), std::string::npos) << message(p);
  p = {};
  p.leaf_height = 1.0;  // below the 1.16 m handle
  EXPECT_NE(message(p).find("leaf_height"), std::string::npos) << message(p);
  p = {};
  p.hinge_side = 0;
  EXPECT_NE(message(p).find("hinge_side"), std::string::npos) << message(p);
  p = {};
  p.yaw = 2.0;  // beyond +-pi/2
  EXPECT_NE(message(p).find("yaw"), std::string::npos) << message(p);
  EXPECT_DOUBLE_EQ(m->dof_damping[dof], 18.0);
  const int slab = mj_name2id(m.get(), mjOBJ_GEOM, "door_leaf_geom");
  EXPECT_DOUBLE_EQ(m->geom_size[3 * slab + 2], 1.0);
}

TEST(DoorScene, ModelWithoutDoorIsAMujocoErrorNamingTheElement) {
  MjModelPtr m = loadModel(truthModelPath());
  MjDataPtr d = makeData(m.get());
  DoorSceneParameters p;
  p.hinge_damping = 1.0;
  try {
    applyDoorParameters(m.get(), p);
    ADD_FAILURE() << "no exception";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("door_leaf"), std::string::npos) << e.what();
  }
  try {
    doorTruth(m.get(), d.get());
    ADD_FAILURE() << "no exception";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("door_hinge"), std::string::npos) << e.what();
  }
  mj_forward(m.get(), d.get());
  EXPECT_EQ(frameContacts(m.get(), d.get()), 0);
}

TEST(DoorScene, TruthIsHingeQposAndBodyPosition) {
  MjModelPtr m = loadModel(doorModelPath());
  MjDataPtr d = makeData(m.get());
  setStart(m.get(), d.get());
  const int j = mj_name2id(m.get(), mjOBJ_JOINT, "door_hinge");
  const int leaf = mj_name2id(m.get(), mjOBJ_BODY, "door_leaf");
  for (const double angle : {0.0, 0.4, 1.2}) {
    d->qpos[m->jnt_qposadr[j]] = angle;
    d->qvel[m->jnt_dofadr[j]] = 0.1 + angle;
    mj_forward(m.get(), d.get());
    const DoorTruth t = doorTruth(m.get(), d.get());
    EXPECT_DOUBLE_EQ(t.angle, d->qpos[m->jnt_qposadr[j]]);
    EXPECT_DOUBLE_EQ(t.rate, 0.1 + angle);
    EXPECT_NEAR(t.hinge.x(), d->xpos[3 * leaf], 1e-12);
    EXPECT_NEAR(t.hinge.y(), d->xpos[3 * leaf + 1], 1e-12);
    EXPECT_NEAR(t.radius, 0.75, 1e-12);
    // handle(theta) = hinge + r [sin theta, -cos theta]: opens away from the robot (+x)
    EXPECT_NEAR(t.handle.x(), t.hinge.x() + 0.75 * std::sin(angle), 1e-12);
    EXPECT_NEAR(t.handle.y(), t.hinge.y() - 0.75 * std::cos(angle), 1e-12);
    EXPECT_NEAR(t.handle.z(), 1.16, 1e-12);
  }
}

// A placed door (sim::DoorSceneParameters::hinge_side, yaw) is door.xml mirrored across the leaf
// and turned about the handle: the handle stays at the gripper, the hinge, the handle's arc and
// every frame geom are the nominal ones under that map, opening is still theta > 0 away from the
// robot, and the hinge inertia is unchanged (the mass moved with the leaf).
TEST(DoorScene, PlacedDoorIsTheNominalDoorMirroredAndTurnedAboutTheHandle) {
  MjModelPtr nominal = loadModel(doorModelPath());
  const int frame_post = mj_name2id(nominal.get(), mjOBJ_GEOM, "door_frame_post_right");
  const Eigen::Vector3d handle0(0.402, 0.0, 1.16);
  const double inertia0 = hingeInertia(nominal.get());
  for (const auto& [side, yaw_deg] :
       std::vector<std::pair<int, double>>{{-1, 0.0}, {1, 25.0}, {-1, -25.0}}) {
    MjModelPtr m = loadModel(doorModelPath());
    DoorSceneParameters p;
    p.hinge_side = side;
    p.yaw = yaw_deg * kPi / 180.0;
    applyDoorParameters(m.get(), p);
    const double c = std::cos(p.yaw), s = std::sin(p.yaw);
    // nominal point -> placed point: mirror y about the handle, then turn about it
    const auto place = [&](const Eigen::Vector3d& q) {
      const double dx = q.x() - handle0.x(), dy = side * (q.y() - handle0.y());
      return Eigen::Vector3d(handle0.x() + c * dx - s * dy, handle0.y() + s * dx + c * dy, q.z());
    };
    MjDataPtr d = makeData(m.get());
    setStart(m.get(), d.get());
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, "door_hinge");
    const std::string what = "side " + std::to_string(side) + " yaw " + std::to_string(yaw_deg);
    for (const double angle : {0.0, 0.5, 1.2}) {
      d->qpos[m->jnt_qposadr[j]] = angle;
      mj_forward(m.get(), d.get());
      const DoorTruth t = doorTruth(m.get(), d.get());
      const Eigen::Vector3d expected = place(
          Eigen::Vector3d(0.402 + 0.75 * std::sin(angle), 0.75 - 0.75 * std::cos(angle), 1.16));
      EXPECT_LT((t.handle - expected).norm(), 1e-9) << what << " angle " << angle;
      EXPECT_LT((t.hinge - place(Eigen::Vector3d(0.402, 0.75, 0.0)).head<2>()).norm(), 1e-9)
          << what;
      EXPECT_NEAR(t.radius, 0.75, 1e-9) << what;
    }
    const Eigen::Vector3d post(nominal->geom_pos + 3 * frame_post);
    EXPECT_LT((Eigen::Vector3d(m->geom_pos + 3 * frame_post) - place(post)).norm(), 1e-9) << what;
    EXPECT_NEAR(hingeInertia(m.get()), inertia0, 1e-9 * inertia0) << what;
  }
}

TEST(DoorScene, TurnedDoorNeedsTheLightDoorsForce) {
  MjModelPtr m = loadModel(doorModelPath());
  DoorSceneParameters p;
  p.yaw = 25.0 * kPi / 180.0;
  applyDoorParameters(m.get(), p);
  expectOpens("light turned 25 deg", m.get(), 10.0, 15.0);
}

TEST(DoorScene, FrameContactsOnlyWhenTheRobotHitsThePost) {
  MjModelPtr m = loadModel(doorModelPath());
  MjDataPtr d = makeData(m.get());
  setStart(m.get(), d.get());
  EXPECT_GT(d->ncon, 0);  // the ball on the floor
  EXPECT_EQ(frameContacts(m.get(), d.get()), 0);
  const int ball = jointQpos(m.get(), "ball_free");
  // base centred in the opening, in the frame plane: clear
  d->qpos[ball + 0] = 0.49;
  d->qpos[ball + 1] = 0.325;
  mj_forward(m.get(), d.get());
  EXPECT_EQ(frameContacts(m.get(), d.get()), 0);
  // base inside the latch-side post
  d->qpos[ball + 1] = -0.16;
  mj_forward(m.get(), d.get());
  EXPECT_GT(frameContacts(m.get(), d.get()), 0);
  // base inside the hinge-side post, with the door open (the leaf never collides)
  d->qpos[ball + 1] = 0.81;
  d->qpos[jointQpos(m.get(), "door_hinge")] = 1.2;
  mj_forward(m.get(), d.get());
  EXPECT_GT(frameContacts(m.get(), d.get()), 0);
  for (int i = 0; i < d->ncon; ++i) {
    const char* g1 = mj_id2name(m.get(), mjOBJ_GEOM, d->contact[i].geom1);
    const char* g2 = mj_id2name(m.get(), mjOBJ_GEOM, d->contact[i].geom2);
    for (const char* g : {g1, g2})
      EXPECT_NE(std::string(g ? g : "").rfind("door_leaf", 0), 0u) << "leaf contact " << g;
  }
}

TEST(DoorScene, GraspSiteStartsAtTheHandle) {
  MjModelPtr m = loadModel(doorModelPath());
  MjDataPtr d = makeData(m.get());
  setStart(m.get(), d.get());
  const int grasp = mj_name2id(m.get(), mjOBJ_SITE, "grasp");
  const int handle = mj_name2id(m.get(), mjOBJ_SITE, "door_handle");
  ASSERT_GE(grasp, 0);
  ASSERT_GE(handle, 0);
  double dist2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double e = d->site_xpos[3 * grasp + k] - d->site_xpos[3 * handle + k];
    dist2 += e * e;
  }
  EXPECT_LT(std::sqrt(dist2), 0.02);
  // the grasp equality exists, ties the gripper to the leaf, and is off when compiled
  const int eq = mj_name2id(m.get(), mjOBJ_EQUALITY, "grasp");
  ASSERT_GE(eq, 0);
  EXPECT_EQ(m->eq_type[eq], mjEQ_CONNECT);
  EXPECT_EQ(m->eq_obj1id[eq], mj_name2id(m.get(), mjOBJ_BODY, "gripper"));
  EXPECT_EQ(m->eq_obj2id[eq], mj_name2id(m.get(), mjOBJ_BODY, "door_leaf"));
  EXPECT_EQ(m->eq_active[eq], 0);
}

}  // namespace
}  // namespace aimpc::sim
