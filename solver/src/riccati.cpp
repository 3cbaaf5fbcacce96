#include "aimpc/solver/riccati.h"

#include <algorithm>

#include "aimpc/model/all_finite.h"
#include "aimpc/model/dense_cholesky.h"

namespace aimpc::solver {

RiccatiRecursion::RiccatiRecursion(int nx, int nu)
    : nx_(nx),
      nu_(nu),
      s_(Eigen::MatrixXd::Zero(nx, nx)),
      ab_(Eigen::MatrixXd::Zero(nx, nx + nu)),
      sab_(Eigen::MatrixXd::Zero(nx, nx + nu)),
      h_(Eigen::MatrixXd::Zero(nx + nu, nx + nu)),
      quu_(Eigen::MatrixXd::Zero(nu, nu)),
      qux_(Eigen::MatrixXd::Zero(nu, nx)),
      quu_factor_(Eigen::MatrixXd::Zero(nu, nu)),
      sv_(Eigen::VectorXd::Zero(nx)),
      g_(Eigen::VectorXd::Zero(nx + nu)),
      qu_(Eigen::VectorXd::Zero(nu)),
      quu_inv_diag_(Eigen::VectorXd::Zero(nu)),
      lk_(nu, nx + 1) {}

void RiccatiRecursion::start(const ocp::QuadraticApproximation& qf) {
  s_ = qf.dxx;
  sv_ = qf.dx;
  expected_ = 0.0;
}

bool RiccatiRecursion::step(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                            const ocp::QuadraticApproximation& q, const Eigen::VectorXd* defect,
                            double mu, Eigen::VectorXd& l, Eigen::MatrixXd& k, bool& non_finite) {
  non_finite = false;
  if (defect) sv_.noalias() += s_ * *defect;  // s' = s + S c
  ab_.leftCols(nx_) = a;
  ab_.rightCols(nu_) = b;
  sab_.noalias() = s_ * ab_;
  h_.noalias() = ab_.transpose() * sab_;  // [A^T S A, A^T S B; B^T S A, B^T S B]
  g_.noalias() = ab_.transpose() * sv_;   // [A^T s'; B^T s']
  qu_ = q.du + g_.tail(nu_);
  qux_ = q.dux + h_.bottomLeftCorner(nu_, nx_);
  quu_ = q.duu + h_.bottomRightCorner(nu_, nu_);
  quu_.diagonal().array() += mu;
  if (!model::choleskyFactor(quu_, quu_factor_, quu_inv_diag_)) {
    non_finite = !model::allFinite(quu_);  // NaN is no reason to raise mu
    return false;
  }
  lk_.col(0) = -qu_;
  lk_.rightCols(nx_) = -qux_;
  model::choleskySolveInPlace(quu_factor_, quu_inv_diag_, lk_);  // [l K] = -Quu^-1 [Qu Qux]
  l = lk_.col(0);
  k = lk_.rightCols(nx_);
  expected_ += l.dot(qu_);
  sv_ = q.dx + g_.head(nx_);
  sv_.noalias() += k.transpose() * qu_;
  s_ = q.dxx + h_.topLeftCorner(nx_, nx_);
  s_.noalias() += qux_.transpose() * k;
  for (Eigen::Index j = 0; j < s_.cols(); ++j)  // symmetrized in place: no temporary
    for (Eigen::Index i = j + 1; i < s_.rows(); ++i)
      s_(i, j) = s_(j, i) = 0.5 * (s_(i, j) + s_(j, i));
  if (!model::allFinite(sv_) || !model::allFinite(s_)) {
    non_finite = true;
    return false;
  }
  return true;
}

bool RiccatiRecursion::pass(const std::vector<Eigen::MatrixXd>& a,
                            const std::vector<Eigen::MatrixXd>& b,
                            const std::vector<ocp::QuadraticApproximation>& q,
                            const ocp::QuadraticApproximation& qf,
                            const std::vector<Eigen::VectorXd>* defects, double mu,
                            std::vector<Eigen::VectorXd>& l, std::vector<Eigen::MatrixXd>& k,
                            double& expected, bool& non_finite) {
  start(qf);
  non_finite = false;
  bool ok = true;
  for (int i = static_cast<int>(a.size()) - 1; ok && i >= 0; --i)
    ok = step(a[i], b[i], q[i], defects ? &(*defects)[i] : nullptr, mu, l[i], k[i], non_finite);
  expected = expected_;
  return ok;
}

RiccatiOutcome RiccatiRecursion::backward(
    const std::vector<Eigen::MatrixXd>& a, const std::vector<Eigen::MatrixXd>& b,
    const std::vector<ocp::QuadraticApproximation>& q, const ocp::QuadraticApproximation& qf,
    const std::vector<Eigen::VectorXd>* defects, const Regularization& reg, double& mu,
    std::vector<Eigen::VectorXd>& l, std::vector<Eigen::MatrixXd>& k, double& expected) {
  for (;;) {
    bool non_finite = false;
    if (pass(a, b, q, qf, defects, mu, l, k, expected, non_finite)) {
      mu = std::max(reg.min, mu / reg.factor);
      return RiccatiOutcome::kOk;
    }
    if (non_finite) return RiccatiOutcome::kNonFinite;
    mu = std::max(mu * reg.factor, 1e-9);
    if (mu > reg.max) return RiccatiOutcome::kRegularizationLimit;
  }
}

void RiccatiRecursion::forward(const std::vector<Eigen::MatrixXd>& a,
                               const std::vector<Eigen::MatrixXd>& b,
                               const std::vector<Eigen::VectorXd>* defects,
                               const std::vector<Eigen::VectorXd>& l,
                               const std::vector<Eigen::MatrixXd>& k,
                               std::vector<Eigen::VectorXd>& dx, std::vector<Eigen::VectorXd>& du) {
  for (size_t i = 0; i < a.size(); ++i) {
    du[i] = l[i];
    du[i].noalias() += k[i] * dx[i];
    dx[i + 1].noalias() = a[i] * dx[i];
    dx[i + 1].noalias() += b[i] * du[i];
    if (defects) dx[i + 1] += (*defects)[i];
  }
}

}  // namespace aimpc::solver
