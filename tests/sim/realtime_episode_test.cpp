// Real-time mode (sim/episode.h): the MPC in its own thread against the wall clock, with an
// interaction controller whose environment terms travel with each observation to the MPC
// thread. The push with MIAC tracks about as in sync mode (1.1 mm RMSE there, PD 8.3 mm); had
// the terms not reached the MPC, it would track like the robot alone. Runs alone (RUN_SERIAL):
// its wall-clock pacing should not share the cores with other tests.
#include <gtest/gtest.h>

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
}

}  // namespace
}  // namespace aimpc::sim
