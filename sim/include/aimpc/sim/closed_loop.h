// The MPC driving the truth model in MuJoCo (issue 4, DESIGN.md sections 1 and 6): every tick
// (the truth model's timestep, 1 ms) the measured planning state (measurement_model.h) goes
// through the newest MPC policy, tau = u*(t) + K(t)(x*(t) - x), limited to the actuator limits
// and applied after the profile's actuation latency; the MPC is updated every mpc_period with
// the references of the scenario's task.
//   synchronous mode: the update runs inside the loop on simulated time and its policy takes
//     effect mpc_latency later; bit-reproducible for a given seed;
//   real-time mode: the MPC runs in its own thread (mpc_thread.h), the loop is paced by the
//     wall clock and swaps in the newest policy without blocking; updates slower than
//     mpc_period count as overruns.
// Any MuJoCo warning ends the run as a fault naming it; a tilt beyond fall_tilt_deg is a fall.
#pragma once

#include <Eigen/Core>
#include <ostream>
#include <string>
#include <vector>

#include "aimpc/interaction/interaction_controller.h"
#include "aimpc/mpc/mpc.h"
#include "aimpc/sim/scenario.h"
#include "aimpc/sim/sim_profile.h"

namespace aimpc::sim {

struct RunOptions {
  Scenario scenario;
  SimProfile profile;
  mpc::MpcSettings mpc;
  bool realtime = false;
  unsigned seed = 1;
  std::string truth_model;     // empty = models/truth/ballbot.xml
  std::string planning_model;  // empty = models/planning/ballbot.xml
  // Interaction controller (PD, MIAC or MRAC) feeding the MPC's environment model every tick;
  // null = none (the MPC then plans with the robot alone). Both modes: in real time the terms
  // travel with each observation to the MPC thread.
  std::shared_ptr<interaction::InteractionController> controller;
};

struct RunSummary {
  bool fell = false;
  std::string fault;  // "" or what ended the run early
  std::vector<std::string> sim_warnings;
  double max_tilt_deg = 0.0;                                       // after the settle phase
  double sim_time = 0.0, wall_time = 0.0, real_time_factor = 0.0;  // [s], [s], sim / wall
  double solve_ms_p50 = 0.0, solve_ms_p99 = 0.0, solve_ms_max = 0.0;
  long mpc_updates = 0, mpc_failures = 0, overruns = 0;
  long mpc_restarts = 0;  // warm starts that failed and were re-solved from a cold start
  // during the settle phase (not part of the task metrics)
  double settle_max_tilt_deg = 0.0, settle_drift = 0.0;  // [deg], [m]
  // task metrics [m], from the end of the settle phase
  double drift = 0.0;                        // balance: largest distance of the ball from its start
  double final_error = 0.0;                  // drive: |ball - goal| at the end
  double overshoot = 0.0;                    // drive: largest travel beyond the goal along the path
  double ee_rmse = 0.0, ee_max_error = 0.0;  // reach: grasp point vs its reference line
  // End-effector force ON the robot from the momentum observer (measured torques) and the
  // augmented Jacobian, mean over the last second, and the force the truth world applied [N].
  Eigen::Vector3d ee_force_estimate = Eigen::Vector3d::Zero();
  Eigen::Vector3d ee_force_applied = Eigen::Vector3d::Zero();
  // door: door-angle RMSE of desired vs EKF-estimated and vs true angle, final errors (target
  // minus angle at the end), the largest true angle [deg]; frame_contact ends the run.
  double door_rmse_estimated_deg = 0.0, door_rmse_true_deg = 0.0;
  double door_final_error_estimated_deg = 0.0, door_final_error_true_deg = 0.0;
  double door_max_angle_deg = 0.0;
  bool frame_contact = false;
  // lift: grasp-point height error (reference minus true) RMSE and at the end [m]
  double lift_rmse = 0.0, lift_final_error = 0.0;
  // |force through the grasp| (truth), mean and largest over the task [N]
  double grasp_force_mean = 0.0, grasp_force_max = 0.0;
  // The environment terms the controller handed to the MPC at the end of the run.
  model::EnvironmentParameters environment;
  bool succeeded() const { return !fell && !frame_contact && fault.empty(); }
};

// Runs the scenario. log: CSV rows every log_period (time first); timing: one CSV row per MPC
// update with its wall time (kept out of log so that log is reproducible). Throws only for
// bad options (missing model file...), before anything runs.
RunSummary runClosedLoop(const RunOptions& options, std::ostream& log, std::ostream& timing);

std::string summaryJson(const RunOptions& options, const RunSummary& summary);

}  // namespace aimpc::sim
