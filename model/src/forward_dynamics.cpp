#include "aimpc/model/forward_dynamics.h"

#include <limits>

#include "aimpc/model/actuation.h"
#include "passes.h"

namespace aimpc::model {
namespace {

// Kinematics, bias, mass matrix, its Cholesky factor, actuation and qdd.
bool solveForward(const RobotModel& model, RobotData& data, ConstVectorRef q, ConstVectorRef v,
                  ConstVectorRef u, bool with_derivative) {
  detail::kinematicsPass(model, data, q);
  detail::velocityPass(model, data, v);
  detail::accelerationPass(model, data, &v, nullptr, true);
  data.bias = data.tau;
  detail::compositePass(model, data, with_derivative);
  detail::massMatrixFromComposite(model, data);
  data.mass_llt.compute(data.mass_matrix);
  if (data.mass_llt.info() != Eigen::Success) {
    data.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  actuationForce(model, data, q, u, with_derivative);
  data.qdd = data.actuation_force - data.bias;
  data.mass_llt.solveInPlace(data.qdd);
  return true;
}

}  // namespace

bool forwardDynamics(const RobotModel& model, RobotData& data, ConstVectorRef q, ConstVectorRef v,
                     ConstVectorRef u) {
  return solveForward(model, data, q, v, u, false);
}

bool forwardDynamicsDerivatives(const RobotModel& model, RobotData& data, ConstVectorRef q,
                                ConstVectorRef v, ConstVectorRef u) {
  if (!solveForward(model, data, q, v, u, true)) return false;
  const ConstVectorRef qdd(data.qdd);
  detail::accelerationPass(model, data, &v, &qdd, true);
  detail::inverseDynamicsDerivativePairs(model, data);
  actuationMatrix(model, data, q);
  const int nv = model.nv(), nu = model.nu();
  data.rhs.leftCols(nv) = data.dactuation_dq - data.dtau_dq;
  data.rhs.middleCols(nv, nv) = -data.dtau_dv;
  data.rhs.rightCols(nu) = data.actuation;
  data.mass_llt.solveInPlace(data.rhs);
  data.dqdd_dq = data.rhs.leftCols(nv);
  data.dqdd_dv = data.rhs.middleCols(nv, nv);
  data.dqdd_du = data.rhs.rightCols(nu);
  return true;
}

bool stateSpaceJacobians(const RobotModel& model, RobotData& data, ConstVectorRef x,
                         ConstVectorRef u, Eigen::Ref<Eigen::MatrixXd> a,
                         Eigen::Ref<Eigen::MatrixXd> b) {
  const int nv = model.nv();
  const bool ok = forwardDynamicsDerivatives(model, data, x.head(nv), x.tail(nv), u);
  a.setZero();
  b.setZero();
  a.topRightCorner(nv, nv).setIdentity();
  a.bottomLeftCorner(nv, nv) = data.dqdd_dq;
  a.bottomRightCorner(nv, nv) = data.dqdd_dv;
  b.bottomRows(nv) = data.dqdd_du;
  return ok;
}

}  // namespace aimpc::model
