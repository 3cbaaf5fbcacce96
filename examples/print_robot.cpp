// Loads the shipped ballbot planning model of an installed aimpc and prints its degrees of
// freedom, its inputs with their torque limits and its total mass.
//   print_robot [MJCF]   (default: sim::planningModelPath(), share/aimpc/models of the install)
#include <aimpc/model/robot_model.h>
#include <aimpc/sim/mujoco_handle.h>
#include <aimpc/sim/robot_model_builder.h>

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  using namespace aimpc;
  try {
    const std::string path = argc > 1 ? argv[1] : sim::planningModelPath();
    const sim::MjModelPtr mj = sim::loadModel(path);
    const model::RobotModel robot = sim::buildRobotModel(mj.get());

    std::printf("model: %s\n", path.c_str());
    std::printf("dofs (%d):\n", robot.nv());
    for (int i = 0; i < robot.nv(); ++i) {
      const model::DofDescription& d = robot.dof(i);
      const char* type = d.type == model::JointType::kRevolute ? "revolute" : "prismatic";
      std::printf("  %2d %-16s %-9s parent %2d  mass %7.3f kg\n", i, d.name.c_str(), type, d.parent,
                  d.mass);
    }
    std::printf("inputs (%d):\n", robot.nu());
    for (int k = 0; k < robot.nu(); ++k) {
      const model::InputDescription& u = robot.input(k);
      const char* kind = u.kind == model::InputKind::kWheel ? "wheel" : "joint";
      std::printf("  %2d %-22s %-5s |u| <= %6.2f N m\n", k, u.name.c_str(), kind, u.limit);
    }
    std::printf("total mass: %.3f kg\n", robot.totalMass());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "print_robot: %s\n", e.what());
    return 1;
  }
}
