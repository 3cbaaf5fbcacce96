// Pose, Jacobians and velocity-product acceleration of a frame attached to the robot (the
// end-effector / grasp site). Requires forwardKinematics(model, data, q[, v]) first.
//
// Jacobians map v to the frame's world-frame linear velocity of its origin (Jp, 3 x nv,
// [m/s per unit of v]) and angular velocity (Jr, 3 x nv). The bias term is the classical
// acceleration for qddot = 0: Jdot(q, v) v (linear [m/s^2] and angular [rad/s^2]), which the
// environment model of paper eq. 8 needs (DESIGN.md section 5).
#pragma once

#include <Eigen/Core>

#include "aimpc/model/robot_data.h"

namespace aimpc::model {

struct FramePose {
  Eigen::Matrix3d rotation;     // R_WF
  Eigen::Vector3d translation;  // origin in the world [m]
};

struct FrameAcceleration {
  Eigen::Vector3d linear;   // [m/s^2]
  Eigen::Vector3d angular;  // [rad/s^2]
};

FramePose framePose(const RobotModel& model, const RobotData& data, int frame);
// Jp, Jr must be 3 x nv; they are overwritten.
void frameJacobians(const RobotModel& model, const RobotData& data, int frame,
                    Eigen::Ref<Eigen::MatrixXd> jp, Eigen::Ref<Eigen::MatrixXd> jr);
// Jp alone (3 x nv, overwritten), at the frame origin p [m]: the caller's framePose translation.
void framePointJacobian(const RobotModel& model, const RobotData& data, int frame,
                        const Eigen::Vector3d& p, Eigen::Ref<Eigen::MatrixXd> jp);
// Jdot v; requires forwardKinematics with v.
FrameAcceleration frameBiasAcceleration(const RobotModel& model, const RobotData& data, int frame);

}  // namespace aimpc::model
