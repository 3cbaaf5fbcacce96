// The task frame of the interaction controllers' gains (paper eq. 8 and section V.B: "higher
// compliance in the radial direction" of the door): a right-handed rotation R_WT whose columns,
// in the world frame, are
//   tangential = v                       (the manipulation direction: the door's arc tangent,
//                                         the push direction, the lift's up),
//   radial     = unit(z x v)             (horizontal, across v: for the door the leaf's
//                                         direction, hinge to handle or back),
//   vertical   = v x radial              (world z when v is horizontal).
// When v is within 1e-6 of vertical (|z x v| < 1e-6, a lift), radial = unit(x_W x v) instead.
// The door's frame is then [t, z x t, z] (tasks/door_task.h). v need not be unit; a zero or
// non-finite v returns false and leaves r_out untouched. Allocation-free.
#pragma once

#include <Eigen/Core>

namespace aimpc::interaction {

// Column indices of the task frame and of gains given along it.
enum TaskAxis : int { kTangential = 0, kRadial = 1, kVertical = 2 };

bool taskFrameAlong(const Eigen::Vector3d& v, Eigen::Matrix3d& r_out);

}  // namespace aimpc::interaction
