#include "aimpc/solver/interval_model.h"

#include <algorithm>
#include <cmath>

namespace aimpc::solver {

IntervalWorkspace::IntervalWorkspace(int nx, int nu)
    : rk4(nx, nu),
      xdot(nx),
      a_c(nx, nx),
      b_c(nx, nu),
      zoh(nx, nu),
      p2(nx, nx),
      p4(nx, nx),
      psi(nx, nx),
      bd_sub(nx, nu),
      bd_acc(nx, nu) {}

double spectralRadiusBound(const Eigen::MatrixXd& a, IntervalWorkspace& w) {
  w.p2.noalias() = a * a;
  w.p4.noalias() = w.p2 * w.p2;
  w.p2.noalias() = w.p4 * w.p4;  // A^8
  return std::pow(w.p2.cwiseAbs().colwise().sum().maxCoeff(), 1.0 / 8.0);
}

bool linearizeInterval(const ocp::Dynamics& f, ocp::DynamicsData& data, Linearization method,
                       double t, ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h,
                       int substeps, IntervalWorkspace& w, Eigen::VectorXd* x_next,
                       ocp::MatrixRef ad, ocp::MatrixRef bd, double* stiffness) {
  if (method == Linearization::kNodeRk4) {
    if (!f.linearize(data, t, x, u, w.xdot, w.a_c, w.b_c)) return false;
    if (stiffness) *stiffness = spectralRadiusBound(w.a_c, w);
    const int n = std::max(1, substeps);
    const double hs = h / n;
    // p4 = X / 4 + I, p2 = X / 3 p4 + I, psi = X / 2 p2 + I, phi = X psi + I (into ad)
    w.p4 = (hs / 4.0) * w.a_c;
    w.p4.diagonal().array() += 1.0;
    w.p2.noalias() = (hs / 3.0) * w.a_c * w.p4;
    w.p2.diagonal().array() += 1.0;
    w.psi.noalias() = (hs / 2.0) * w.a_c * w.p2;
    w.psi.diagonal().array() += 1.0;
    w.bd_sub.noalias() = hs * w.psi * w.b_c;  // Gamma
    w.p4.noalias() = hs * w.a_c * w.psi;      // Phi - I
    w.p4.diagonal().array() += 1.0;
    ad = w.p4;
    bd = w.bd_sub;
    for (int i = 1; i < n; ++i) {  // bd <- Phi bd + Gamma, ad <- Phi ad
      w.bd_acc.noalias() = w.p4 * bd;
      bd = w.bd_acc + w.bd_sub;
      w.p2.noalias() = w.p4 * ad;
      ad = w.p2;
    }
    if (!ad.allFinite() || !bd.allFinite()) return false;
    return !x_next || rk4Integrate(f, data, t, x, u, h, substeps, w.rk4, *x_next);
  }
  if (method == Linearization::kExactRk4 || substeps <= 1) {
    Eigen::VectorXd& end = x_next ? *x_next : w.xdot;
    if (!rk4IntegrateDerivatives(f, data, t, x, u, h, substeps, w.rk4, end, ad, bd)) return false;
    if (stiffness) *stiffness = spectralRadiusBound(w.rk4.a, w);  // the last stage's df/dx
    return true;
  }
  if (!f.linearize(data, t, x, u, w.xdot, w.a_c, w.b_c) ||
      !zohDiscretize(w.a_c, w.b_c, h, w.zoh, ad, bd))
    return false;
  if (stiffness) *stiffness = spectralRadiusBound(w.a_c, w);
  return !x_next || rk4Integrate(f, data, t, x, u, h, substeps, w.rk4, *x_next);
}

}  // namespace aimpc::solver
