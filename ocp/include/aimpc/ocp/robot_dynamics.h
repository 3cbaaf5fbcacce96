// Rigid-body robot dynamics as an OCP Dynamics: x = [q; v], u = actuator inputs,
// f(x, u) = [v; M(q)^-1 (S^T(q) u - n(q, v))] (paper eq. 7a without environment terms).
#pragma once

#include "aimpc/model/robot_data.h"
#include "aimpc/model/robot_model.h"
#include "aimpc/ocp/dynamics.h"

namespace aimpc::ocp {

class RobotDynamics : public Dynamics {
 public:
  // Keeps a reference to model: it must outlive this object.
  explicit RobotDynamics(const model::RobotModel& model) : model_(model) {}
  int nx() const override { return model_.nx(); }
  int nu() const override { return model_.nu(); }
  std::unique_ptr<DynamicsData> createData() const override;
  bool flow(DynamicsData& data, double t, ConstVectorRef x, ConstVectorRef u,
            VectorRef xdot) const override;
  bool linearize(DynamicsData& data, double t, ConstVectorRef x, ConstVectorRef u, VectorRef xdot,
                 MatrixRef a, MatrixRef b) const override;
  const model::RobotModel& model() const { return model_; }

 private:
  const model::RobotModel& model_;
};

}  // namespace aimpc::ocp
