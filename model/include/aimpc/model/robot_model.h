// RobotModel: the immutable rigid-body description of a tree-structured robot with one-degree-
// of-freedom joints (revolute or prismatic), plus the ballbot's rolling-ball actuation map
// (DESIGN.md section 4; paper eq. 7a, S^T(q)).
//
// Frames: every degree of freedom i owns a joint frame. At q_i = 0 it sits at `placement_*`
// in the joint frame of its parent dof (or the world for parent -1); the joint then rotates the
// frame about `axis` through its origin (revolute) or translates it along `axis` (prismatic),
// the axis given in the joint frame. Inertia is attached to joint frames; bodies without joints
// are merged into the frame they move with. Dofs are topologically ordered (parent < child).
//
// Units: SI throughout (m, kg, s, rad, N, N m). Sizes: nq = nv = number of dofs; nu inputs.
// The model is built once (e.g. from MuJoCo by aimpc::sim::buildRobotModel) and never changes;
// all scratch space lives in RobotData.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace aimpc::model {

enum class JointType { kRevolute, kPrismatic };

struct DofDescription {
  std::string name;
  JointType type = JointType::kRevolute;
  int parent = -1;  // parent dof index, -1 = world; must be < own index
  Eigen::Matrix3d placement_rotation = Eigen::Matrix3d::Identity();  // in the parent joint frame
  Eigen::Vector3d placement_translation = Eigen::Vector3d::Zero();   // [m], in the parent frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                   // unit, in the joint frame
  double armature = 0.0;  // reflected rotor inertia added to M(i,i) [kg m^2 or kg]
  // Inertia rigidly attached to this joint frame, expressed in it.
  double mass = 0.0;                                      // [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          // [m]
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();  // about the COM [kg m^2]
  bool limited = false;
  double lower = 0.0, upper = 0.0;  // joint range [rad or m] when limited
};

// A frame rigidly attached to a joint frame (e.g. the grasp site).
struct FrameDescription {
  std::string name;
  int parent_dof = -1;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // in the parent joint frame
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // [m]
};

// Omniwheel drive of a ballbot (DESIGN.md section 4). The ball rolls without slip or spin:
// omega_ball = [-ydot, xdot, 0] / R_b (world frame). Wheel i turns at
// phidot_i = (R_b / r_w) w_i . (R_WB^T omega_ball - omega_body^B), w_i = n_i x d_i, and its
// torque acts through the virtual-power map S^T(q) = J_phi(q)^T. The base orientation is given
// by ZYX Euler angles (yaw, pitch, roll) of three hinges at the ball centre.
struct OmniwheelDescription {
  int dof_x = -1, dof_y = -1;                       // ball-centre slides (world x, y)
  int dof_yaw = -1, dof_pitch = -1, dof_roll = -1;  // base hinges, ZYX order
  double ball_radius = 0.0;                         // R_b [m]
  double wheel_radius = 0.0;                        // r_w [m]
  double zenith = 0.0;                              // a [rad]
  std::array<double, 3> azimuth{};                  // b_i [rad]
};

enum class InputKind { kWheel, kJoint };

// One control input u_k [N m or N]. A wheel input is omniwheel `index`'s torque; a joint input
// applies gear * u_k to dof `index`.
struct InputDescription {
  std::string name;
  InputKind kind = InputKind::kJoint;
  int index = -1;
  double gear = 1.0;
  double limit = 0.0;  // |u_k| <= limit [N m]; > 0
};

struct RobotDescription {
  std::vector<DofDescription> dofs;
  std::vector<FrameDescription> frames;
  std::vector<InputDescription> inputs;
  bool has_omniwheels = false;
  OmniwheelDescription omniwheels;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  // [m/s^2], world frame
};

// What the recursions may skip for one dof, derived from its description at construction
// (exact comparisons: a shortcut is taken only where it changes no bit of the result).
struct DofTraits {
  bool has_inertia = true;                   // mass or rotational inertia attached
  bool identity_placement_rotation = false;  // placement_rotation == I
  bool zero_placement_translation = false;   // placement_translation == 0
  int coordinate_axis = -1;                  // 0, 1 or 2 when axis is that unit vector, else -1
  // the joint frame's world rotation R_WF is the identity at every q (a prismatic dof whose
  // placement rotations back to the root are all the identity)
  bool identity_frame_rotation = false;
  // k in 3..5 when the motion subspace s_i is the unit vector e_k at every q (a prismatic dof
  // along a coordinate axis of a frame with identity world rotation), else -1: the
  // articulated-body pass then reads IA s = IA.col(k) and s . x = x[k] (the same values)
  int unit_subspace = -1;
  // the articulated-body pass: this dof is the first child (the highest index) of a parent
  // without inertia, whose sums it starts rather than adds to (the parent then has
  // children_start_sums and is not zeroed first)
  bool starts_parent_sums = false;
  bool children_start_sums = false;
};

// The validated, immutable model. Construction throws std::invalid_argument naming the culprit
// (dof, frame or input by name) when the description is inconsistent.
class RobotModel {
 public:
  explicit RobotModel(RobotDescription description);

  int nq() const { return nv_; }
  int nv() const { return nv_; }
  int nu() const { return static_cast<int>(d_.inputs.size()); }
  int nx() const { return 2 * nv_; }

  const DofDescription& dof(int i) const { return d_.dofs[i]; }
  const DofTraits& traits(int i) const { return traits_[i]; }
  const std::vector<DofDescription>& dofs() const { return d_.dofs; }
  const FrameDescription& frame(int i) const { return d_.frames[i]; }
  int nframes() const { return static_cast<int>(d_.frames.size()); }
  const InputDescription& input(int k) const { return d_.inputs[k]; }
  const std::vector<InputDescription>& inputs() const { return d_.inputs; }
  bool hasOmniwheels() const { return d_.has_omniwheels; }
  const OmniwheelDescription& omniwheels() const { return d_.omniwheels; }
  const Eigen::Vector3d& gravity() const { return d_.gravity; }
  const RobotDescription& description() const { return d_; }

  // Index by name, -1 when absent.
  int dofIndex(const std::string& name) const;
  int frameIndex(const std::string& name) const;
  int inputIndex(const std::string& name) const;

  // Wheel torque axes w_i = n_i x d_i in the base frame, as columns [unitless].
  const Eigen::Matrix3d& wheelAxes() const { return wheel_axes_; }
  // True when dof j is i or an ancestor of i (a table lookup).
  bool isAncestorOrSelf(int j, int i) const { return ancestor_or_self_[i * nv_ + j] != 0; }
  // Total mass [kg].
  double totalMass() const;

 private:
  RobotDescription d_;
  std::vector<DofTraits> traits_;
  std::vector<char> ancestor_or_self_;  // nv x nv, row i: the dofs j on i's chain
  int nv_ = 0;
  Eigen::Matrix3d wheel_axes_ = Eigen::Matrix3d::Zero();
};

}  // namespace aimpc::model
