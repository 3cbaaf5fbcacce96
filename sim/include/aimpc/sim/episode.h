// One episode: the controller (control::WholeBodyController) driving the simulated world
// (world.h), recorded (recorder.h) and measured against the truth (episode_metrics.h). The loop
// is the seam of DESIGN.md section 2, the same as any robot's:
//
//   readings = world.sense();  command = controller.update(t, readings);
//   world.act(command);  recorder.record(...);  world.step();
//
//   synchronous mode: the MPC update runs inside the tick on simulated time and its policy
//     takes effect mpc_latency later; bit-reproducible for a given seed;
//   real-time mode: the MPC runs in its own thread, the loop is paced by the wall clock.
// A true tilt beyond fall_tilt_deg is a fall, a door-frame contact or a MuJoCo warning a fault;
// each ends the episode.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "aimpc/control/whole_body_controller.h"
#include "aimpc/interaction/interaction_controller.h"
#include "aimpc/mpc/mpc.h"
#include "aimpc/sim/robot_spec.h"
#include "aimpc/sim/scenario.h"
#include "aimpc/sim/sim_profile.h"

namespace aimpc::sim {

class World;

// What an observer gets each tick: the truth an episode computes anyway.
struct EpisodeTick {
  double time = 0.0, task_time = 0.0;            // [s]
  double tilt_deg = 0.0;                         // true base tilt [deg]
  Eigen::Vector3d ee = Eigen::Vector3d::Zero();  // true grasp point [m, world]
  double door_deg = 0.0;                         // true door angle [deg] (0 without a door)
};

// Watches an episode tick by tick (the video, the live viewer): called once per tick after the
// command was applied and the row logged, before mj_step. An observer reads the world and the
// controller; the only change it may make is World::setPerturbation (the viewer's mouse push,
// which the controller never knows). A synchronous log is the same with or without observers.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void tick(const EpisodeTick& tick, World& world,
                    const control::WholeBodyController& controller) = 0;
};

struct RunOptions {
  Scenario scenario;
  SimProfile profile;
  mpc::MpcSettings mpc;
  bool realtime = false;
  unsigned seed = 1;
  RobotSpec robot;          // the robot description (defaults: the shipped ballbot)
  std::string truth_model;  // overrides the scene / the robot's truth model ("" = none)
  // Interaction controller (PD, MIAC or MRAC) feeding the MPC's environment model every tick;
  // null = none (the MPC then plans with the robot alone).
  std::shared_ptr<interaction::InteractionController> controller;
  // When set and true (e.g. from a signal handler), the episode ends at the next tick boundary,
  // after the row of that tick, with RunSummary::interrupted. Not owned; must outlive the run.
  const std::atomic<bool>* stop_requested = nullptr;
  // Called every tick (not owned; must outlive the run).
  std::vector<EpisodeObserver*> observers;
};

