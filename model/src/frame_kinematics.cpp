#include "aimpc/model/frame_kinematics.h"

namespace aimpc::model {

FramePose framePose(const RobotModel& model, const RobotData& data, int frame) {
  const FrameDescription& f = model.frame(frame);
  if (f.parent_dof < 0) return {f.rotation, f.translation};
  const Eigen::Matrix3d& r = data.rotation[f.parent_dof];
  return {r * f.rotation, data.position[f.parent_dof] + r * f.translation};
}

void frameJacobians(const RobotModel& model, const RobotData& data, int frame,
                    Eigen::Ref<Eigen::MatrixXd> jp, Eigen::Ref<Eigen::MatrixXd> jr) {
  jr.setZero();
  const int parent = model.frame(frame).parent_dof;
  if (parent < 0) {
    jp.setZero();
    return;
  }
  framePointJacobian(model, data, frame, framePose(model, data, frame).translation, jp);
  for (int j = parent; j >= 0; j = model.dof(j).parent)
    jr.col(j) = data.motion_subspace[j].head<3>();
}

void framePointJacobian(const RobotModel& model, const RobotData& data, int frame,
                        const Eigen::Vector3d& p, Eigen::Ref<Eigen::MatrixXd> jp) {
  jp.setZero();
  for (int j = model.frame(frame).parent_dof; j >= 0; j = model.dof(j).parent) {
    const Vector6d& s = data.motion_subspace[j];
    jp.col(j) = s.tail<3>() + s.head<3>().cross(p);
  }
}

FrameAcceleration frameBiasAcceleration(const RobotModel& model, const RobotData& data, int frame) {
  const int parent = model.frame(frame).parent_dof;
  if (parent < 0) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  // Spatial velocity-product acceleration sum_l (V_l x s_l) v_l along the chain; with s_l v_l =
  // V_l - V_parent(l), (V_l x s_l) v_l = V_parent(l) x V_l.
  Vector6d ac = Vector6d::Zero();
  for (int l = parent; l >= 0; l = model.dof(l).parent) {
    const int pl = model.dof(l).parent;
    if (pl >= 0) ac += crossMotion(data.velocity[pl], data.velocity[l]);
  }
  const Eigen::Vector3d p = framePose(model, data, frame).translation;
  const Vector6d& vel = data.velocity[parent];
  const Eigen::Vector3d w = vel.head<3>();
  const Eigen::Vector3d vp = vel.tail<3>() + w.cross(p);
  return {ac.tail<3>() + ac.head<3>().cross(p) + w.cross(vp), ac.head<3>()};
}

}  // namespace aimpc::model
