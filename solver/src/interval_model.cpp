#include "aimpc/solver/interval_model.h"

#include <cmath>

namespace aimpc::solver {

IntervalWorkspace::IntervalWorkspace(int nx, int nu)
    : rk4(nx, nu), xdot(nx), a_c(nx, nx), b_c(nx, nu), zoh(nx, nu), p2(nx, nx), p4(nx, nx) {}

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
