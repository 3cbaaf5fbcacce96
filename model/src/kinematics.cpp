#include "aimpc/model/kinematics.h"

#include "passes.h"

namespace aimpc::model {

void forwardKinematics(const RobotModel& model, RobotData& data, ConstVectorRef q) {
  detail::kinematicsPass(model, data, q);
}

void forwardKinematics(const RobotModel& model, RobotData& data, ConstVectorRef q,
                       ConstVectorRef v) {
  detail::kinematicsPass(model, data, q);
  detail::velocityPass(model, data, v);
}

}  // namespace aimpc::model
