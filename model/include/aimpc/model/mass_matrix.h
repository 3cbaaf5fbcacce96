// Composite-rigid-body mass matrix M(q) (Featherstone 2008, ch. 6; world-frame composite
// inertias): M_ij = s_i^T Ic_i s_j for j an ancestor of i, plus armature on the diagonal.
// Result in data.mass_matrix (nv x nv, symmetric positive definite), also returned.
#pragma once

#include "aimpc/model/robot_data.h"

namespace aimpc::model {

const Eigen::MatrixXd& massMatrix(const RobotModel& model, RobotData& data, ConstVectorRef q);

}  // namespace aimpc::model
