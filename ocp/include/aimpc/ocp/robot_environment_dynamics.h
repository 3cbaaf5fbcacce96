// The MPC model of paper eq. 8: the robot plus the 1-D environment along the manipulation
// direction (model/environment_dynamics.h), as an OCP Dynamics. The environment parameters
// (m, b, k, f_s, x0, v, f_ee) are set between MPC iterations with setParameters(), which keeps
// m, b, k >= 0 and limits how fast each parameter may change (per second of time between two
// calls); both adjustments are reported in the returned ParameterUpdate, never silent.
#pragma once

#include "aimpc/model/environment_dynamics.h"
#include "aimpc/model/robot_model.h"
#include "aimpc/ocp/dynamics.h"

namespace aimpc::ocp {

struct EnvironmentRateLimits {    // largest change per second
  double mass = 20.0;             // [kg/s]
  double damping = 200.0;         // [N s/m / s]
  double stiffness = 2000.0;      // [N/m / s]
  double static_force = 200.0;    // [N/s]
  double virtual_force = 2000.0;  // [N/s], per component
};

struct ParameterUpdate {
  bool projected = false;     // a negative m, b or k was raised to 0
  bool rate_limited = false;  // some parameter moved less than requested
  bool rejected = false;      // non-finite or invalid request: parameters unchanged
};

class RobotEnvironmentDynamics : public Dynamics {
 public:
  // frame: the end-effector frame name. Throws std::invalid_argument when it is missing.
  RobotEnvironmentDynamics(const model::RobotModel& model, const std::string& frame,
                           EnvironmentRateLimits limits = {});
  int nx() const override { return model_.nx(); }
  int nu() const override { return model_.nu(); }
  std::unique_ptr<DynamicsData> createData() const override;
  bool flow(DynamicsData& data, double t, ConstVectorRef x, ConstVectorRef u,
            VectorRef xdot) const override;
  bool linearize(DynamicsData& data, double t, ConstVectorRef x, ConstVectorRef u, VectorRef xdot,
                 MatrixRef a, MatrixRef b) const override;

  // Moves the parameters towards `requested` (its frame field is ignored); dt [s] since the
  // previous call (<= 0: first call, no rate limit).
  ParameterUpdate setParameters(const model::EnvironmentParameters& requested, double dt);
  const model::EnvironmentParameters& parameters() const { return env_; }
  void setExternalForce(const Eigen::Ref<const Eigen::VectorXd>& f) { external_force_ = f; }
  const model::RobotModel& model() const { return model_; }

 private:
  const model::RobotModel& model_;
  model::EnvironmentParameters env_;
  EnvironmentRateLimits limits_;
  Eigen::VectorXd external_force_;
};

}  // namespace aimpc::ocp
