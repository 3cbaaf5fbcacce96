// The door scene (models/truth/door.xml): parameter overrides applied to the compiled truth
// model, the door's true state for metrics, and the door-frame collision count.
//
// Names the scene must have: body "door_leaf" (a child of the world) with hinge joint
// "door_hinge", box geom "door_leaf_geom", site "door_handle", visual handle geoms
// "door_handle_*", body "door_box" (a child of door_leaf) with box geom "door_box_geom", and
// world box geoms "door_frame_*" (the frame: posts, lintel, walls).
//
// Frames and units (SI: m, kg, s, rad, N, N m):
//   leaf frame: body door_leaf. Origin on the hinge axis (at floor level in door.xml), z along
//     the axis (the door angle theta is the right-handed rotation about it), -y from the hinge
//     toward the handle and the free edge, x normal to the leaf, pointing to the side the door
//     opens toward. The handle lies at (0, -r, z_h) in it, so in the world
//     handle(theta) = hinge + r [sin(theta + psi), -cos(theta + psi)] with psi the closed
//     leaf's yaw (0 in door.xml: the leaf frame of the closed door is the world's).
//   the leaf slab (door_leaf_geom) spans y in [y_e - width, y_e], with its hinge edge y_e (0 in
//     door.xml) kept where it is; its bottom is kept, its top moves with the height.
// Only the truth model has a door: controllers never read DoorTruth (metrics and tests only).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <optional>
#include <string>

namespace aimpc::sim {

// Overrides of the compiled door; an unset field keeps the MJCF value. Lengths and masses are
// checked before anything is changed (all-or-nothing).
struct DoorSceneParameters {
  // Leaf slab mass [kg], > 0. When any of leaf_mass, leaf_width, leaf_height is set, the leaf
  // body's COM and inertia become those of a uniform solid box of the (new) slab (door.xml's
  // inertial is exactly that).
  std::optional<double> leaf_mass;
  // Leaf width [m], hinge edge to free edge, > handle radius; the free edge moves.
  std::optional<double> leaf_width;
  // Leaf height [m], > 0, and the handle must stay on the leaf; the top edge moves.
  std::optional<double> leaf_height;
  // Extra box mass [kg], >= 0; its inertia is a uniform solid box of door_box_geom.
  std::optional<double> box_mass;
  // Box centre in the leaf frame [m] (door.xml: (0.19, -0.55, 0.9), behind the leaf).
  std::optional<Eigen::Vector3d> box_position;
  // Hinge viscous damping [N m s/rad], >= 0 (MuJoCo dof_damping).
  std::optional<double> hinge_damping;
  // Hinge Coulomb friction torque [N m], >= 0 (MuJoCo dof_frictionloss).
  std::optional<double> hinge_frictionloss;
  // Hinge spring [N m/rad], >= 0, toward the closed door (MuJoCo jnt_stiffness).
  std::optional<double> hinge_stiffness;
  // Hinge-axis-to-handle distance r [m], > 0. The handle stays where it is in the world; the
  // hinge, the leaf (with its box) and the frame opening move along the closed leaf's y axis
  // by r_new - r_old, so the handle ends up r_new from the hinge edge.
  std::optional<double> handle_radius;
  // Handle height [m], in the leaf frame (door.xml: 1.16, the leaf frame's origin is on the
  // floor, so this is the height above the floor); the handle site and the handle geoms move
  // along the leaf's z, and must stay on the leaf. The handle then no longer sits at the
  // gripper's start: the task needs its height (TaskSettings::door_handle_height) to get there.
  std::optional<double> handle_height;
  // Placement of the whole door (leaf, box, handle and frame) after the edits above, about the
  // vertical line through the closed door's handle, so that the handle stays at the gripper:
  // hinge_side -1 mirrors the door (hinge on the robot's right, the leaf frame's -y; it still
  // opens away from the robot, theta > 0), +1 keeps door.xml's left hinge; then yaw [rad] turns
  // it counterclockwise about z. Both need the frame geoms aligned with the closed leaf.
  int hinge_side = +1;
  double yaw = 0.0;
};

// door.xml as compiled: the light door (1.5 kg box, hinge damping 18 N m s/rad, frictionloss
// 5 N m): 12.7 N mean tangential handle force at 0.25 rad/s.
DoorSceneParameters lightDoorParameters();
// The heavy door: 4.2 kg box, damping 30 N m s/rad, frictionloss 9.5 N m (stiffer hinge
// bearings under the heavier leaf): 22.7 N at 0.25 rad/s.
DoorSceneParameters heavyDoorParameters();

// Edits the compiled model in place (body masses, inertias and positions, dof damping and
// frictionloss, joint stiffness, geom and site poses and sizes, frame geoms, then the derived
// constants: subtree masses, same-frame flags, bounding radii, mj_setConst). Call it before
// making the mjData that is simulated (or mj_forward that mjData again).
// Throws std::invalid_argument naming the field for a negative, non-finite or inconsistent
// value, and MujocoError naming the element when the model lacks one of the names above or
// its layout is not the one documented (before changing anything in both cases).
void applyDoorParameters(mjModel* m, const DoorSceneParameters& p);

// The door's true state (metrics only; needs the positions of mj_kinematics, e.g. after
// mj_forward or mj_step).
struct DoorTruth {
  Eigen::Vector2d hinge = Eigen::Vector2d::Zero();   // [m] world xy of the hinge axis
  double radius = 0.0;                               // [m] hinge axis to handle, in xy
  double angle = 0.0;                                // [rad] hinge angle, 0 = closed
  double rate = 0.0;                                 // [rad/s]
  Eigen::Vector3d handle = Eigen::Vector3d::Zero();  // [m] world door_handle site
};
// The hinge is the joint's world anchor (d->xanchor; door_leaf's xpos in door.xml). Throws
// MujocoError naming door_hinge / door_handle when missing.
DoorTruth doorTruth(const mjModel* m, const mjData* d);

// Active contacts (d->contact, not excluded) between a door_frame_* geom and any other geom:
// with door.xml's collision bits these are the robot's body and arm geoms. 0 for a model
// without a frame.
int frameContacts(const mjModel* m, const mjData* d);

// models/truth/door.xml (under modelsDirectory()).
std::string doorModelPath();

}  // namespace aimpc::sim
