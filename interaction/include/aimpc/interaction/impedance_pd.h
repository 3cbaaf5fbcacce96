// Cartesian impedance (PD) law, the baseline interaction controller of paper eq. 8
// (\label{eq:impedance_controller}; DESIGN.md section 7 calls it eq. 6):
//   f_ee = K (x_d - x) + D (xdot_d - xdot),
// with diagonal gains given in a task frame T: K = R_WT diag(K_T) R_WT^T, D = R_WT diag(D_T)
// R_WT^T, i.e.
//   f_ee = R_WT (diag(K_T) R_WT^T e + diag(D_T) R_WT^T edot),   e = x_d - x, edot = xdot_d - xdot.
// R_WT (3 x 3) is the rotation whose columns are the task axes expressed in the world frame
// (task_frame.h: tangential = along v, radial, vertical; the shipped gains make the door stiff
// tangentially and compliant radially, paper V.B). Positions x, x_d [m] and velocities xdot, xdot_d
// [m/s] are the EE point in the world frame; f_ee [N] is in the world frame. f_ee is the virtual
// force of paper eq. 7a (it enters the planning model as -J^T f_ee). Stateless, allocation-free.
#pragma once

#include <Eigen/Core>

namespace aimpc::interaction {

class ImpedancePd {
 public:
  // stiffness K_T [N/m] and damping D_T [N s/m] along the task axes (diagonal entries). Throws
  // std::invalid_argument naming the parameter when an entry is negative or non-finite.
  ImpedancePd(const Eigen::Vector3d& stiffness, const Eigen::Vector3d& damping);

  // f_out = R (K_T R^T (x_d - x) + D_T R^T (xdot_d - xdot)) [N, world frame] with R = task_frame
  // = R_WT. Returns false (f_out untouched) on non-finite input or when task_frame is not a
  // rotation: |R^T R - I|_max > 1e-6 or |det R - 1| > 1e-6.
  bool force(const Eigen::Vector3d& x_d, const Eigen::Vector3d& xdot_d, const Eigen::Vector3d& x,
             const Eigen::Vector3d& xdot, const Eigen::Matrix3d& task_frame,
             Eigen::Vector3d& f_out) const;

  const Eigen::Vector3d& stiffness() const { return stiffness_; }
  const Eigen::Vector3d& damping() const { return damping_; }

  // Tolerance of the rotation check on task_frame.
  static constexpr double kRotationTolerance = 1e-6;

 private:
  Eigen::Vector3d stiffness_, damping_;
};

}  // namespace aimpc::interaction
