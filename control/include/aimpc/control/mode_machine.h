// The controller's explicit mode (issue 10), one per control tick and in every log row:
//
//   balance --(task time 0, task without grasp)--> approach --(motion done)--> hold
//   balance --(task time 0, task that grasps)--> grasp --(next tick)--> interact
//   balance --(task time 0, grasp later)--> approach --(grasp time)--> grasp
//                                                 interact --(motion done)--> hold
//   any mode but stop --abort(), at the next tick--> release (one tick: the gripper opens)
//                                                     --> stop
//
//   balance   settling at the start state, before the task clock starts (settle_time);
//   approach  a task without contact moves (drive, reach), or the gripper moves to the object
//             before it grasps it (a door whose handle is elsewhere, TaskSettings);
//   grasp     the tick the gripper closes (the task's references start at the measured pose);
//   interact  holding the object, the interaction controller feeding the MPC model;
//   hold      the task's motion is done; references held (the object stays grasped);
//   release   the gripper opens and the interaction terms are cleared (after an abort);
//   stop      balance in place with the references frozen; nothing leaves this mode.
// The transitions are taken by WholeBodyController::update; abort() is the safety supervisor's
// (or the user's) way out. No allocation.
#pragma once

namespace aimpc::control {

enum class Mode { kBalance, kApproach, kGrasp, kInteract, kHold, kRelease, kStop };

const char* toString(Mode mode);

class ModeMachine {
 public:
  Mode mode() const { return mode_; }
  // One tick at task time tau [s] (negative while settling). grasps: the task grasps an
  // object, at task time grasp_time [s] (>= 0; control::graspTime); motion_done: the task's
  // motion has ended (not taken before the grasp). Returns the mode of the tick.
  Mode step(double tau, bool grasps, bool motion_done, double grasp_time = 0.0);
  // Leave the task from the next step() on: release (one tick, when an object is held), then
  // stop.
  void abort();
  bool aborted() const { return aborted_; }
  // Whether the gripper is closed in the current mode.
  bool grasping() const {
    return mode_ == Mode::kGrasp || mode_ == Mode::kInteract || (mode_ == Mode::kHold && grasped_);
  }
  // Whether the task clock and its references run (approach, grasp, interact, hold).
  bool taskActive() const {
    return mode_ == Mode::kApproach || mode_ == Mode::kGrasp || mode_ == Mode::kInteract ||
           mode_ == Mode::kHold;
  }

 private:
  Mode mode_ = Mode::kBalance;
  bool grasped_ = false, grasp_pending_ = false, aborted_ = false, abort_pending_ = false;
};

}  // namespace aimpc::control
