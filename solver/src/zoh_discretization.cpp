#include "aimpc/solver/zoh_discretization.h"

#include <cmath>

#include "aimpc/model/all_finite.h"

namespace aimpc::solver {

ZohWorkspace::ZohWorkspace(int n, int m)
    : x(n, n), phi(n, n), tmp(n, n), e2(n, n), f(n, m), f2(n, m) {}

bool zohDiscretize(const Eigen::Ref<const Eigen::MatrixXd>& a,
                   const Eigen::Ref<const Eigen::MatrixXd>& b, double h, ZohWorkspace& w,
                   Eigen::Ref<Eigen::MatrixXd> ad, Eigen::Ref<Eigen::MatrixXd> bd) {
  const Eigen::Index n = a.rows(), m = b.cols();
  if (a.cols() != n || b.rows() != n || ad.rows() != n || ad.cols() != n || bd.rows() != n ||
      bd.cols() != m || w.x.rows() != n || w.f.cols() != m || !std::isfinite(h) || h < 0.0 ||
      !model::allFinite(a) || !model::allFinite(b))
    return false;
  const double norm = (a.cwiseAbs().colwise().sum().maxCoeff()) * h;  // |A h|_1
  int s = 0;
  if (norm > 0.5) s = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const double hs = std::ldexp(h, -s), theta = std::ldexp(norm, -s);
  int p = 1;  // lowest order with theta^(p+1) / (p+1)! < 1e-10
  for (double bound = theta * theta / 2.0; p < 8 && bound >= 1e-10; ++p)
    bound *= theta / (p + 2);
  w.x.noalias() = a * hs;
  // phi1(X) = I/1! + X/2! + ... + X^p/(p+1)!, Horner: phi = I/(p+1); phi = I/j! ... from the top
  w.phi.setIdentity();
  w.phi /= static_cast<double>(p + 1);
  for (int j = p; j >= 1; --j) {
    w.tmp.noalias() = w.x * w.phi;
    w.phi = w.tmp / static_cast<double>(j);
    w.phi.diagonal().array() += 1.0 / static_cast<double>(j);
  }
  // (the loop's last pass divides by 1 and adds I: phi = I + X phi_2 / 1 ... = phi1(X))
  ad.noalias() = w.x * w.phi;
  ad.diagonal().array() += 1.0;
  w.f.noalias() = (hs * w.phi) * b;
  for (int i = 0; i < s; ++i) {
    w.f2 = w.f;
    w.f2.noalias() += ad * w.f;
    w.f = w.f2;
    w.e2.noalias() = ad * ad;
    ad = w.e2;
  }
  bd = w.f;
  return model::allFinite(ad) && model::allFinite(bd);
}

}  // namespace aimpc::solver
