#include "aimpc/control/task_settings.h"

#include <cmath>

namespace aimpc::control {

const char* toString(TaskType t) {
  switch (t) {
    case TaskType::kBalance:
      return "balance";
    case TaskType::kDrive:
      return "drive";
    case TaskType::kReach:
      return "reach";
    case TaskType::kPush:
      return "push";
    case TaskType::kDoor:
      return "door";
    case TaskType::kLift:
      return "lift";
  }
  return "unknown";
}

bool graspsObject(TaskType t) {
  return t == TaskType::kPush || t == TaskType::kDoor || t == TaskType::kLift;
}

double graspTime(const TaskSettings& s) {
  return s.task == TaskType::kDoor && std::isfinite(s.door_handle_height) ? s.door_approach_time
                                                                          : 0.0;
}

}  // namespace aimpc::control
