// `aimpc bench mpc`: MPC update timing on the ballbot manipulator (16 states, 6 inputs) or the
// arm-less ballbot (`--problem ballbot-base`, 10 states, 3 wheels, Q = 10 diag(10, 10, 40, 0,
// 0, 4, 4, 4, 2, 2), R = 2 I) in closed loop with the planning model as the plant (RK4, 1 ms),
// an MPC update every 5 ms along a moving reference (the base on a 0.5 m circle in 8 s).
// `--problem ballbot-environment` is the manipulator with the robot-environment model of eq. 8
// (ocp/robot_environment_dynamics.h) in MPC and plant: a load of 2 kg, 13 N s/m and -2 N along
// world x at the grasp point, as MIAC identifies the push's cart.
// `--problem door` times the door task's actual problem: config/scenarios/door_light.yaml with
// MIAC in the `sim` profile, run synchronously as `aimpc run` does (the state estimate, the
// environment model, the end-effector cost and the guide); update_us from its timing rows, and
// `overruns` the updates longer than the 5 ms period (no split); `updates` > 0 ends the run
// after that many (settling included).
// Per-update wall time p50/p99/max and the split (rollout, linearization, backward pass, line
// search) for every solver of --solvers (default: the configured solver.algorithm, then the
// other; the rest of the solver settings as configured) and every worker-thread count of
// --threads (default 1, 2), printed as one JSON object: the first solver's figures under the
// top-level keys `one_thread`, `two_threads` (`threads_<n>` for other counts) with its name in
// `solver`, every solver's under `solvers.<name>`.
#pragma once

#include <string>
#include <vector>

namespace aimpc::apps {

struct BenchMpcOptions {
  std::string problem = "ballbot-manipulator";  // or "ballbot-environment", "ballbot-base", "door"
  int updates = 0;                              // 0 = 600 (door: the whole scenario, 2200 updates)
  std::string config;  // MPC settings YAML; empty = config/mpc.yaml (threads set to 1 and 2)
  std::vector<std::string> solvers;   // solver.algorithm values; empty = the configured one, then
                                      // the other
  std::vector<int> threads = {1, 2};  // solver.threads values
};

std::string benchMpc(const BenchMpcOptions& options);

}  // namespace aimpc::apps
