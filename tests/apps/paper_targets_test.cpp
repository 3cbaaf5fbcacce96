// The bench paper targets (apps/src/paper_targets.h) on hand-made cells: each target's pass and
// fail sides, the worst seed deciding, and no target met by a ratio to a value at its floor.
#include "paper_targets.h"

#include <gtest/gtest.h>

#include <string>

namespace aimpc::apps {
namespace {

RunMetrics door(double rmse, double final_error, double max_angle = 70.0) {
  RunMetrics r;
  r.succeeded = true;
  r.door_rmse_deg = rmse;
  r.door_final_deg = final_error;
  r.door_max_angle_deg = max_angle;
  return r;
}
RunMetrics lift(double rmse, double final_error) {
  RunMetrics r;
  r.succeeded = true;
  r.lift_rmse_m = rmse;
  r.lift_final_m = final_error;
  return r;
}

const Target& named(const std::vector<Target>& t, const std::string& name) {
  for (const Target& x : t)
    if (x.name == name) return x;
  static const Target none{"(missing) " + name, false, ""};
  ADD_FAILURE() << "no target " << name;
  return none;
}

// A bench that meets every target: our adaptive controllers well within the goals, the paper-like
// PD lagging, hardware close to sim.
Cells passing() {
  Cells c;
  for (const char* p : {"sim", "hardware"}) {
    for (const char* ctl : {"miac", "mrac"}) {
      c[cellKey("ours", "door_light", ctl, p)] = {door(0.3, 0.2), door(0.35, -0.1)};
      c[cellKey("ours", "door_heavy", ctl, p)] = {door(0.5, 0.3)};
      c[cellKey("ours", "lift", ctl, p)] = {lift(0.004, 0.002)};
      c[cellKey("paper_like", "door_light", ctl, p)] = {door(0.5, 0.2)};
      c[cellKey("paper_like", "door_heavy", ctl, p)] = {door(0.9, 0.4)};
      c[cellKey("paper_like", "lift", ctl, p)] = {lift(0.005, 0.003)};
    }
    c[cellKey("ours", "door_light", "pd", p)] = {door(0.9, 0.6)};
    c[cellKey("ours", "door_heavy", "pd", p)] = {door(1.6, 1.5)};
    c[cellKey("ours", "lift", "pd", p)] = {lift(0.02, 0.02)};
    c[cellKey("paper_like", "door_light", "pd", p)] = {door(1.4, 1.3)};
    c[cellKey("paper_like", "door_heavy", "pd", p)] = {door(2.4, 5.2, 64.8)};
    c[cellKey("paper_like", "lift", "pd", p)] = {lift(0.02, 0.026)};
  }
  return c;
}

const std::vector<std::string> kProfiles{"sim", "hardware"};
const std::vector<std::string> kScenarios{"door_light", "door_heavy", "lift"};

TEST(PaperTargets, AllMetOnAPassingBench) {
  const auto t = paperTargets(passing(), kProfiles, kScenarios);
  EXPECT_GT(t.size(), 20u);
  for (const Target& x : t)
    EXPECT_TRUE(x.pass) << x.name << ": " << x.detail;
}

TEST(PaperTargets, TheWorstSeedDecidesOurGoals) {
  Cells c = passing();
  c[cellKey("ours", "door_light", "mrac", "hardware")].push_back(door(1.6, 0.1));  // one bad seed
  const auto t = paperTargets(c, kProfiles, kScenarios);
  const Target& rmse = named(t, "door_light hardware: MIAC and MRAC RMSE < 1.5 deg");
  EXPECT_FALSE(rmse.pass);
  EXPECT_EQ(rmse.detail, "worst 1.60 deg");
  EXPECT_TRUE(named(t, "door_light sim: MIAC and MRAC RMSE < 1.5 deg").pass);
  // 1.6 > 1.5 x 0.35 (median of sim's {0.3, 0.35}) + 0.1
  EXPECT_FALSE(named(t, "door_light mrac: hardware RMSE <= 1.5x sim + 0.1 deg").pass);
}

TEST(PaperTargets, PdLagNeedsTheRatioAndAnAbsoluteLag) {
  Cells c = passing();
  // both at their floor: 2x holds, but PD shows no lag
  c[cellKey("paper_like", "door_light", "pd", "sim")] = {door(0.4, 0.1)};
  for (const char* ctl : {"miac", "mrac"})
    c[cellKey("paper_like", "door_light", ctl, "sim")] = {door(0.05, 0.0)};
  // PD reaches 68 deg: short of 70 by only 2
  c[cellKey("paper_like", "door_heavy", "pd", "sim")] = {door(2.4, 2.0, 68.0)};
  // the lift: PD's 0.9 cm is 3x MRAC's 0.0 mm, but it is not a sag of 1 cm
  c[cellKey("paper_like", "lift", "pd", "sim")] = {lift(0.01, 0.009)};
  c[cellKey("paper_like", "lift", "mrac", "sim")] = {lift(0.001, 0.0)};
  const auto t = paperTargets(c, kProfiles, kScenarios);
  EXPECT_FALSE(
      named(t, "door_light sim paper-like: PD RMSE >= 2x MIAC's and MRAC's, and >= 1 deg").pass);
  EXPECT_FALSE(named(t, "door_heavy sim paper-like: PD short of 70 deg by >= 3 deg").pass);
  EXPECT_FALSE(named(t, "lift sim paper-like: PD sags >= 1 cm, MIAC and MRAC < 1 cm").pass);
  EXPECT_TRUE(named(t, "door_heavy hardware paper-like: PD short of 70 deg by >= 3 deg").pass);
}

TEST(PaperTargets, AFallFailsItsTargetsAndIsNamed) {
  Cells c = passing();
  RunMetrics fell = door(0.2, 0.1);
  fell.succeeded = false;
  fell.failure = "FELL";
  c[cellKey("ours", "door_heavy", "miac", "sim")] = {fell};
  const auto t = paperTargets(c, kProfiles, kScenarios);
  const Target& all = named(t, "ours: no run falls or touches the frame");
  EXPECT_FALSE(all.pass);
  EXPECT_EQ(all.detail, "ours/door_heavy_miac_sim FELL");
  EXPECT_TRUE(named(t, "paper-like: no run falls or touches the frame").pass);
  EXPECT_FALSE(named(t, "door_heavy sim: MIAC and MRAC RMSE < 2.5 deg").pass);  // small, but fell
}

// A PD run that failed at its start (a missed grasp: the door never moved) does not pass "PD
// short of 70 deg" with its 0 deg.
TEST(PaperTargets, AFailedRunDoesNotPassALagTargetWithItsZero) {
  Cells c = passing();
  RunMetrics missed = door(0.0, 0.0, 0.0);
  missed.succeeded = false;
  missed.failure = "FAULT";
  c[cellKey("paper_like", "door_heavy", "pd", "sim")] = {missed};
  const auto t = paperTargets(c, kProfiles, kScenarios);
  const Target& lag = named(t, "door_heavy sim paper-like: PD short of 70 deg by >= 3 deg");
  EXPECT_FALSE(lag.pass);
  EXPECT_NE(lag.detail.find("a PD run failed"), std::string::npos) << lag.detail;
}

TEST(PaperTargets, MissingCellsListNoTarget) {
  Cells c;
  c[cellKey("ours", "lift", "mrac", "sim")] = {lift(0.004, 0.001)};
  const auto t = paperTargets(c, {"sim"}, {"lift"});
  ASSERT_EQ(t.size(), 1u);  // only "ours: no run falls"
  EXPECT_TRUE(t[0].pass);
}

}  // namespace
}  // namespace aimpc::apps
