#include "aimpc/model/inverse_dynamics.h"

#include "passes.h"

namespace aimpc::model {

const Eigen::VectorXd& inverseDynamics(const RobotModel& model, RobotData& data, ConstVectorRef q,
                                       ConstVectorRef v, ConstVectorRef a) {
  detail::kinematicsPass(model, data, q);
  detail::velocityPass(model, data, v);
  detail::accelerationPass(model, data, &v, &a, true);
  return data.tau;
}

const Eigen::VectorXd& biasForces(const RobotModel& model, RobotData& data, ConstVectorRef q,
                                  ConstVectorRef v) {
  detail::kinematicsPass(model, data, q);
  detail::velocityPass(model, data, v);
  detail::accelerationPass(model, data, &v, nullptr, true);
  data.bias = data.tau;
  return data.bias;
}

const Eigen::VectorXd& gravityForces(const RobotModel& model, RobotData& data, ConstVectorRef q) {
  detail::kinematicsPass(model, data, q);
  detail::accelerationPass(model, data, nullptr, nullptr, true);
  data.gravity_torque = data.tau;
  return data.gravity_torque;
}

}  // namespace aimpc::model
