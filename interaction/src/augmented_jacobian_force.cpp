#include "aimpc/interaction/augmented_jacobian_force.h"

#include <Eigen/SVD>
#include <cmath>

namespace aimpc::interaction {

bool augmentedJacobianForce(const Eigen::Ref<const Eigen::MatrixXd>& j_ee,
                            const Eigen::Ref<const Eigen::VectorXd>& tau_ext, int n_base,
                            Eigen::Vector3d& lambda_out, double min_singular_value) {
  const Eigen::Index n = j_ee.cols();
  if (j_ee.rows() != 3 || tau_ext.size() != n || n_base < 0 || n - n_base != 3) return false;
  if (!std::isfinite(min_singular_value) || min_singular_value < 0.0) return false;
  if (!j_ee.allFinite() || !tau_ext.allFinite()) return false;
  // J_arm^T lambda = tau_arm, solved through the SVD of J_arm^T (same singular values as J_arm)
  const Eigen::Matrix3d arm_transpose = j_ee.rightCols<3>().transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(arm_transpose,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (!(svd.singularValues()[2] >= min_singular_value) || !(svd.singularValues()[2] > 0.0))
    return false;
  const Eigen::Vector3d tau_arm = tau_ext.tail<3>();
  const Eigen::Vector3d lambda = svd.solve(tau_arm);
  if (!lambda.allFinite()) return false;
  lambda_out = lambda;
  return true;
}

}  // namespace aimpc::interaction
