#include "aimpc/model/robot_model.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aimpc::model {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("RobotModel: " + what);
}

bool finite(const Eigen::MatrixXd& m) {
  return m.allFinite();
}

void checkDof(const DofDescription& d, int i) {
  const std::string who = "dof " + std::to_string(i) + " '" + d.name + "'";
  if (d.parent < -1 || d.parent >= i)
    fail(who + ": parent " + std::to_string(d.parent) + " must be -1 or a lower dof index");
  if (!finite(d.placement_rotation) || !finite(d.placement_translation) || !finite(d.axis) ||
      !std::isfinite(d.mass) || !finite(d.com) || !finite(d.inertia_com) ||
      !std::isfinite(d.armature))
    fail(who + ": non-finite value");
  if (std::abs(d.axis.norm() - 1.0) > 1e-9) fail(who + ": axis is not a unit vector");
  const Eigen::Matrix3d rtr = d.placement_rotation.transpose() * d.placement_rotation;
  if ((rtr - Eigen::Matrix3d::Identity()).norm() > 1e-9 || d.placement_rotation.determinant() < 0)
    fail(who + ": placement_rotation is not a rotation matrix");
  if (d.mass < 0.0) fail(who + ": negative mass");
  if (d.armature < 0.0) fail(who + ": negative armature");
  if ((d.inertia_com - d.inertia_com.transpose()).norm() > 1e-9)
    fail(who + ": inertia_com is not symmetric");
  if (d.limited && !(d.lower < d.upper)) fail(who + ": range lower >= upper");
}

}  // namespace

RobotModel::RobotModel(RobotDescription description) : d_(std::move(description)) {
  nv_ = static_cast<int>(d_.dofs.size());
  if (nv_ == 0) fail("no degrees of freedom");
  if (!d_.gravity.allFinite()) fail("non-finite gravity");
  for (int i = 0; i < nv_; ++i) {
    const DofDescription& d = d_.dofs[i];
    checkDof(d, i);
    DofTraits t;
    t.has_inertia = !(d.mass == 0.0 && d.inertia_com.isZero(0.0));
    t.identity_placement_rotation = d.placement_rotation == Eigen::Matrix3d::Identity();
    t.zero_placement_translation = d.placement_translation.isZero(0.0);
    for (int a = 0; a < 3; ++a)
      if (d.axis[a] == 1.0 && d.axis[(a + 1) % 3] == 0.0 && d.axis[(a + 2) % 3] == 0.0)
        t.coordinate_axis = a;
    const bool r0_identity = t.identity_placement_rotation &&
                             (d.parent < 0 || traits_[d.parent].identity_frame_rotation);
    if (r0_identity && d.type == JointType::kPrismatic) {
      t.identity_frame_rotation = true;
      if (t.coordinate_axis >= 0) t.unit_subspace = 3 + t.coordinate_axis;
    }
    traits_.push_back(t);
  }
  for (int i = nv_ - 1; i >= 0; --i) {
    const int p = d_.dofs[i].parent;
    if (p >= 0 && !traits_[p].has_inertia && !traits_[p].children_start_sums) {
      traits_[i].starts_parent_sums = true;
      traits_[p].children_start_sums = true;
    }
  }
  ancestor_or_self_.assign(static_cast<size_t>(nv_) * nv_, 0);
  for (int i = 0; i < nv_; ++i)
    for (int k = i; k >= 0; k = d_.dofs[k].parent)
      ancestor_or_self_[i * nv_ + k] = 1;
  for (const auto& f : d_.frames) {
    if (f.parent_dof < -1 || f.parent_dof >= nv_) fail("frame '" + f.name + "': bad parent dof");
    if (!finite(f.rotation) || !finite(f.translation)) fail("frame '" + f.name + "': non-finite");
  }
  if (d_.has_omniwheels) {
    const auto& w = d_.omniwheels;
    const int idx[5] = {w.dof_x, w.dof_y, w.dof_yaw, w.dof_pitch, w.dof_roll};
    for (int k : idx)
      if (k < 0 || k >= nv_) fail("omniwheels: base dof index out of range");
    // S^T(q) takes x, y as the ball's travel [m] and yaw, pitch, roll as ZYX Euler angles [rad]
    for (int j = 0; j < 5; ++j) {
      const JointType want = j < 2 ? JointType::kPrismatic : JointType::kRevolute;
      if (d_.dofs[idx[j]].type != want)
        fail("omniwheels: base dof '" + d_.dofs[idx[j]].name + "' must be " +
             (j < 2 ? "prismatic (the ball's x, y)" : "revolute (the base's yaw, pitch, roll)"));
    }
    if (!(w.ball_radius > 0.0) || !(w.wheel_radius > 0.0))
      fail("omniwheels: ball_radius and wheel_radius must be > 0");
    if (!std::isfinite(w.zenith)) fail("omniwheels: non-finite zenith");
    for (int i = 0; i < 3; ++i) {
      const double a = w.zenith, b = w.azimuth[i];
      if (!std::isfinite(b)) fail("omniwheels: non-finite azimuth");
      const Eigen::Vector3d n(std::sin(a) * std::cos(b), std::sin(a) * std::sin(b), std::cos(a));
      const Eigen::Vector3d dir(-std::sin(b), std::cos(b), 0.0);
      wheel_axes_.col(i) = n.cross(dir);
    }
  }
  for (const auto& in : d_.inputs) {
    const std::string who = "input '" + in.name + "'";
    if (!(in.limit > 0.0) || !std::isfinite(in.limit)) fail(who + ": limit must be finite and > 0");
    if (!std::isfinite(in.gear)) fail(who + ": non-finite gear");
    if (in.kind == InputKind::kWheel) {
      if (!d_.has_omniwheels) fail(who + ": wheel input without omniwheels");
      if (in.index < 0 || in.index > 2) fail(who + ": wheel index must be 0, 1 or 2");
    } else if (in.index < 0 || in.index >= nv_) {
      fail(who + ": dof index out of range");
    }
  }
}

int RobotModel::dofIndex(const std::string& name) const {
  for (int i = 0; i < nv_; ++i)
    if (d_.dofs[i].name == name) return i;
  return -1;
}

int RobotModel::frameIndex(const std::string& name) const {
  for (int i = 0; i < nframes(); ++i)
    if (d_.frames[i].name == name) return i;
  return -1;
}

int RobotModel::inputIndex(const std::string& name) const {
  for (int i = 0; i < nu(); ++i)
    if (d_.inputs[i].name == name) return i;
  return -1;
}

double RobotModel::totalMass() const {
  double m = 0.0;
  for (const auto& d : d_.dofs)
    m += d.mass;
  return m;
}

}  // namespace aimpc::model
