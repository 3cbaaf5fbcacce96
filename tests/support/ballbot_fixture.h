// Shared fixture: the shipped planning and truth MJCF models, the RobotModel built from the
// planning model, and seeded random planning states.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "aimpc/model/robot_data.h"
#include "aimpc/sim/mujoco_handle.h"
#include "aimpc/sim/robot_model_builder.h"

namespace aimpc::testing {

struct PlanningModel {
  sim::MjModelPtr mj = sim::loadModel(sim::planningModelPath());
  sim::MjDataPtr mjd = sim::makeData(mj.get());
  model::RobotModel robot = sim::buildRobotModel(mj.get());
  model::RobotData data{robot};
};

// q in [-0.4, 0.4] on every joint (+-2 m on the slides) and inside joint ranges, v in [-2, 2],
// u within the limits.
struct RandomState {
  explicit RandomState(unsigned seed) : rng(seed) {}
  Eigen::VectorXd q(const model::RobotModel& m) {
    Eigen::VectorXd q(m.nv());
    for (int i = 0; i < m.nv(); ++i) {
      const double r = m.dof(i).type == model::JointType::kPrismatic ? 2.0 : 0.4;
      const double lo = m.dof(i).limited ? std::max(-r, m.dof(i).lower) : -r;
      const double hi = m.dof(i).limited ? std::min(r, m.dof(i).upper) : r;
      q[i] = lo + (hi - lo) * 0.5 * (uni(rng) + 1.0);
    }
    return q;
  }
  Eigen::VectorXd v(const model::RobotModel& m) {
    Eigen::VectorXd v(m.nv());
    for (int i = 0; i < m.nv(); ++i)
      v[i] = 2.0 * uni(rng);
    return v;
  }
  Eigen::VectorXd u(const model::RobotModel& m) {
    Eigen::VectorXd u(m.nu());
    for (int k = 0; k < m.nu(); ++k)
      u[k] = m.input(k).limit * uni(rng);
    return u;
  }
  std::mt19937 rng;
  std::uniform_real_distribution<double> uni{-1.0, 1.0};
};

}  // namespace aimpc::testing
