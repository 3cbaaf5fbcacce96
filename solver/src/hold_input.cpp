#include "aimpc/solver/hold_input.h"

#include <algorithm>

#include "aimpc/model/all_finite.h"

namespace aimpc::solver {

HoldInputWorkspace::HoldInputWorkspace(int nx, int nu)
    : xdot(Eigen::VectorXd::Zero(nx)),
      rhs(Eigen::VectorXd::Zero(nu)),
      a(Eigen::MatrixXd::Zero(nx, nx)),
      b(Eigen::MatrixXd::Zero(nx, nu)),
      normal(Eigen::MatrixXd::Zero(nu, nu)),
      ldlt(nu) {}

bool holdInput(const ocp::Dynamics& f, ocp::DynamicsData& data, double t, ocp::ConstVectorRef x,
               ocp::ConstVectorRef u0, HoldInputWorkspace& w, ocp::VectorRef du) {
  du.setZero();
  if (du.size() == 0) return true;
  if (!f.linearize(data, t, x, u0, w.xdot, w.a, w.b) || !model::allFinite(w.xdot) ||
      !model::allFinite(w.b))
    return false;
  w.normal.noalias() = w.b.transpose() * w.b;
  w.normal.diagonal().array() += 1e-9 * std::max(w.normal.diagonal().maxCoeff(), 1e-300);
  w.rhs.noalias() = -w.b.transpose() * w.xdot;
  w.ldlt.compute(w.normal);
  if (w.ldlt.info() != Eigen::Success) return false;
  du = w.ldlt.solve(w.rhs);
  if (model::allFinite(du)) return true;
  du.setZero();
  return false;
}

}  // namespace aimpc::solver