struct RunSummary {
  bool fell = false;
  std::string fault;         // "" or what ended the run early
  bool interrupted = false;  // ended by RunOptions::stop_requested (never a success)
  std::vector<std::string> sim_warnings;
  double max_tilt_deg = 0.0;  // after the settle phase (and the fall's tilt, even while settling)
  double sim_time = 0.0, wall_time = 0.0, real_time_factor = 0.0;  // [s], [s], sim / wall
  double solve_ms_p50 = 0.0, solve_ms_p99 = 0.0, solve_ms_max = 0.0;
  long mpc_updates = 0, mpc_failures = 0, overruns = 0;
  long mpc_restarts = 0;  // warm starts that failed and were re-solved from a cold start (real
                          // time: of the updates in timing.csv)
  long mpc_exact_model_retries = 0;    // SLQ rollouts retried with the exact models' gains
  long mpc_not_started = 0;            // real time: observations no update took (a busy MPC thread)
  long mpc_records_dropped = 0;        // real time: updates missing from timing.csv (a full ring)
  std::string final_mode = "balance";  // the controller's mode at the end
  bool mobile_base = false;  // the robot balances on a ball (tilt, drift, ball estimate apply)
  // during the settle phase (not part of the task metrics)
  double settle_max_tilt_deg = 0.0, settle_drift = 0.0;  // [deg], [m]
  // task metrics [m], from the end of the settle phase
  double drift = 0.0;                        // balance: largest distance of the ball from its start
  double final_error = 0.0;                  // drive: |ball - goal| at the end
  double overshoot = 0.0;                    // drive: largest travel beyond the goal along the path
  double ee_rmse = 0.0, ee_max_error = 0.0;  // reach: grasp point vs its reference line
  // The controller's state estimate against the truth: largest ball position and velocity
  // error [m, m/s] over the task (0 for a fixed base).
  double estimate_ball_error = 0.0, estimate_ball_rate_error = 0.0;
  // End-effector force ON the robot from the momentum observer (measured torques) and the
  // augmented Jacobian, mean over the last second, and the force the truth world applied [N].
  Eigen::Vector3d ee_force_estimate = Eigen::Vector3d::Zero();
  Eigen::Vector3d ee_force_applied = Eigen::Vector3d::Zero();
  // door: door-angle RMSE of desired vs EKF-estimated and vs true angle, final errors (target
  // minus angle at the end), the largest true angle [deg]; frame_contact ends the run.
  double door_rmse_estimated_deg = 0.0, door_rmse_true_deg = 0.0;
  double door_final_error_estimated_deg = 0.0, door_final_error_true_deg = 0.0;
  double door_max_angle_deg = 0.0;
  double door_yaw_estimated_deg = 0.0;  // the EKF's door yaw at the end (true: the scene's)
  bool frame_contact = false;
  // lift: grasp-point height error (reference minus true) RMSE and at the end [m]
  double lift_rmse = 0.0, lift_final_error = 0.0;
  // |force through the grasp| (truth), mean and largest over the task [N]
  double grasp_force_mean = 0.0, grasp_force_max = 0.0;
  // The environment terms the controller handed to the MPC at the end of the run.
  model::EnvironmentParameters environment;
  // The safety supervisor (control/safety_supervisor.h): its events, and whether it aborted
  // the task (then the run is not a success) and why.
  struct SafetyEvent {
    double time = 0.0;  // [s]
    std::string trigger, action;
    double value = 0.0, limit = 0.0;
  };
  std::vector<SafetyEvent> safety_events;
  long safety_events_seen = 0;  // including those the controller did not keep
  bool safety_aborted = false;
  std::string safety_reason;  // "" or "trigger (value > limit) at t = ... s: action"
  bool succeeded() const {
    return !fell && !frame_contact && fault.empty() && !interrupted && !safety_aborted;
  }
};

// Which of RunSummary's metrics apply to a run; summary.json and the bench summaries leave the
// others out instead of writing 0 (docs/log-format.md, "summary.json"). Run facts (success,
// fell, fault, MPC times, safety, the force estimate) always apply.
struct ApplicableMetrics {
  bool tilt = false;             // max_tilt_deg, settle phase, ball estimate: a balancing base
  bool drift = false;            // drift_m: a balancing base whose ball holds its place
                                 // (balance, reach, lift)
  bool drive = false;            // final_error_m, overshoot_m: drive
  bool ee_tracking = false;      // ee_rmse_m, ee_max_error_m: reach, push, door, lift
  bool grasp_force = false;      // grasp_force_n: a grasp through a connect equality (push, door)
  bool door = false;             // door: door
  bool lift = false;             // lift: lift
  bool environment = false;      // environment: an interaction controller
  bool disturbance = false;      // ee_force_applied_n: a non-zero disturbance force
  bool mpc_not_started = false;  // real-time mode (also mpc_timing_rows_dropped)
};
ApplicableMetrics applicableMetrics(const RunOptions& options, const RunSummary& summary);

// The controller's configuration for a scenario on a robot: the planning model of the robot
// description built into a RobotModel, the task of the scenario with the robot's initial pose
// under the scenario's `initial:`. control_period is left at its default (set it to the world's
// timestep). Throws MujocoError for an unusable planning model.
control::ControllerConfig controllerConfig(
    const Scenario& scenario, const RobotSpec& robot, const mpc::MpcSettings& mpc,
    std::shared_ptr<interaction::InteractionController> interaction, bool realtime = false);

// Runs the scenario. log: CSV rows every log_period (time first); timing: one CSV row per
// synchronous MPC update with its wall time (kept out of log so that log is reproducible).
// Throws only for bad options (missing model file, unknown name...), before anything runs.
RunSummary runEpisode(const RunOptions& options, std::ostream& log, std::ostream& timing);

}  // namespace aimpc::sim
