// Actuation map S^T(q) of paper eq. 7a: generalized forces S^T(q) u from the inputs u.
// Wheel inputs act through the ballbot's omniwheel virtual-power map (DESIGN.md section 4):
//   G = (R_b / r_w) W u_w               (body-frame torque vector, W = [w_0 w_1 w_2])
//   Q_xy    = [ (R_WB G)_y, -(R_WB G)_x ] / R_b
//   Q_euler = -E_B(pitch, roll)^T G      (omega_B = E_B [yawdot, pitchdot, rolldot])
// with R_WB = Rz(yaw) Ry(pitch) Rx(roll). Joint inputs add gear * u_k to their dof.
// Units: u [N m]; Q [N] on slides, [N m] on hinges. Sizes: S^T nv x nu; dQ/dq nv x nv.
#pragma once

#include "aimpc/model/robot_data.h"

namespace aimpc::model {

// S^T(q) into data.actuation.
const Eigen::MatrixXd& actuationMatrix(const RobotModel& model, RobotData& data, ConstVectorRef q);
// S^T(q) u into data.actuation_force; with_derivative adds d(S^T(q) u)/dq into
// data.dactuation_dq and S^T(q) into data.actuation.
void actuationForce(const RobotModel& model, RobotData& data, ConstVectorRef q, ConstVectorRef u,
                    bool with_derivative);

}  // namespace aimpc::model
