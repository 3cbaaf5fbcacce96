// What the momentum observer (Haddadin et al. 2017; DESIGN.md section 7) needs:
// p = M(q) v and C(q, v)^T v, with pdot = S^T tau + C^T v - g + tau_ext.
// World-frame identity used: (C^T v)_i = (V_i x s_i) . hc_i, with hc_i the subtree momentum
// (derivation in model/README.md). Results in data.coriolis_transpose_velocity (size nv).
#pragma once

#include "aimpc/model/robot_data.h"

namespace aimpc::model {

const Eigen::VectorXd& coriolisTransposeVelocity(const RobotModel& model, RobotData& data,
                                                 ConstVectorRef q, ConstVectorRef v);

}  // namespace aimpc::model
