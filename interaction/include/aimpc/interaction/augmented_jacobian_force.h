// End-effector force from the generalized external force by the augmented Jacobian (paper
// section IV.A, eqs. 18-19; DESIGN.md section 7):
//   J_aug = [[I_nb, 0], [J_ee]]  (n x n for 3 arm dofs),  [tau_base; lambda_ee] = J_aug^-T tau_ext,
// which splits into  J_ee,arm^T lambda_ee = tau_ext,arm  (the arm block J_ee,arm = columns
// n_b .. n-1 of J_ee, 3 x n_arm with n_arm = n - n_b)  and  tau_base = tau_ext,base -
// J_ee,base^T lambda_ee. Only the arm residuals decide the EE force; the base residuals only feed
// tau_base (not returned).
//
// n_arm == 3 (e.g. the ballbot: n_b = 5 base dofs + 3 arm joints): the square system is solved
// exactly (3 x 3 SVD of J_ee,arm^T).
// n_arm > 3 (a redundant arm, e.g. the fixed-base 4-joint arm, n_b = 0): J_ee,arm^T lambda =
// tau_ext,arm is overdetermined; the least-squares solution
//   lambda_ee = (J_ee,arm J_ee,arm^T)^-1 J_ee,arm tau_ext,arm
// is returned (3 x 3 Gram matrix, symmetric eigen-decomposition). When tau_ext,arm = J_ee,arm^T f
// (only an EE force acts on the arm), lambda_ee = f exactly; otherwise the part of tau_ext,arm
// outside the range of J_ee,arm^T (joint friction, model error, forces elsewhere on the arm)
// is discarded.
//
// Dimensions: J_ee is the 3 x n world-frame position Jacobian of the EE point [m per unit of v];
// tau_ext has n entries [N on slides, N m on hinges]; n - n_b must be >= 3.
//
// SIGN: tau_ext is the generalized force the environment exerts ON the robot (the momentum
// observer's r). A force f acting ON the robot at the EE point produces tau_ext = J_ee^T f, so the
// returned lambda_out [N, world frame] is the force ON the robot. The force the robot applies to
// the environment (paper lambda_ee in eq. 7a, the Kalman filter's measurement) is -lambda_out:
// callers negate it.
//
// Returns false (lambda_out untouched) when J_ee is not 3 x n, tau_ext has not n entries, n_base
// is negative or n - n_base < 3, any input is not finite, min_singular_value is negative or not
// finite, or the arm block is singular: its smallest singular value (n_arm > 3: sqrt of the
// smallest eigenvalue of J_ee,arm J_ee,arm^T) < min_singular_value [m].
// Allocation-free for MatrixXd / VectorXd arguments (3 x 3 fixed-size SVD / eigen-decomposition).
#pragma once

#include <Eigen/Core>

namespace aimpc::interaction {

bool augmentedJacobianForce(const Eigen::Ref<const Eigen::MatrixXd>& j_ee,
                            const Eigen::Ref<const Eigen::VectorXd>& tau_ext, int n_base,
                            Eigen::Vector3d& lambda_out, double min_singular_value = 1e-3);

}  // namespace aimpc::interaction
