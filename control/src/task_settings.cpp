#include "aimpc/control/task_settings.h"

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

bool graspsAtStart(TaskType t) {
  return t == TaskType::kPush || t == TaskType::kDoor || t == TaskType::kLift;
}

}  // namespace aimpc::control
