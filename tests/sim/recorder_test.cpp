// The recorder's output (docs/log-format.md): log.csv headers carry units, a slide dof in m and
// m/s, a hinge in rad and rad/s, an input on a slide in N, any other in N m; task_time_s is
// time_s minus the settle time; mpc_status and timing.csv's status are the solver status as an
// integer (-1 before the first update, -2 in real-time mode); summary.json leaves out the
// metrics that do not apply (a lift has no door keys, a door no lift or drift keys).
#include "aimpc/sim/recorder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "random_robot.h"
#include "shipped_scenario.h"

namespace aimpc::sim {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
    b = std::min(line.find(',', a), line.size());
    f.push_back(line.substr(a, b - a));
  }
  return f;
}

std::string firstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

// A ballbot base with one extra slide (j5) and one extra hinge (j6), each with a joint input.
model::RobotModel slideAndHinge() {
  model::RobotDescription d = testing::randomRobot(3, 2, true);
  d.dofs[5].type = model::JointType::kPrismatic;
  d.dofs[6].type = model::JointType::kRevolute;
  return model::RobotModel(d);
}

TEST(RecorderHeader, UnitsFollowTheDofTypeAndTheDrivenDof) {
  const model::RobotModel m = slideAndHinge();
  std::ostringstream log, timing;
  Recorder(m, 2.0, log, timing).writeHeaders();
  const std::vector<std::string> h = split(firstLine(log.str()));
  const std::set<std::string> names(h.begin(), h.end());
  EXPECT_EQ(h[0], "time_s");
  EXPECT_EQ(h[1], "task_time_s");
  EXPECT_EQ(h[2], "q_ball_x_m");
  for (const char* name : {"q_ball_y_m",
                           "q_base_yaw_rad",
                           "q_j5_m",
                           "q_j6_rad",
                           "v_ball_x_m_s",
                           "v_base_pitch_rad_s",
                           "v_j5_m_s",
                           "v_j6_rad_s",
                           "ref_q_j5_m",
                           "ref_v_j6_rad_s",
                           "est_q_ball_x_m",
                           "est_v_j5_m_s",
                           "u_wheel_0_nm",
                           "u_u_j5_n",
                           "u_u_j6_nm",
                           "tau_meas_u_j5_n",
                           "tau_meas_wheel_2_nm",
                           "ee_ref_z_m",
                           "tilt_deg",
                           "mpc_status",
                           "f_ee_x_n",
                           "env_mass_kg",
                           "env_damping_ns_per_m",
                           "env_stiffness_n_per_m",
                           "env_static_force_n",
                           "term_feedback_n",
                           "term_adaptive_n",
                           "force_est_z_n",
                           "grasp_force_y_n",
                           "door_ref_deg",
                           "door_est_deg",
                           "door_true_deg",
                           "door_remaining_s",
                           "policy_age_s",
                           "safety"})
    EXPECT_TRUE(names.count(name)) << name << " in " << firstLine(log.str());
  EXPECT_EQ(h.back(), "mode");
  EXPECT_EQ(h.size(), 32u + 6 * m.nv() + 2 * m.nu());
  EXPECT_EQ(timing.str(), "time_s,solve_ms,status,iterations,cost\n");
}

TEST(RecorderTiming, StatusIsTheSolverStatusAsAnInteger) {
  const model::RobotModel m = slideAndHinge();
  std::ostringstream log, timing;
  Recorder r(m, 0.0, log, timing);
  r.writeHeaders();
  control::MpcUpdateInfo u;
  u.time = 0.005;
  u.solve_ms = 2.5;
  u.status = solver::SolverStatus::kIterationLimit;
  u.iterations = 1;
  u.cost = 10.0;
  r.timingRow(u);
  u.status = solver::SolverStatus::kNonFinite;
  r.timingRow(u);
  r.flush();
  EXPECT_EQ(timing.str(),
            "time_s,solve_ms,status,iterations,cost\n0.005,2.5,1,1,10\n0.005,2.5,3,1,10\n");
  EXPECT_EQ(mpcStatusCode(solver::SolverStatus::kConverged), 0);
  EXPECT_EQ(mpcStatusCode(solver::SolverStatus::kRegularizationLimit), 4);
}

