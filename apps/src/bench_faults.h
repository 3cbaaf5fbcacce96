// `aimpc bench faults` (issue 12): the fault catalogue, run through `aimpc run`'s own path
// (each case is a shipped scenario with `--set` assignments: a `faults:` list of
// sim/fault_injector.h, a payload, a door beyond the robot), `jobs` runs at a time.
//   groups: sensor (every channel and kind for 100 ms, standing, driving, opening the light
//   door, lifting), push (the base and the gripper, standing and during the door), actuator
//   (a weak, a dead, a saturated motor), mpc (stalls and forced failures), capacity (tasks beyond
//   the robot: a 6 kg lift, a door to 120 deg, 40 N m of hinge friction, a stuck door).
//   outcome per case: completed (success), aborted (the safety supervisor aborted the task and
//   the robot did not fall), fell, or failed (another fault: a frame contact, a missed grasp).
// Targets (summary.json "targets"): no fall in the whole catalogue; every sensor case (100 ms)
// completed; every capacity case aborted, with the true grasp force never above
// grasp_force_limit; every case's own expectation (completed, aborted, or either).
// With push_limit, instead: for each direction (+x, -x, +y, -y) and situation (standing with
// the MPC, during the light door with the MPC, standing with the fallback LQR alone) the largest
// 0.1 s push on the base [N s] the robot recovers from (no fall, no frame contact; a safe abort
// counts as recovered), by bisection over [0, 80] N s (the search's falls are its measurement,
// not catalogue falls), into push_limit.json and push_limit.md.
// Writes DIR/<case>/ (as `aimpc run`), DIR/table.md, DIR/summary.json, through a staging folder
// renamed into place at the end (apps/src/output.h); SIGINT/SIGTERM stop it (no case starts,
// the running ones end at their next tick). Exit code: 0 every target met, 1 a target missed or
// a write failed, 2 bad input, 130/143 stopped by a signal.
#pragma once

#include <string>

namespace aimpc::apps {

struct BenchFaultsOptions {
  std::string out = "results/faults";
  int jobs = 0;  // 0 = one per hardware thread
  std::string profile = "hardware";
  unsigned seed = 1;
  std::string filter;              // run only cases whose name contains this ("" = all)
  double grasp_force_limit = 150;  // [N] the capacity cases' bound on the true grasp force
  bool push_limit = false;
  bool overwrite = false;  // replace a non-empty `out` (else refused)
};

int benchFaults(const BenchFaultsOptions& options);

}  // namespace aimpc::apps
