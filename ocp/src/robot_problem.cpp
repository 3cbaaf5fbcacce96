#include "aimpc/ocp/robot_problem.h"

#include <stdexcept>

#include "aimpc/ocp/box_soft_constraint.h"
#include "aimpc/ocp/end_effector_pose_cost.h"
#include "aimpc/ocp/quadratic_cost.h"
#include "aimpc/ocp/robot_dynamics.h"

namespace aimpc::ocp {

RobotProblemSettings defaultRobotProblemSettings(const model::RobotModel& model) {
  const int nv = model.nv();
  RobotProblemSettings s;
  s.state_weights = Vector::Zero(2 * nv);
  s.input_weights = Vector::Zero(model.nu());
  const auto& w = model.omniwheels();
  for (int i = 0; i < nv; ++i) {
    double pos = 500.0, rate = 100.0;  // arm joints: 10 * (50, 10) / 10
    if (model.hasOmniwheels()) {
      if (i == w.dof_x || i == w.dof_y) pos = 100.0, rate = 40.0;
      if (i == w.dof_yaw) pos = 400.0, rate = 40.0;
      if (i == w.dof_pitch || i == w.dof_roll) pos = 0.0, rate = 20.0;
    }
    s.state_weights[i] = pos;
    s.state_weights[nv + i] = rate;
  }
  for (int k = 0; k < model.nu(); ++k)
    s.input_weights[k] = model.input(k).kind == model::InputKind::kWheel ? 2.0 : 0.5;
  s.terminal_weights = 10.0 * s.state_weights;
  return s;
}

OptimalControlProblem makeRobotProblem(const model::RobotModel& model,
                                       const RobotProblemSettings& s) {
  const int nx = model.nx(), nu = model.nu(), nv = model.nv();
  if (s.state_weights.size() != nx) throw std::invalid_argument("state_weights: size != nx");
  if (s.input_weights.size() != nu) throw std::invalid_argument("input_weights: size != nu");
  if (s.terminal_weights.size() != nx) throw std::invalid_argument("terminal_weights: size != nx");
  OptimalControlProblem p;
  p.dynamics = std::make_shared<RobotDynamics>(model);
  p.running.push_back(
      std::make_shared<QuadraticTrackingCost>("tracking", s.state_weights, s.input_weights));
  if (s.end_effector_cost)
    p.running.push_back(std::make_shared<EndEffectorPoseCost>(
        "end_effector", model, s.end_effector_frame, s.end_effector_weights));
  if (s.joint_limits) {
    std::vector<BoxBound> bounds;
    for (int i = 0; i < nv; ++i)
      if (model.dof(i).limited)
        bounds.push_back({BoxBound::Kind::kState, i, model.dof(i).lower, model.dof(i).upper});
    if (!bounds.empty())
      p.running.push_back(std::make_shared<BoxSoftConstraint>(
          "joint_limits", nx, nu, bounds, s.joint_limit_mu, s.joint_limit_delta));
  }
  if (s.torque_limits) {
    std::vector<BoxBound> bounds;
    for (int k = 0; k < nu; ++k)
      bounds.push_back({BoxBound::Kind::kInput, k, -model.input(k).limit, model.input(k).limit});
    p.running.push_back(std::make_shared<BoxSoftConstraint>(
        "torque_limits", nx, nu, bounds, s.torque_limit_mu, s.torque_limit_delta));
  }
  p.terminal.push_back(
      std::make_shared<QuadraticTrackingCost>("terminal", s.terminal_weights, Vector()));
  return p;
}

}  // namespace aimpc::ocp
