// Forward kinematics of the joint frames: orientation, origin and world motion subspace of
// every dof, and (with v) spatial velocities. Featherstone (2008) ch. 4; world-frame form.
// q: [rad | m], size nq; v: [rad/s | m/s], size nv. Results in RobotData (robot_data.h).
#pragma once

#include "aimpc/model/robot_data.h"

namespace aimpc::model {

void forwardKinematics(const RobotModel& model, RobotData& data, ConstVectorRef q);
void forwardKinematics(const RobotModel& model, RobotData& data, ConstVectorRef q,
                       ConstVectorRef v);

}  // namespace aimpc::model
