#include "aimpc/model/forward_dynamics.h"

#include <limits>

#include "aimpc/model/actuation.h"
#include "articulated_body.h"
#include "dense_cholesky.h"
#include "passes.h"

namespace aimpc::model {
namespace {

// The start of the derivatives: kinematics, velocities, the subtree quantities with their rates,
// M(q) and its Cholesky factor (for the derivatives' solve), S^T(q) and qdd. qdd comes from the
// same articulated-body pass as forwardDynamics(), so that the flow of a linearization is that
// of forwardDynamics() bit for bit (the one-thread SLQ rollout relies on it, ocp/dynamics.h).
bool solveForward(const RobotModel& model, RobotData& data, ConstVectorRef q, ConstVectorRef v,
                  ConstVectorRef u) {
  detail::kinematicsPass(model, data, q);
  detail::velocityPass(model, data, v);
  detail::compositePass(model, data, true);
  detail::massMatrixFromComposite(model, data);
  if (!detail::choleskyFactor(data.mass_matrix, data.mass_factor, data.mass_factor_inv_diag)) {
    data.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  actuationForce(model, data, q, u, true);
  data.tau = data.actuation_force + data.external_force;
  return detail::articulatedBodyPass(model, data, v, data.tau);
}

}  // namespace

bool forwardDynamics(const RobotModel& model, RobotData& data, ConstVectorRef q, ConstVectorRef v,
                     ConstVectorRef u) {
  // the articulated-body algorithm: M, n and the Cholesky factor are not needed here
  detail::kinematicsPass(model, data, q);
  detail::velocityPass(model, data, v);
  actuationForce(model, data, q, u, false);
  data.tau = data.actuation_force + data.external_force;
  return detail::articulatedBodyPass(model, data, v, data.tau);
}

bool forwardDynamicsDerivatives(const RobotModel& model, RobotData& data, ConstVectorRef q,
                                ConstVectorRef v, ConstVectorRef u) {
  if (!solveForward(model, data, q, v, u)) return false;
  const ConstVectorRef qdd(data.qdd);
  detail::accelerationPass(model, data, &v, &qdd, true);
  detail::inverseDynamicsDerivativePairs(model, data);
  const int nv = model.nv(), nu = model.nu();
  data.rhs.leftCols(nv) = data.dactuation_dq - data.dtau_dq;
  data.rhs.middleCols(nv, nv) = -data.dtau_dv;
  data.rhs.rightCols(nu) = data.actuation;
  detail::choleskySolveInPlace(data.mass_factor, data.mass_factor_inv_diag, data.rhs);
  return true;
}

void assembleStateSpaceJacobians(const RobotData& data, Eigen::Ref<Eigen::MatrixXd> a,
                                 Eigen::Ref<Eigen::MatrixXd> b) {
  const int nv = static_cast<int>(data.qdd.size());
  a.topLeftCorner(nv, nv).setZero();
  a.topRightCorner(nv, nv).setIdentity();
  a.bottomLeftCorner(nv, nv) = data.dqdd_dq();
  a.bottomRightCorner(nv, nv) = data.dqdd_dv();
  b.topRows(nv).setZero();
  b.bottomRows(nv) = data.dqdd_du();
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
