#include "aimpc/ocp/robot_dynamics.h"

#include "aimpc/model/forward_dynamics.h"

namespace aimpc::ocp {
namespace {
struct RobotDynamicsData : DynamicsData {
  explicit RobotDynamicsData(const model::RobotModel& m) : robot(m) {}
  model::RobotData robot;
};
}  // namespace

std::unique_ptr<DynamicsData> RobotDynamics::createData() const {
  return std::make_unique<RobotDynamicsData>(model_);
}

bool RobotDynamics::flow(DynamicsData& data, double, ConstVectorRef x, ConstVectorRef u,
                         VectorRef xdot) const {
  auto& d = static_cast<RobotDynamicsData&>(data).robot;
  const int nv = model_.nv();
  d.external_force = external_force_;
  if (!model::forwardDynamics(model_, d, x.head(nv), x.tail(nv), u)) return false;
  xdot.head(nv) = x.tail(nv);
  xdot.tail(nv) = d.qdd;
  return true;
}

bool RobotDynamics::linearize(DynamicsData& data, double, ConstVectorRef x, ConstVectorRef u,
                              VectorRef xdot, MatrixRef a, MatrixRef b) const {
  auto& d = static_cast<RobotDynamicsData&>(data).robot;
  const int nv = model_.nv();
  d.external_force = external_force_;
  if (!model::stateSpaceJacobians(model_, d, x, u, a, b)) return false;
  xdot.head(nv) = x.tail(nv);
  xdot.tail(nv) = d.qdd;
  return true;
}

}  // namespace aimpc::ocp
