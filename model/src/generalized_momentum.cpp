#include "aimpc/model/generalized_momentum.h"

#include "passes.h"

namespace aimpc::model {

const Eigen::VectorXd& coriolisTransposeVelocity(const RobotModel& model, RobotData& data,
                                                 ConstVectorRef q, ConstVectorRef v) {
  detail::kinematicsPass(model, data, q);
  detail::velocityPass(model, data, v);
  const int nv = model.nv();
  for (int i = 0; i < nv; ++i)
    data.subtree_momentum[i] = data.momentum[i];
  for (int i = nv - 1; i >= 0; --i) {
    const int p = model.dof(i).parent;
    if (p >= 0) data.subtree_momentum[p] += data.subtree_momentum[i];
  }
  for (int i = 0; i < nv; ++i)
    data.coriolis_transpose_velocity[i] =
        crossMotion(data.velocity[i], data.motion_subspace[i]).dot(data.subtree_momentum[i]);
  return data.coriolis_transpose_velocity;
}

}  // namespace aimpc::model
