#include "aimpc/solver/riccati.h"

#include <algorithm>

namespace aimpc::solver {
namespace {

// The pass of RiccatiRecursion::pass with fixed-size matrices for the problem sizes we ship
// (Eigen unrolls and vectorizes them; the dynamic-size products of 16 x 16 matrices spend much
// of their time in blocking overhead). The same arithmetic.
template <int NX, int NU>
bool fixedPass(const std::vector<Eigen::MatrixXd>& a, const std::vector<Eigen::MatrixXd>& b,
               const std::vector<ocp::QuadraticApproximation>& q,
               const ocp::QuadraticApproximation& qf, const std::vector<Eigen::VectorXd>* defects,
               double mu, std::vector<Eigen::VectorXd>& l, std::vector<Eigen::MatrixXd>& k,
               double& expected, bool& non_finite) {
  using MatX = Eigen::Matrix<double, NX, NX>;
  using MatU = Eigen::Matrix<double, NU, NU>;
  using MatUX = Eigen::Matrix<double, NU, NX>;
  using MatXU = Eigen::Matrix<double, NX, NU>;
  using VecX = Eigen::Matrix<double, NX, 1>;
  using VecU = Eigen::Matrix<double, NU, 1>;
  MatX s = Eigen::Map<const MatX>(qf.dxx.data());
  VecX sv = Eigen::Map<const VecX>(qf.dx.data());
  expected = 0.0;
  non_finite = false;
  for (int i = static_cast<int>(a.size()) - 1; i >= 0; --i) {
    const Eigen::Map<const MatX> ai(a[i].data());
    const Eigen::Map<const MatXU> bi(b[i].data());
    if (defects) sv.noalias() += s * Eigen::Map<const VecX>((*defects)[i].data());
    const MatX sa = s * ai;
    const MatXU sb = s * bi;
    const VecX qx = Eigen::Map<const VecX>(q[i].dx.data()) + ai.transpose() * sv;
    const VecU qu = Eigen::Map<const VecU>(q[i].du.data()) + bi.transpose() * sv;
    const MatX qxx = Eigen::Map<const MatX>(q[i].dxx.data()) + ai.transpose() * sa;
    MatU quu = Eigen::Map<const MatU>(q[i].duu.data()) + bi.transpose() * sb;
    const MatUX qux = Eigen::Map<const MatUX>(q[i].dux.data()) + bi.transpose() * sa;
    quu.diagonal().array() += mu;
    const Eigen::LLT<MatU> llt(quu);
    if (llt.info() != Eigen::Success) return false;
    Eigen::Map<VecU> li(l[i].data());
    Eigen::Map<MatUX> ki(k[i].data());
    li = -llt.solve(qu);
    ki = -llt.solve(qux);
    expected += li.dot(qu);
    sv = qx + ki.transpose() * qu;
    s = qxx + qux.transpose() * ki;
    s = 0.5 * (s + s.transpose()).eval();
    if (!sv.allFinite() || !s.allFinite()) {
      non_finite = true;
      return false;
    }
  }
  return true;
}

}  // namespace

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

bool RiccatiRecursion::pass(const std::vector<Eigen::MatrixXd>& a,
                            const std::vector<Eigen::MatrixXd>& b,
                            const std::vector<ocp::QuadraticApproximation>& q,
                            const ocp::QuadraticApproximation& qf,
                            const std::vector<Eigen::VectorXd>* defects, double mu,
                            std::vector<Eigen::VectorXd>& l, std::vector<Eigen::MatrixXd>& k,
                            double& expected, bool& non_finite) {
  const auto nx = qf.dxx.rows(), nu = q.empty() ? 0 : q[0].duu.rows();
  if (nx == 16 && nu == 6)  // the ballbot manipulator
    return fixedPass<16, 6>(a, b, q, qf, defects, mu, l, k, expected, non_finite);
  if (nx == 10 && nu == 3)  // the arm-less ballbot
    return fixedPass<10, 3>(a, b, q, qf, defects, mu, l, k, expected, non_finite);
  if (nx == 8 && nu == 4)  // the fixed-base arm4
    return fixedPass<8, 4>(a, b, q, qf, defects, mu, l, k, expected, non_finite);
  s_ = qf.dxx;
  sv_ = qf.dx;
  expected = 0.0;
  non_finite = false;
  for (int i = static_cast<int>(a.size()) - 1; i >= 0; --i) {
    if (defects) sv_.noalias() += s_ * (*defects)[i];  // s' = s + S c
    sa_.noalias() = s_ * a[i];
    sb_.noalias() = s_ * b[i];
    qx_ = q[i].dx;
    qx_.noalias() += a[i].transpose() * sv_;
    qu_ = q[i].du;
    qu_.noalias() += b[i].transpose() * sv_;
    qxx_ = q[i].dxx;
    qxx_.noalias() += a[i].transpose() * sa_;
    quu_ = q[i].duu;
    quu_.noalias() += b[i].transpose() * sb_;
    qux_ = q[i].dux;
    qux_.noalias() += b[i].transpose() * sa_;
    quu_.diagonal().array() += mu;
    quu_llt_.compute(quu_);
    if (quu_llt_.info() != Eigen::Success) return false;
    l[i] = -qu_;
    quu_llt_.solveInPlace(l[i]);
    k[i] = -qux_;
    quu_llt_.solveInPlace(k[i]);
    expected += l[i].dot(qu_);
    sv_ = qx_;
    sv_.noalias() += k[i].transpose() * qu_;
    s_ = qxx_;
    s_.noalias() += qux_.transpose() * k[i];
    s_ = 0.5 * (s_ + s_.transpose()).eval();
    if (!sv_.allFinite() || !s_.allFinite()) {
      non_finite = true;
      return false;
    }
  }
  return true;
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
