// Makes MuJoCo integrate the planning model with the configuration-dependent omniwheel map:
// the planning MJCF's wheel actuators are gear-0 placeholders, so before each MuJoCo forward
// pass we write qfrc_applied = S^T(q) u restricted to the wheel inputs (the arm motors are real
// MuJoCo motors). Used to compare our dynamics with MuJoCo's and by `aimpc bench dynamics`
// (mjd_transitionFD calls mjcb_control internally, so B includes the wheel map).
#pragma once

#include <mujoco/mujoco.h>

#include "aimpc/model/robot_data.h"
#include "aimpc/model/robot_model.h"

namespace aimpc::sim {

class PlanningActuation {
 public:
  explicit PlanningActuation(const model::RobotModel& model);
  // qfrc_applied = S^T(qpos) ctrl over the wheel inputs only.
  void apply(const mjModel* m, mjData* d);

 private:
  const model::RobotModel& model_;
  model::RobotData data_;
  Eigen::VectorXd wheel_u_;
};

// Installs mjcb_control = actuation.apply for its lifetime (MuJoCo's callback is global: one at
// a time; the previous callback is restored).
class ScopedControlCallback {
 public:
  explicit ScopedControlCallback(PlanningActuation& actuation);
  ~ScopedControlCallback();
  ScopedControlCallback(const ScopedControlCallback&) = delete;
  ScopedControlCallback& operator=(const ScopedControlCallback&) = delete;

 private:
  mjfGeneric previous_;
};

}  // namespace aimpc::sim
