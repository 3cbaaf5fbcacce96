#include "aimpc/interaction/augmented_jacobian_force.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace aimpc::interaction {

bool augmentedJacobianForce(const Eigen::Ref<const Eigen::MatrixXd>& j_ee,
                            const Eigen::Ref<const Eigen::VectorXd>& tau_ext, int n_base,
                            Eigen::Vector3d& lambda_out, double min_singular_value) {
  const Eigen::Index n = j_ee.cols();
  if (j_ee.rows() != 3 || tau_ext.size() != n || n_base < 0 || n - n_base < 3) return false;
  if (!std::isfinite(min_singular_value) || min_singular_value < 0.0) return false;
  if (!j_ee.allFinite() || !tau_ext.allFinite()) return false;
  Eigen::Vector3d lambda;
  if (n - n_base == 3) {
    // J_arm^T lambda = tau_arm, solved through the SVD of J_arm^T (same singular values as J_arm)
    const Eigen::Matrix3d arm_transpose = j_ee.rightCols<3>().transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(arm_transpose,
                                                Eigen::ComputeFullU | Eigen::ComputeFullV);
    if (!(svd.singularValues()[2] >= min_singular_value) || !(svd.singularValues()[2] > 0.0))
      return false;
    const Eigen::Vector3d tau_arm = tau_ext.tail<3>();
    lambda = svd.solve(tau_arm);
  } else {
    // Redundant arm: least squares, (J_arm J_arm^T) lambda = J_arm tau_arm, with the 3 x 3 Gram
    // matrix accumulated column by column (fixed size, no allocation).
    Eigen::Matrix3d gram = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (Eigen::Index c = n_base; c < n; ++c) {
      const Eigen::Vector3d col = j_ee.col(c);
      gram.noalias() += col * col.transpose();
      rhs += tau_ext[c] * col;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(gram);
    if (eig.info() != Eigen::Success) return false;
    // eigenvalues ascending: sigma_min(J_arm) = sqrt(lambda_min(J_arm J_arm^T))
    const double sigma_min = std::sqrt(std::max(eig.eigenvalues()[0], 0.0));
    if (!(sigma_min >= min_singular_value) || !(sigma_min > 0.0)) return false;
    const Eigen::Matrix3d& v = eig.eigenvectors();
    lambda = v * (v.transpose() * rhs).cwiseQuotient(eig.eigenvalues());
  }
  if (!lambda.allFinite()) return false;
  lambda_out = lambda;
  return true;
}

}  // namespace aimpc::interaction
