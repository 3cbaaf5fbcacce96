// The planning state x = (q, v) of the ballbot manipulator read from, and written to, the truth
// model (models/truth/ballbot.xml): free ball + base on a ball joint + arm (+ wrist).
//   q = [x, y, yaw, pitch, roll, arm...]: ball centre [m], base ZYX Euler angles [rad] from the
//   base body's world orientation, arm joint angles [rad]; v = their rates.
// The ball's own rotation is not part of x: writing x sets it to roll without slip or spin,
// omega_ball = [-ydot, xdot, 0] / R_b. Joint addresses are found by name once.
// For a planning model without omniwheels (a fixed-base arm) every planning dof is a truth
// joint of the same name.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "aimpc/model/robot_model.h"

namespace aimpc::sim {

class BallbotTruthState {
 public:
  // Finds ball_free, base_ball and the planning model's arm joints (by name) in the truth model.
  BallbotTruthState(const mjModel* truth, const model::RobotModel& planning);
  // x from qpos/qvel (perfect measurement). x must have size 2 nv.
  void read(const mjModel* m, const mjData* d, Eigen::Ref<Eigen::VectorXd> x) const;
  // Sets qpos/qvel from x (ball height R_b, ball orientation identity, joints not in the
  // planning model at zero) and calls mj_forward.
  void write(const mjModel* m, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& x) const;

 private:
  const model::RobotModel& planning_;
  int ball_qpos_ = -1, ball_dof_ = -1, base_qpos_ = -1, base_dof_ = -1;
  double ball_radius_ = 0.0;
  // planning dof index -> truth (qpos, dof) address for the arm joints
  std::vector<int> arm_dof_, arm_truth_qpos_, arm_truth_dof_;
};

}  // namespace aimpc::sim
