// Real-time mode (sim/episode.h): the MPC in its own thread against the wall clock, with an
// interaction controller whose environment terms travel with each observation to the MPC
// thread. The push with MIAC tracks about as in sync mode (1.1 mm RMSE there, PD 8.3 mm); had
// the terms not reached the MPC, it would track like the robot alone. Runs alone (RUN_SERIAL):
// its wall-clock pacing should not share the cores with other tests. timing.csv has a row for
// every update of the MPC thread, in order, and the log's mpc_status is the latest one's.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <sstream>

#include "aimpc/config/controller_settings.h"
#include "aimpc/config/mpc_settings.h"
#include "aimpc/config/scenario.h"
#include "aimpc/sim/episode.h"
#include "aimpc/sim/recorder.h"

namespace aimpc::sim {
namespace {

TEST(RealTime, MiacPushTracksWithTheEnvironmentTermsInTheMpcThread) {
  RunOptions o;
  o.scenario = config::readScenario(config::loadYamlFile(config::scenarioPath("push")).root());
  o.mpc =
      config::readMpcSettings(config::loadYamlFile(config::configDirectory() + "/mpc.yaml").root());
  o.profile = simProfile("sim");
  o.realtime = true;
  o.controller = config::loadController("miac", 0.001);
  std::ostringstream log, timing;
  const RunSummary r = runEpisode(o, log, timing);
  std::cout << summaryJson(o, r);
  ASSERT_TRUE(r.succeeded()) << r.fault;
  EXPECT_LT(r.max_tilt_deg, 10.0);
  EXPECT_GT(r.mpc_updates, 1000);
  EXPECT_GT(r.ee_rmse, 0.0);
  EXPECT_LT(r.ee_rmse, 0.003);
  EXPECT_GT(r.environment.damping, 5.0);  // identified along the rail (truth: 10 N s/m + 3 N)
  // timing.csv: one row per update of the MPC thread, observation times increasing
  std::istringstream tin(timing.str());
  std::string theader, tline;
  std::getline(tin, theader);
  EXPECT_EQ(theader, "time_s,solve_ms,status,iterations,cost");
  long timing_rows = 0, succeeded_rows = 0;
  double last_time = -1.0;
  while (std::getline(tin, tline)) {
    std::istringstream fields(tline);
    double time = 0.0, ms = 0.0;
    int status = -9, iterations = 0;
    char comma = 0;
    fields >> time >> comma >> ms >> comma >> status >> comma >> iterations;
    EXPECT_GT(time, last_time) << tline;
    last_time = time;
    if (status == 0 || status == 1 || status == 2) {
      ++succeeded_rows;
      // iterations_per_update; solve_ms, a wall time, is not asserted
      EXPECT_EQ(iterations, 1) << tline;
    }
    ++timing_rows;
  }
  // the last few updates may finish after the run's final drain
  EXPECT_LE(timing_rows, r.mpc_updates);
  EXPECT_GE(timing_rows, r.mpc_updates - 5);
  EXPECT_EQ(r.mpc_records_dropped, 0);
  EXPECT_GE(succeeded_rows, timing_rows - r.mpc_failures);
  // the log's mpc_status: a solver status (after the first update) in every row
  std::istringstream in(log.str());
  std::string header, line;
  std::getline(in, header);
  const std::string before = header.substr(0, header.find(",mpc_status,"));
  const long column = std::count(before.begin(), before.end(), ',') + 1;
  long rows = 0, with_status = 0;
  while (std::getline(in, line)) {
    std::size_t at = 0;
    for (long c = 0; c < column; ++c)
      at = line.find(',', at) + 1;
    const int status = std::stoi(line.substr(at, line.find(',', at) - at));
    EXPECT_TRUE(status >= kMpcStatusNone && status <= 4) << line;
    if (status >= 0) ++with_status;
    ++rows;
  }
  EXPECT_GT(rows, 100);
  EXPECT_GE(with_status, rows - 2);  // the first rows may come before the first record
}

}  // namespace
}  // namespace aimpc::sim
