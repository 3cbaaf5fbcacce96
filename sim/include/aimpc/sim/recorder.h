// Writes what an episode produces (docs/log-format.md): log.csv (one row every log_period:
// time and task time, true state, the controller's reference, applied and measured torques,
// grasp point and its reference, tilt, MPC status, environment terms, force estimate, grasp
// force, door angles, the controller's state estimate, safety action and mode), timing.csv (one
// row per synchronous MPC update with its wall time; kept out of log.csv so that a synchronous
// log is byte-identical for a seed) and the summary JSON. Streams are flushed at the end; nothing
// is written before the header.
//
// Column names carry their unit as a suffix (SI, frames in docs/log-format.md): `_s`, `_m`,
// `_rad`, `_m_s`, `_rad_s`, `_nm`, `_n`, `_kg`, `_ns_per_m`, `_n_per_m`, `_deg`, `_ms`. A dof's
// unit follows its joint type in the planning model (prismatic: m, m/s; revolute: rad, rad/s);
// an input's follows the dof it drives (a joint input on a prismatic dof: N; otherwise N m).
#pragma once

#include <ostream>
#include <string>

#include "aimpc/control/whole_body_controller.h"
#include "aimpc/sim/episode.h"
#include "aimpc/sim/world.h"

namespace aimpc::sim {

// mpc_status in log.csv and status in timing.csv: the solver::SolverStatus value as an integer
// (0 converged, 1 iteration limit, 2 no descent, 3 non-finite, 4 regularization limit), or one
// of these codes of the recorder's own.
inline constexpr int kMpcStatusNone = -1;  // no MPC update recorded yet
int mpcStatusCode(solver::SolverStatus status);

// Unit suffix of a dof's position and rate columns ("m", "m_s" or "rad", "rad_s"), of an input's
// torque columns ("nm", or "n" for a joint input on a prismatic dof).
std::string positionUnit(const model::DofDescription& dof);
std::string rateUnit(const model::DofDescription& dof);
std::string inputUnit(const model::RobotModel& planning, int input);

class Recorder {
 public:
  // settle_time [s]: the scenario's, subtracted from time for the task_time_s column.
  Recorder(const model::RobotModel& planning, double settle_time, std::ostream& log,
           std::ostream& timing);
  void writeHeaders();
  // One log row at time t [s]: the truth x, the world, the controller's last tick.
  void logRow(double t, const Eigen::VectorXd& x_true, const Eigen::Vector3d& ee_true,
              double tilt_deg, double door_true_deg, const Eigen::Vector3d& grasp_force,
              const World& world, const control::WholeBodyController& controller);
  // One timing.csv row per MPC update (synchronous: each update; real time: each record of the
  // MPC thread, in update order); the log's mpc_status is the latest one's.
  void timingRow(const control::MpcUpdateInfo& update);
  void flush();

 private:
  const model::RobotModel& planning_;
  double settle_time_;
  std::ostream& log_;
  std::ostream& timing_;
  int last_status_ = kMpcStatusNone;
};

// summary.json (docs/log-format.md): one JSON object, indented by 2, every string escaped,
// non-finite numbers as null. A metric that does not apply to the run (applicableMetrics in
// episode.h) is left out, never written as 0.
std::string summaryJson(const RunOptions& options, const RunSummary& summary);

}  // namespace aimpc::sim
