#include "aimpc/control/mode_machine.h"

namespace aimpc::control {

const char* toString(Mode mode) {
  switch (mode) {
    case Mode::kBalance:
      return "balance";
    case Mode::kApproach:
      return "approach";
    case Mode::kGrasp:
      return "grasp";
    case Mode::kInteract:
      return "interact";
    case Mode::kHold:
      return "hold";
    case Mode::kRelease:
      return "release";
    case Mode::kStop:
      return "stop";
  }
  return "unknown";
}

Mode ModeMachine::step(double tau, bool grasps, bool motion_done, double grasp_time) {
  if (abort_pending_) {
    abort_pending_ = false;
    if (mode_ != Mode::kStop && mode_ != Mode::kRelease) {
      mode_ = grasped_ ? Mode::kRelease : Mode::kStop;
      return mode_;
    }
  }
  switch (mode_) {
    case Mode::kBalance:
      if (tau >= -1e-12) {
        const bool now = grasps && tau >= grasp_time - 1e-12;
        mode_ = now ? Mode::kGrasp : Mode::kApproach;
        grasped_ = now;
        grasp_pending_ = grasps && !now;
      }
      break;
    case Mode::kGrasp:
      mode_ = Mode::kInteract;
      break;
    case Mode::kApproach:
      if (grasp_pending_) {
        if (tau >= grasp_time - 1e-12) {
          mode_ = Mode::kGrasp;
          grasped_ = true;
          grasp_pending_ = false;
        }
      } else if (motion_done) {
        mode_ = Mode::kHold;
      }
      break;
    case Mode::kInteract:
      if (motion_done) mode_ = Mode::kHold;
      break;
    case Mode::kHold:
      break;
    case Mode::kRelease:
      mode_ = Mode::kStop;
      grasped_ = false;
      grasp_pending_ = false;
      break;
    case Mode::kStop:
      break;
  }
  return mode_;
}

void ModeMachine::abort() {
  aborted_ = true;
  abort_pending_ = true;
}

}  // namespace aimpc::control
