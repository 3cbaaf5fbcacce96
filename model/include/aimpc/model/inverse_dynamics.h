// Recursive Newton-Euler inverse dynamics (Featherstone 2008, ch. 5; world-frame form):
// tau = M(q) a + n(q, v), with n = C(q, v) v + g(q) the bias of paper eq. 7a. Armature is part of
// M. q, v, a: size nv; result [N m | N] in data.tau (also returned).
#pragma once

#include "aimpc/model/robot_data.h"

namespace aimpc::model {

const Eigen::VectorXd& inverseDynamics(const RobotModel& model, RobotData& data, ConstVectorRef q,
                                       ConstVectorRef v, ConstVectorRef a);
// n(q, v) = C v + g into data.bias (MuJoCo's qfrc_bias).
const Eigen::VectorXd& biasForces(const RobotModel& model, RobotData& data, ConstVectorRef q,
                                  ConstVectorRef v);
// g(q) into data.gravity_torque.
const Eigen::VectorXd& gravityForces(const RobotModel& model, RobotData& data, ConstVectorRef q);

}  // namespace aimpc::model
