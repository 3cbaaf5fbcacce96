#include "aimpc/model/forward_dynamics.h"

#include <limits>

#include "aimpc/model/actuation.h"
#include "aimpc/model/dense_cholesky.h"
#include "articulated_body.h"
#include "passes.h"

namespace aimpc::model {
namespace {

// Kinematics, velocities, S^T(q) u (and S^T(q), d(S^T u)/dq when with_derivative) and qdd by the
// articulated-body pass: forwardDynamics(), and the start of the derivatives, whose flow is
// then forwardDynamics()' bit for bit (the one-thread SLQ rollout relies on it, ocp/dynamics.h).
bool articulatedBodyForward(const RobotModel& model, RobotData& data, ConstVectorRef q,
                            ConstVectorRef v, ConstVectorRef u, bool with_derivative) {
  detail::kinematicsPass(model, data, q);
  detail::velocityPass(model, data, v);
  detail::actuationForceAfterKinematics(model, data, q, u, with_derivative);
  data.tau = data.actuation_force + data.external_force;
  return detail::articulatedBodyPass(model, data, v, data.tau);
}

}  // namespace

bool forwardDynamics(const RobotModel& model, RobotData& data, ConstVectorRef q, ConstVectorRef v,
                     ConstVectorRef u) {
  return articulatedBodyForward(model, data, q, v, u, false);
}

bool forwardDynamicsDerivatives(const RobotModel& model, RobotData& data, ConstVectorRef q,
                                ConstVectorRef v, ConstVectorRef u) {
  if (!articulatedBodyForward(model, data, q, v, u, true)) return false;
  // M(q) and its Cholesky factor for the solve below; the subtree quantities with their rates
  // for the derivative pairs (the ABA pass leaves the kinematics and velocities as they were)
  detail::compositePass(model, data, true);
  detail::massMatrixFromComposite(model, data);
  if (!choleskyFactor(data.mass_matrix, data.mass_factor, data.mass_factor_inv_diag)) {
    data.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  const ConstVectorRef qdd(data.qdd);
  detail::accelerationPass(model, data, &v, &qdd, true);
  detail::inverseDynamicsDerivativePairs(model, data);
  const int nv = model.nv(), nu = model.nu(), m = 2 * nv + nu;
  // rhs = [dS^Tu/dq - dtau/dq, -dtau/dv, S^T] row by row (rhs row-major, the rest column-major:
  // plain loops, Eigen's strided block assignment cost more than the solve)
  double* rhs = data.rhs.data();
  for (int c = 0; c < nv; ++c) {
    const double* dact = data.dactuation_dq.data() + c * nv;
    const double* dq = data.dtau_dq.data() + c * nv;
    const double* dv = data.dtau_dv.data() + c * nv;
    for (int r = 0; r < nv; ++r) {
      rhs[r * m + c] = dact[r] - dq[r];
      rhs[r * m + nv + c] = -dv[r];
    }
  }
  for (int k = 0; k < nu; ++k) {
    const double* st = data.actuation.data() + k * nv;
    for (int r = 0; r < nv; ++r)
      rhs[r * m + 2 * nv + k] = st[r];
  }
  choleskySolveInPlace(data.mass_factor, data.mass_factor_inv_diag, data.rhs);
  return true;
}

void assembleStateSpaceJacobians(const RobotData& data, Eigen::Ref<Eigen::MatrixXd> a,
                                 Eigen::Ref<Eigen::MatrixXd> b) {
  // plain loops over the row-major rhs and the column-major a, b: Eigen's assignment between
  // the two layouts went coefficient by coefficient through its block index arithmetic
  const int nv = static_cast<int>(data.qdd.size()), nx = 2 * nv;
  const int nu = static_cast<int>(data.rhs.cols()) - nx, m = nx + nu;
  const double* rhs = data.rhs.data();
  for (int c = 0; c < nx; ++c) {
    double* col = a.data() + c * a.outerStride();
    for (int r = 0; r < nv; ++r)
      col[r] = c == nv + r ? 1.0 : 0.0;
    for (int r = 0; r < nv; ++r)
      col[nv + r] = rhs[r * m + c];
  }
  for (int k = 0; k < nu; ++k) {
    double* col = b.data() + k * b.outerStride();
    for (int r = 0; r < nv; ++r)
      col[r] = 0.0;
    for (int r = 0; r < nv; ++r)
      col[nv + r] = rhs[r * m + nx + k];
  }
}

bool stateSpaceJacobians(const RobotModel& model, RobotData& data, ConstVectorRef x,
                         ConstVectorRef u, Eigen::Ref<Eigen::MatrixXd> a,
                         Eigen::Ref<Eigen::MatrixXd> b) {
  const int nv = model.nv();
  const bool ok = forwardDynamicsDerivatives(model, data, x.head(nv), x.tail(nv), u);
  assembleStateSpaceJacobians(data, a, b);
  return ok;
}

}  // namespace aimpc::model
