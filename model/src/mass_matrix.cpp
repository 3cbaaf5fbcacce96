#include "aimpc/model/mass_matrix.h"

#include "passes.h"

namespace aimpc::model {

const Eigen::MatrixXd& massMatrix(const RobotModel& model, RobotData& data, ConstVectorRef q) {
  detail::kinematicsPass(model, data, q);
  detail::compositePass(model, data, false);
  detail::massMatrixFromComposite(model, data);
  return data.mass_matrix;
}

}  // namespace aimpc::model
