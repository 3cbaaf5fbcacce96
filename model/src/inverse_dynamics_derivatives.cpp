#include "aimpc/model/inverse_dynamics_derivatives.h"

#include "passes.h"

namespace aimpc::model {

void inverseDynamicsDerivatives(const RobotModel& model, RobotData& data, ConstVectorRef q,
                                ConstVectorRef v, ConstVectorRef a) {
  detail::kinematicsPass(model, data, q);
  detail::velocityPass(model, data, v);
  detail::accelerationPass(model, data, &v, &a, true);
  detail::compositePass(model, data, true);
  detail::massMatrixFromComposite(model, data);
  detail::inverseDynamicsDerivativePairs(model, data);
}

}  // namespace aimpc::model
