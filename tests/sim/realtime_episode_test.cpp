// Real-time mode (sim/episode.h): the MPC in its own thread against the wall clock, with an
// interaction controller whose environment terms travel with each observation to the MPC
// thread. The push with MIAC tracks about as in sync mode (1.1 mm RMSE there, PD 8.3 mm); had
// the terms not reached the MPC, it would track like the robot alone. Runs alone (RUN_SERIAL):
// its wall-clock pacing should not share the cores with other tests. Its log's mpc_status is
// kMpcStatusAsync in every row.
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
  // the log's mpc_status is the real-time code in every row; timing.csv holds only its header
  std::istringstream in(log.str());
  std::string header, line;
  std::getline(in, header);
  const std::string before = header.substr(0, header.find(",mpc_status,"));
  const long column = std::count(before.begin(), before.end(), ',') + 1;
  long rows = 0;
  while (std::getline(in, line)) {
    std::size_t at = 0;
    for (long c = 0; c < column; ++c)
      at = line.find(',', at) + 1;
    EXPECT_EQ(line.substr(at, line.find(',', at) - at), std::to_string(kMpcStatusAsync));
    ++rows;
  }
  EXPECT_GT(rows, 100);
  EXPECT_EQ(timing.str(), "time_s,solve_ms,status,iterations,cost\n");
}

}  // namespace
}  // namespace aimpc::sim
