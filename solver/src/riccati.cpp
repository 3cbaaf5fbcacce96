#include "aimpc/solver/riccati.h"

#include <algorithm>

#include "aimpc/model/all_finite.h"

namespace aimpc::solver {

RiccatiRecursion::RiccatiRecursion(int nx, int nu)
    : s_(Eigen::MatrixXd::Zero(nx, nx)),
      sa_(Eigen::MatrixXd::Zero(nx, nx)),
      sb_(Eigen::MatrixXd::Zero(nx, nu)),
      qxx_(Eigen::MatrixXd::Zero(nx, nx)),
      quu_(Eigen::MatrixXd::Zero(nu, nu)),
      qux_(Eigen::MatrixXd::Zero(nu, nx)),
      sv_(Eigen::VectorXd::Zero(nx)),
      qx_(Eigen::VectorXd::Zero(nx)),
      qu_(Eigen::VectorXd::Zero(nu)),
      quu_llt_(nu) {}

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
  sa_.noalias() = s_ * a;
  sb_.noalias() = s_ * b;
  qx_ = q.dx;
  qx_.noalias() += a.transpose() * sv_;
  qu_ = q.du;
  qu_.noalias() += b.transpose() * sv_;
  qxx_ = q.dxx;
  qxx_.noalias() += a.transpose() * sa_;
  quu_ = q.duu;
  quu_.noalias() += b.transpose() * sb_;
  qux_ = q.dux;
  qux_.noalias() += b.transpose() * sa_;
  quu_.diagonal().array() += mu;
  quu_llt_.compute(quu_);
  if (quu_llt_.info() != Eigen::Success) return false;
  l = -qu_;
  quu_llt_.solveInPlace(l);
  k = -qux_;
  quu_llt_.solveInPlace(k);
  expected_ += l.dot(qu_);
  sv_ = qx_;
  sv_.noalias() += k.transpose() * qu_;
  s_ = qxx_;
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
