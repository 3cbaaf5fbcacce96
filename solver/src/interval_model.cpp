#include "aimpc/solver/interval_model.h"

namespace aimpc::solver {

IntervalWorkspace::IntervalWorkspace(int nx, int nu)
    : rk4(nx, nu), xdot(nx), a_c(nx, nx), b_c(nx, nu), zoh(nx, nu) {}

bool linearizeInterval(const ocp::Dynamics& f, ocp::DynamicsData& data, Linearization method,
                       double t, ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h,
                       int substeps, IntervalWorkspace& w, Eigen::VectorXd* x_next,
                       ocp::MatrixRef ad, ocp::MatrixRef bd) {
  if (method == Linearization::kExactRk4 || substeps <= 1) {
    Eigen::VectorXd& end = x_next ? *x_next : w.xdot;
    return rk4IntegrateDerivatives(f, data, t, x, u, h, substeps, w.rk4, end, ad, bd);
  }
  if (!f.linearize(data, t, x, u, w.xdot, w.a_c, w.b_c) ||
      !zohDiscretize(w.a_c, w.b_c, h, w.zoh, ad, bd))
    return false;
  return !x_next || rk4Integrate(f, data, t, x, u, h, substeps, w.rk4, *x_next);
}

}  // namespace aimpc::solver
