// Writes what an episode produces (docs/log-format.md): log.csv (one row every log_period:
// time, true state, the controller's reference, applied and measured torques, grasp point and
// its reference, tilt, MPC status, environment terms, force estimate, grasp force, door angles,
// the controller's state estimate, the controller's mode), timing.csv (one row per synchronous MPC
// update with its wall time; kept out of log.csv so that a synchronous log is byte-identical for a
// seed) and the summary JSON. Streams are flushed at the end; nothing is written before the header.
#pragma once

#include <ostream>
#include <string>

#include "aimpc/control/whole_body_controller.h"
#include "aimpc/sim/episode.h"
#include "aimpc/sim/world.h"

namespace aimpc::sim {

class Recorder {
 public:
  Recorder(const model::RobotModel& planning, bool realtime, std::ostream& log,
           std::ostream& timing);
  void writeHeaders();
  // One log row at time t [s]: the truth x, the world, the controller's last tick.
  void logRow(double t, const Eigen::VectorXd& x_true, const Eigen::Vector3d& ee_true,
              double tilt_deg, double door_true_deg, const Eigen::Vector3d& grasp_force,
              const World& world, const control::WholeBodyController& controller);
  void timingRow(const control::MpcUpdateInfo& update);
  void flush();

 private:
  const model::RobotModel& planning_;
  bool realtime_;
  std::ostream& log_;
  std::ostream& timing_;
  const char* last_status_ = "none";
};

// summary.json (docs/log-format.md): one JSON object, indented by 2, every string escaped,
// non-finite numbers as null.
std::string summaryJson(const RunOptions& options, const RunSummary& summary);

}  // namespace aimpc::sim