// A short balance on the ballbot: every row's task_time_s is time_s - settle_time, and
// mpc_status is a solver status code (-1 only before the first update).
TEST(RecorderLog, TaskTimeIsTimeMinusSettleAndStatusIsNumeric) {
  RunOptions o = testing::shippedScenario("balance", "sim");
  o.scenario.settle_time = 0.5;
  o.scenario.duration = 0.2;
  std::ostringstream log, timing;
  ASSERT_TRUE(runEpisode(o, log, timing).succeeded());
  std::istringstream in(log.str());
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> h = split(line);
  ASSERT_EQ(h[0], "time_s");
  ASSERT_EQ(h[1], "task_time_s");
  EXPECT_EQ(h[2], "q_ball_x_m");
  EXPECT_EQ(h[10], "v_ball_x_m_s");
  EXPECT_EQ(h[12], "v_base_yaw_rad_s");
  const int status = static_cast<int>(std::find(h.begin(), h.end(), "mpc_status") - h.begin());
  ASSERT_LT(status, static_cast<int>(h.size()));
  int rows = 0;
  std::set<std::string> statuses;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line);
    ASSERT_EQ(f.size(), h.size());
    EXPECT_NEAR(std::stod(f[1]), std::stod(f[0]) - 0.5, 1e-8) << line;
    statuses.insert(f[status]);
    ++rows;
  }
  EXPECT_EQ(rows, 70);  // 0.7 s at 10 ms
  for (const std::string& s : statuses)
    EXPECT_TRUE(s == "-1" || s == "0" || s == "1" || s == "2") << s;
  EXPECT_TRUE(statuses.count("1") || statuses.count("0"));
  EXPECT_EQ(split(firstLine(timing.str()))[0], "time_s");
}

// summary.json without running: which keys each task gets.
nlohmann::json summaryOf(const std::string& scenario, const std::string& controller,
                         bool mobile = true) {
  RunOptions o = testing::shippedScenario(scenario, "sim", controller);
  RunSummary r;
  r.mobile_base = mobile;
  return nlohmann::json::parse(summaryJson(o, r));
}

TEST(RecorderSummary, MetricsThatDoNotApplyAreAbsent) {
  const nlohmann::json lift = summaryOf("lift", "mrac");
  EXPECT_FALSE(lift.contains("door"));
  EXPECT_FALSE(lift.contains("final_error_m")) << "the drive's";
  EXPECT_FALSE(lift.contains("overshoot_m"));
  EXPECT_FALSE(lift.contains("grasp_force_n")) << "a lift has no grasp equality";
  EXPECT_FALSE(lift.contains("ee_force_applied_n")) << "no disturbance";
  EXPECT_FALSE(lift.contains("mpc_updates_not_started")) << "real-time only";
  for (const char* k : {"lift", "drift_m", "ee_rmse_m", "max_tilt_deg", "environment",
                        "mpc_restarts", "estimate_ball_error_m"})
    EXPECT_TRUE(lift.contains(k)) << k;
  EXPECT_TRUE(lift["lift"].contains("height_rmse_m"));

  const nlohmann::json door = summaryOf("door_light", "miac");
  for (const char* k : {"lift", "drift_m", "final_error_m", "overshoot_m"})
    EXPECT_FALSE(door.contains(k)) << k;
  for (const char* k : {"door", "grasp_force_n", "ee_rmse_m", "ee_max_error_m", "environment"})
    EXPECT_TRUE(door.contains(k)) << k;
  for (const char* k : {"rmse_estimated_deg", "rmse_true_deg", "final_error_estimated_deg",
                        "final_error_true_deg", "max_angle_deg", "frame_contact"})
    EXPECT_TRUE(door["door"].contains(k)) << k;

  const nlohmann::json balance = summaryOf("balance", "none");
  for (const char* k :
       {"door", "lift", "ee_rmse_m", "grasp_force_n", "environment", "final_error_m"})
    EXPECT_FALSE(balance.contains(k)) << k;
  EXPECT_TRUE(balance.contains("drift_m"));

  const nlohmann::json drive = summaryOf("drive", "none");
  EXPECT_TRUE(drive.contains("final_error_m"));
  EXPECT_TRUE(drive.contains("overshoot_m"));
  EXPECT_FALSE(drive.contains("drift_m"));

  const nlohmann::json arm = summaryOf("arm4_reach", "none", false);
  for (const char* k : {"max_tilt_deg", "settle_max_tilt_deg", "settle_drift_m", "drift_m",
                        "estimate_ball_error_m"})
    EXPECT_FALSE(arm.contains(k)) << k << ": a fixed base";
  EXPECT_TRUE(arm.contains("ee_rmse_m"));
}

}  // namespace
}  // namespace aimpc::sim
