#include "aimpc/solver/riccati.h"

#include <algorithm>

#include "aimpc/model/all_finite.h"
#include "aimpc/model/dense_cholesky.h"
#include "aimpc/solver/fixed_sizes.h"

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
      lk_(nu, nx + 1),
      step_(withFixedSizes(nx, nu, []<int NX, int NU>() -> StepFunction {
        return &RiccatiRecursion::stepSized<NX, NU>;
      })) {}

void RiccatiRecursion::start(const ocp::QuadraticApproximation& qf) {
  // symmetrized (exact for a symmetric Qf_xx): the fixed-size step reads S as symmetric
  s_ = 0.5 * (qf.dxx + qf.dxx.transpose());
  sv_ = qf.dx;
  expected_ = 0.0;
}

bool RiccatiRecursion::step(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                            const ocp::QuadraticApproximation& q, const Eigen::VectorXd* defect,
                            double mu, Eigen::VectorXd& l, Eigen::MatrixXd& k, bool& non_finite) {
  return (this->*step_)(a, b, q, defect, mu, l, k, non_finite);
}

template <int NX, int NU>
bool RiccatiRecursion::stepSized(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                 const ocp::QuadraticApproximation& q,
                                 const Eigen::VectorXd* defect, double mu, Eigen::VectorXd& l,
                                 Eigen::MatrixXd& k, bool& non_finite) {
  constexpr int NXU = sumOfSizes(NX, NU);
  using MatXX = Eigen::Matrix<double, NX, NX>;
  using MatUX = Eigen::Matrix<double, NU, NX>;
  using VecX = Eigen::Matrix<double, NX, 1>;
  using VecU = Eigen::Matrix<double, NU, 1>;
  const int nx = nx_, nu = nu_, nxu = nx_ + nu_;
  // the members seen with the compile-time sizes (with Eigen::Dynamic: as they are)
  Eigen::Map<MatXX> s(s_.data(), nx, nx);
  Eigen::Map<VecX> sv(sv_.data(), nx);
  Eigen::Map<Eigen::Matrix<double, NX, NXU>> ab(ab_.data(), nx, nxu), sab(sab_.data(), nx, nxu);
  Eigen::Map<Eigen::Matrix<double, NXU, NXU>> h(h_.data(), nxu, nxu);
  Eigen::Map<Eigen::Matrix<double, NXU, 1>> g(g_.data(), nxu);
  Eigen::Map<MatUX> qux(qux_.data(), nu, nx);
  Eigen::Map<VecU> qu(qu_.data(), nu);
  non_finite = false;
  if (defect) sv.noalias() += s * Eigen::Map<const VecX>(defect->data(), nx);  // s' = s + S c
  ab.template leftCols<NX>(nx) = Eigen::Map<const MatXX>(a.data(), nx, nx);
  ab.template rightCols<NU>(nu) = Eigen::Map<const Eigen::Matrix<double, NX, NU>>(b.data(), nx, nu);
  smallProduct(sab, 1.0, s, ab);
  // H = [A B]^T S [A B] = [A^T S A, A^T S B; B^T S A, B^T S B]: symmetric, so with fixed sizes
  // the dot products of its lower triangle
  if constexpr (NX != Eigen::Dynamic) {
    for (int j = 0; j < nxu; ++j)
      for (int i = j; i < nxu; ++i)
        h(i, j) = h(j, i) = ab.col(i).dot(sab.col(j));
  } else {
    h.noalias() = ab.transpose() * sab;
  }
  g.noalias() = ab.transpose() * sv;  // [A^T s'; B^T s']
  qu = Eigen::Map<const VecU>(q.du.data(), nu) + g.template segment<NU>(nx, nu);
  qux = Eigen::Map<const MatUX>(q.dux.data(), nu, nx) + h.template bottomLeftCorner<NU, NX>(nu, nx);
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
  k = lk_.rightCols(nx_);  // (resizes l, k when the caller's are not nu, nu x nx yet)
  const Eigen::Map<const MatUX> km(k.data(), nu, nx);
  expected_ += l.dot(qu_);
  sv = Eigen::Map<const VecX>(q.dx.data(), nx) + g.template head<NX>(nx);
  sv.noalias() += km.transpose() * qu;
  s = Eigen::Map<const MatXX>(q.dxx.data(), nx, nx) + h.template topLeftCorner<NX, NX>(nx, nx);
  smallProductAdd(s, qux.transpose(), km);
  for (Eigen::Index j = 0; j < nx; ++j)  // symmetrized in place: no temporary
    for (Eigen::Index i = j + 1; i < nx; ++i)
      s(i, j) = s(j, i) = 0.5 * (s(i, j) + s(j, i));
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
  if (a.empty()) return;
  const int nx = static_cast<int>(a[0].rows()), nu = static_cast<int>(b[0].cols());
  withFixedSizes(nx, nu, [&]<int NX, int NU>() {
    using VecX = Eigen::Matrix<double, NX, 1>;
    using VecU = Eigen::Matrix<double, NU, 1>;
    for (size_t i = 0; i < a.size(); ++i) {
      const Eigen::Map<const VecX> dxi(dx[i].data(), nx);
      Eigen::Map<VecU> dui(du[i].data(), nu);
      Eigen::Map<VecX> dxn(dx[i + 1].data(), nx);
      dui = Eigen::Map<const VecU>(l[i].data(), nu);
      dui.noalias() += Eigen::Map<const Eigen::Matrix<double, NU, NX>>(k[i].data(), nu, nx) * dxi;
      dxn.noalias() = Eigen::Map<const Eigen::Matrix<double, NX, NX>>(a[i].data(), nx, nx) * dxi;
      dxn.noalias() += Eigen::Map<const Eigen::Matrix<double, NX, NU>>(b[i].data(), nx, nu) * dui;
      if (defects) dxn += Eigen::Map<const VecX>((*defects)[i].data(), nx);
    }
  });
}

}  // namespace aimpc::solver
