// Rigid-body robot dynamics as an OCP Dynamics: x = [q; v], u = actuator inputs,
// f(x, u) = [v; M(q)^-1 (S^T(q) u + f_ext - n(q, v))] (paper eq. 7a without environment terms;
// f_ext a constant generalized force parameter, zero by default).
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
  // Constant generalized force f_ext (size nv) added to the dynamics, e.g. the momentum
  // observer's estimate of the model offset. Set between MPC iterations, never during one.
  void setExternalForce(const Eigen::Ref<const Eigen::VectorXd>& f) { external_force_ = f; }
  const Eigen::VectorXd& externalForce() const { return external_force_; }

 private:
  const model::RobotModel& model_;
  Eigen::VectorXd external_force_ = Eigen::VectorXd::Zero(model_.nv());
};

}  // namespace aimpc::ocp
