// Seeded random robot descriptions for the core's contract tests: branching trees with revolute
// and prismatic joints, arbitrary axes, placements and inertias, optionally on an omniwheel
// ballbot base (dofs 0-4 = x, y, yaw, pitch, roll) with wheel and joint inputs.
#pragma once

#include <Eigen/Geometry>
#include <random>

#include "aimpc/model/robot_model.h"

namespace aimpc::testing {

inline model::RobotDescription randomRobot(unsigned seed, int n_extra, bool ballbot) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  auto vec = [&] { return Eigen::Vector3d(uni(rng), uni(rng), uni(rng)); };
  auto rot = [&] {
    return Eigen::Quaterniond(uni(rng), uni(rng), uni(rng), uni(rng))
        .normalized()
        .toRotationMatrix();
  };
  auto inertia = [&] {
    const Eigen::Matrix3d r = rot();
    const Eigen::Vector3d d(0.05 + 0.1 * std::abs(uni(rng)), 0.05 + 0.1 * std::abs(uni(rng)),
                            0.05 + 0.1 * std::abs(uni(rng)));
    // principal moments satisfying the triangle inequality
    const Eigen::Vector3d p(d.y() + d.z(), d.x() + d.z(), d.x() + d.y());
    return Eigen::Matrix3d(r * p.asDiagonal() * r.transpose());
  };
  model::RobotDescription desc;
  int base = 0;
  if (ballbot) {
    const char* names[5] = {"ball_x", "ball_y", "base_yaw", "base_pitch", "base_roll"};
    const Eigen::Vector3d axes[5] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                     Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
                                     Eigen::Vector3d::UnitX()};
    for (int i = 0; i < 5; ++i) {
      model::DofDescription d;
      d.name = names[i];
      d.type = i < 2 ? model::JointType::kPrismatic : model::JointType::kRevolute;
      d.parent = i - 1;
      d.axis = axes[i];
      if (i == 0) d.placement_translation = Eigen::Vector3d(0, 0, 0.125);
      if (i < 2) d.armature = 1.06;
      if (i == 1) d.mass = 2.65;
      if (i == 4) {
        d.mass = 18.0;
        d.com = Eigen::Vector3d(0.01, -0.02, 0.2);
        d.inertia_com = inertia() * 10.0;
      }
      desc.dofs.push_back(d);
    }
    base = 5;
    desc.has_omniwheels = true;
    auto& w = desc.omniwheels;
    w.dof_x = 0, w.dof_y = 1, w.dof_yaw = 2, w.dof_pitch = 3, w.dof_roll = 4;
    w.ball_radius = 0.125;
    w.wheel_radius = 0.064;
    w.zenith = M_PI / 4;
    w.azimuth = {0.0, 2 * M_PI / 3, 4 * M_PI / 3};
    for (int i = 0; i < 3; ++i)
      desc.inputs.push_back(
          {std::string("wheel_").append(std::to_string(i)), model::InputKind::kWheel, i, 1.0, 10});
  }
  for (int k = 0; k < n_extra; ++k) {
    const int i = base + k;
    model::DofDescription d;
    d.name = std::string("j").append(std::to_string(i));
    d.type = (rng() % 4 == 0) ? model::JointType::kPrismatic : model::JointType::kRevolute;
    // parent: any earlier dof (branching) or the world for a pure tree
    d.parent = i == 0 ? -1 : static_cast<int>(rng() % (i + (ballbot ? 0 : 1))) - (ballbot ? 0 : 1);
    if (ballbot && d.parent < 4) d.parent = 4;
    d.placement_rotation = rot();
    d.placement_translation = 0.3 * vec();
    d.axis = vec().normalized();
    d.armature = 0.01 * std::abs(uni(rng));
    d.mass = 0.5 + std::abs(uni(rng));
    d.com = 0.2 * vec();
    d.inertia_com = 0.1 * inertia();
    desc.dofs.push_back(d);
    desc.inputs.push_back(
        {std::string("u_").append(d.name), model::InputKind::kJoint, i, 1.0 + 0.5 * uni(rng), 20});
  }
  desc.frames.push_back({"tip", static_cast<int>(desc.dofs.size()) - 1, rot(), 0.2 * vec()});
  return desc;
}

}  // namespace aimpc::testing
