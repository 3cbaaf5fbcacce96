#include "bench_faults.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <tuple>

#include "job_pool.h"
#include "output.h"
#include "run_command.h"
#include "stop_signal.h"

namespace aimpc::apps {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

enum class Expect { kComplete, kAbort, kSurvive };

struct Case {
  std::string name, group, scenario, controller;
  std::vector<std::string> sets;
  double duration = -1.0;  // [s] task time (-1: the scenario's)
  Expect expect = Expect::kComplete;
  // run
  RunCommandOptions command;
  sim::RunOptions run;
  std::string effective, error, outcome;
  sim::RunSummary summary;
  int code = -1;
  double wall = 0.0;
};

const char* expectText(Expect e) {
  return e == Expect::kComplete ? "completed" : e == Expect::kAbort ? "aborted" : "no fall";
}

std::string outcomeOf(const Case& c) {
  if (c.code == 2) return "error";
  if (c.summary.fell) return "fell";
  if (c.summary.succeeded()) return "completed";
  if (c.summary.safety_aborted && c.summary.fault.empty()) return "aborted";
  return "failed";
}

bool expectationMet(const Case& c) {
  switch (c.expect) {
    case Expect::kComplete:
      return c.outcome == "completed";
    case Expect::kAbort:
      return c.outcome == "aborted";
    case Expect::kSurvive:
      return c.outcome == "completed" || c.outcome == "aborted";
  }
  return false;
}

std::string faultList(const std::string& items) {
  return "faults=[" + items + "]";
}

// A 100 ms sensor fault at task time `start`.
std::string sensorFault(const std::string& kind, const std::string& channel, double start) {
  std::string f =
      fmt::format("{{kind: {}, channel: {}, start: {}, duration: 0.1", kind, channel, start);
  // magnitudes in the channel's unit: an encoder or IMU spike/bias of 0.05 rad (3 deg), a wheel
  // encoder's of 0.5 rad (0.5 cm of ball travel), a torque sensor's of 5 N m; noise a fifth
  static const std::map<std::string, double> size{
      {"arm_encoders", 0.05}, {"wheel_encoders", 0.5}, {"imu", 0.05}, {"torque_sensors", 5.0}};
  if (kind == "spike" || kind == "bias") f += fmt::format(", magnitude: {}", size.at(channel));
  if (kind == "noise") f += fmt::format(", magnitude: {}", 0.2 * size.at(channel));
  return f + "}";
}

std::string push(const std::string& target, double fx, double fy, double fz, double start,
                 double duration) {
  return fmt::format("{{kind: push, target: {}, force: [{}, {}, {}], start: {}, duration: {}}}",
                     target, fx, fy, fz, start, duration);
}

std::vector<Case> catalogue() {
  std::vector<Case> cs;
  const auto add = [&](std::string name, std::string group, std::string scenario,
                       std::string controller, std::vector<std::string> sets, double duration,
                       Expect e) {
    Case c;
    c.name = std::move(name);
    c.group = std::move(group);
    c.scenario = std::move(scenario);
    c.controller = std::move(controller);
    c.sets = std::move(sets);
    c.duration = duration;
    c.expect = e;
    cs.push_back(std::move(c));
  };
  const std::vector<std::string> kinds{"dropout_hold", "dropout", "nan",  "inf",
                                       "spike",        "frozen",  "bias", "noise"};
  // sensor: every channel and kind, standing
  for (const char* ch : {"arm_encoders", "wheel_encoders", "imu", "torque_sensors"})
    for (const std::string& k : kinds)
      add(fmt::format("balance_{}_{}", ch, k), "sensor", "balance", "none",
          {faultList(sensorFault(k, ch, 1.0))}, 3.0, Expect::kComplete);
  // sensor: while driving, opening the light door, lifting
  add("drive_wheel_encoders_spike", "sensor", "drive", "none",
      {faultList(sensorFault("spike", "wheel_encoders", 2.0))}, -1, Expect::kComplete);
  add("drive_imu_bias", "sensor", "drive", "none", {faultList(sensorFault("bias", "imu", 2.0))}, -1,
      Expect::kComplete);
  for (const auto& [k, ch] :
       std::vector<std::pair<std::string, std::string>>{{"dropout", "imu"},
                                                        {"nan", "arm_encoders"},
                                                        {"frozen", "wheel_encoders"},
                                                        {"spike", "torque_sensors"},
                                                        {"noise", "imu"},
                                                        {"dropout_hold", "arm_encoders"}})
    add(fmt::format("door_light_{}_{}", ch, k), "sensor", "door_light", "mrac",
        {faultList(sensorFault(k, ch, 2.0))}, -1, Expect::kComplete);
  add("lift_torque_sensors_bias", "sensor", "lift", "mrac",
      {faultList(sensorFault("bias", "torque_sensors", 2.5))}, -1, Expect::kComplete);
  add("lift_imu_dropout", "sensor", "lift", "mrac", {faultList(sensorFault("dropout", "imu", 2.5))},
      -1, Expect::kComplete);
  // push: the base standing (0.1 s, growing) and during the door; the gripper
  for (const double f : {40.0, 80.0, 120.0})
    add(fmt::format("balance_push_x_{:.0f}ns", 0.1 * f), "push", "balance", "none",
        {faultList(push("base", f, 0, 0, 1.0, 0.1))}, 3.0, Expect::kComplete);
  add("balance_push_minus_y_8ns", "push", "balance", "none",
      {faultList(push("base", 0, -80, 0, 1.0, 0.1))}, 3.0, Expect::kComplete);
  // up to 90 % of the largest push recovered from (`--push-limit`, docs/results.md): no fall,
  // the supervisor may abort
  for (const auto& [name, fx, fy] :
       std::vector<std::tuple<std::string, double, double>>{{"x_27ns", 270, 0},
                                                            {"minus_x_31ns", -310, 0},
                                                            {"y_28ns", 0, 280},
                                                            {"minus_y_28ns", 0, -280}})
    add("balance_push_" + name, "push", "balance", "none",
        {faultList(push("base", fx, fy, 0, 1.0, 0.1))}, 3.0, Expect::kSurvive);
  for (const auto& [name, fx, fy] : std::vector<std::tuple<std::string, double, double>>{
           {"x_15ns", 150, 0}, {"y_35ns", 0, 350}, {"minus_y_6ns", 0, -65}})
    add("door_light_push_base_" + name, "push", "door_light", "mrac",
        {faultList(push("base", fx, fy, 0, 2.0, 0.1))}, -1, Expect::kSurvive);
  add("door_light_push_base_y_4ns", "push", "door_light", "mrac",
      {faultList(push("base", 0, 40, 0, 2.0, 0.1))}, -1, Expect::kComplete);
  add("door_light_push_gripper_down", "push", "door_light", "mrac",
      {faultList(push("gripper", 0, 0, -30, 2.0, 0.3))}, -1, Expect::kComplete);
  // the lift works near the shoulder's torque limit: pushing its gripper down saturates it
  add("lift_push_gripper_down", "push", "lift", "mrac",
      {faultList(push("gripper", 0, 0, -10, 2.5, 0.3))}, -1, Expect::kSurvive);
  // actuator
  add("door_light_weak_elbow", "actuator", "door_light", "mrac",
      {faultList("{kind: weak_motor, input: elbow_motor, scale: 0.5, start: 2.0, duration: 1.0}")},
      -1, Expect::kSurvive);
  add("lift_dead_shoulder_pitch_100ms", "actuator", "lift", "mrac",
      {faultList("{kind: dead_motor, input: shoulder_pitch_motor, start: 2.5, duration: 0.1}")}, -1,
      Expect::kSurvive);
  add("balance_wheels_saturated", "actuator", "balance", "none",
      {faultList("{kind: saturation, input: all, limit: 2.0, start: 1.0, duration: 0.5}")}, 3.0,
      Expect::kSurvive);
  add("balance_dead_wheel_50ms", "actuator", "balance", "none",
      {faultList("{kind: dead_motor, input: wheel_0, start: 1.0, duration: 0.05}")}, 3.0,
      Expect::kSurvive);
  // mpc
  add("door_light_mpc_stall_50ms", "mpc", "door_light", "mrac",
      {faultList("{kind: mpc_stall, start: 2.0, duration: 0.05}")}, -1, Expect::kComplete);
  add("door_light_mpc_stall_300ms", "mpc", "door_light", "mrac",
      {faultList("{kind: mpc_stall, start: 2.0, duration: 0.3}")}, -1, Expect::kAbort);
  add("door_heavy_mpc_failure_200ms", "mpc", "door_heavy", "mrac",
      {faultList("{kind: mpc_failure, start: 2.0, duration: 0.2}")}, -1, Expect::kAbort);
  add("balance_mpc_stall_1s", "mpc", "balance", "none",
      {faultList("{kind: mpc_stall, start: 1.0, duration: 1.0}")}, 3.0, Expect::kAbort);
  // capacity: beyond the robot
  add("lift_6kg", "capacity", "lift", "mrac", {"interaction.payload_mass=6.0"}, -1, Expect::kAbort);
  add("door_light_to_120deg", "capacity", "door_light", "mrac", {"door.target_deg=120"}, 12.0,
      Expect::kAbort);
  add("door_heavy_friction_40nm", "capacity", "door_heavy", "mrac",
      {"door.scene.hinge_frictionloss=40"}, -1, Expect::kAbort);
  add("door_light_stuck", "capacity", "door_light", "mrac", {"door.scene.hinge_frictionloss=500"},
      -1, Expect::kAbort);
  return cs;
}

// Whether `name` contains one of the comma-separated parts of `filter` ("" = every name).
bool matches(const std::string& name, const std::string& filter) {
  if (filter.empty()) return true;
  std::size_t a = 0;
  while (a <= filter.size()) {
    const std::size_t b = std::min(filter.find(',', a), filter.size());
    const std::string part = filter.substr(a, b - a);
    if (!part.empty() && name.find(part) != std::string::npos) return true;
    a = b + 1;
  }
  return false;
}

nlohmann::json caseJson(const Case& c) {
  const sim::RunSummary& s = c.summary;
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : s.safety_events)
    events.push_back({{"time_s", e.time},
                      {"trigger", e.trigger},
                      {"action", e.action},
                      {"value", e.value},
                      {"limit", e.limit}});
  nlohmann::json j = {{"name", c.name},
                      {"group", c.group},
                      {"scenario", c.scenario},
                      {"controller", c.controller},
                      {"sets", c.sets},
                      {"expected", expectText(c.expect)},
                      {"outcome", c.outcome},
                      {"expectation_met", expectationMet(c)},
                      {"fault", s.fault},
                      {"error", c.error},
                      {"max_tilt_deg", s.max_tilt_deg},
                      {"final_mode", s.final_mode},
                      {"safety",
                       {{"aborted", s.safety_aborted},
                        {"reason", s.safety_reason},
                        {"events", events},
                        {"events_seen", s.safety_events_seen}}},
                      {"wall_s", c.wall}};
  // the metrics that apply to the case, as in its own summary.json
  const sim::ApplicableMetrics a = sim::applicableMetrics(c.run, s);
  if (a.grasp_force) j["grasp_force_max_n"] = s.grasp_force_max;
  if (a.door) {
    j["door_rmse_true_deg"] = s.door_rmse_true_deg;
    j["door_final_error_true_deg"] = s.door_final_error_true_deg;
  }
  if (a.lift) j["lift_final_error_m"] = s.lift_final_error;
  return j;
}

bool writeText(const fs::path& file, const std::string& text) {
  try {
    writeTextFile(file, text);
    return true;
  } catch (const std::exception& e) {
    fmt::print(stderr, "aimpc bench faults: {}\n", e.what());
    return false;
  }
}

// Runs the cases (command filled) into base/<case> in parallel with progress lines; prepares
// each first (a bad case is an error of its own). After a stop signal no case starts.
void runCases(std::vector<Case>& cases, int jobs, const std::string& what, const fs::path& base) {
  fmt::print("aimpc bench faults: {} {}, {} at a time\n", cases.size(), what,
             workerCount(jobs, cases.size()));
  std::fflush(stdout);
  std::size_t done = 0;
  const auto start = Clock::now();
  runParallel(
      cases.size(), jobs,
      [&](std::size_t i) {
        Case& c = cases[i];
        const auto t0 = Clock::now();
        try {
          prepareRun(c.command, c.run, c.effective);
          c.run.stop_requested = &stopRequested();
          c.code =
              runToFolder(c.run, c.effective, (base / c.command.out).string(), c.summary, c.error);
        } catch (const std::exception& e) {
          c.code = 2;
          c.error = e.what();
        }
        c.wall = std::chrono::duration<double>(Clock::now() - t0).count();
        c.outcome = c.summary.interrupted ? "stopped" : outcomeOf(c);
      },
      [&](std::size_t i) {
        const Case& c = cases[i];
        ++done;
        const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
        fmt::print("[{:3}/{}] {}: {} (max tilt {:.1f} deg), {:.1f} s; about {:.0f} s left{}\n",
                   done, cases.size(), c.name, c.outcome, c.summary.max_tilt_deg, c.wall,
                   elapsed / done * (cases.size() - done),
                   c.code == 2 ? " - " + c.error
                               : (c.summary.safety_aborted
                                      ? " - " + c.summary.safety_reason
                                      : (c.summary.fault.empty() ? "" : " - " + c.summary.fault)));
        std::fflush(stdout);
      },
      &stopRequested());
}

RunCommandOptions command(const BenchFaultsOptions& o, const std::string& scenario,
                          const std::string& controller, const std::vector<std::string>& sets,
                          double duration, const fs::path& out) {
  RunCommandOptions r;
  r.scenario = scenario;
  r.controller = controller;
  r.profile = o.profile;
  r.seed = o.seed;
  r.sets = sets;
  r.duration = duration;
  r.out = out.string();  // relative to the bench's folder
  return r;
}

int catalogueBench(const BenchFaultsOptions& o, const fs::path& base) {
  std::vector<Case> cases;
  for (Case& c : catalogue())
    if (matches(c.name, o.filter)) cases.push_back(c);
  if (cases.empty()) {
    fmt::print(stderr, "aimpc bench faults: no case matches '{}'\n", o.filter);
    return 2;
  }
  for (Case& c : cases)
    c.command = command(o, c.scenario, c.controller, c.sets, c.duration, c.name);
  runCases(cases, o.jobs, "cases", base);

  int falls = 0, sensor_missed = 0, capacity_missed = 0, expectations_missed = 0, errors = 0;
  double capacity_force = 0.0;
  for (const Case& c : cases) {
    falls += c.outcome == "fell";
    errors += c.code == 2;
    expectations_missed += !expectationMet(c);
    if (c.group == "sensor") sensor_missed += c.outcome != "completed";
    if (c.group == "capacity") {
      capacity_missed += c.outcome != "aborted";
      capacity_force = std::max(capacity_force, c.summary.grasp_force_max);
    }
  }
  const bool any_capacity =
      std::any_of(cases.begin(), cases.end(), [](const Case& c) { return c.group == "capacity"; });
  nlohmann::json targets = nlohmann::json::array();
  const auto target = [&](const std::string& name, bool met, const std::string& detail) {
    targets.push_back({{"name", name}, {"met", met}, {"detail", detail}});
  };
  target("no fall in the catalogue", falls == 0, fmt::format("{} falls", falls));
  target("every sensor fault of 100 ms survived with the task completed", sensor_missed == 0,
         fmt::format("{} sensor cases not completed", sensor_missed));
  if (any_capacity)
    target(
        fmt::format("beyond-capacity tasks aborted, grasp force <= {:.0f} N", o.grasp_force_limit),
        capacity_missed == 0 && capacity_force <= o.grasp_force_limit,
        fmt::format("{} not aborted, largest grasp force {:.1f} N", capacity_missed,
                    capacity_force));
  target("every case as expected", expectations_missed == 0,
         fmt::format("{} cases not as expected", expectations_missed));
  bool all_met = errors == 0;
  for (const auto& t : targets)
    all_met = all_met && t["met"].get<bool>();

  std::string table = fmt::format(
      "# aimpc bench faults\n\nProfile `{}`, seed {}. Outcome: completed (the task succeeded), "
      "aborted (the safety supervisor ended the task and the robot stayed up), fell, failed "
      "(another fault).\n\n| case | group | expected | outcome | max tilt [deg] | grasp force "
      "max [N] | safety reason / fault |\n|---|---|---|---|---|---|---|\n",
      o.profile, o.seed);
  for (const Case& c : cases)
    table += fmt::format(
        "| {} | {} | {} | {}{} | {:.1f} | {:.1f} | {} |\n", c.name, c.group, expectText(c.expect),
        c.outcome, expectationMet(c) ? "" : " (!)", c.summary.max_tilt_deg,
        c.summary.grasp_force_max,
        c.code == 2 ? c.error
                    : (c.summary.safety_aborted ? c.summary.safety_reason : c.summary.fault));
  table += "\n## Targets\n\n| target | met | |\n|---|---|---|\n";
  for (const auto& t : targets)
    table += fmt::format("| {} | {} | {} |\n", t["name"].get<std::string>(),
                         t["met"].get<bool>() ? "yes" : "**no**", t["detail"].get<std::string>());

  nlohmann::json runs = nlohmann::json::array();
  for (const Case& c : cases)
    runs.push_back(caseJson(c));
  const nlohmann::json summary{{"profile", o.profile}, {"seed", o.seed},
                               {"cases", runs},        {"falls", falls},
                               {"targets", targets},   {"all_targets_met", all_met}};
  const bool written = writeText(base / "table.md", table) &&
                       writeText(base / "summary.json", summary.dump(2) + "\n");
  fmt::print("{}", table);
  if (!written) return 2;
  return all_met ? 0 : 1;
}

// ---- push limit ----

struct Series {
  std::string situation, direction;
  std::string scenario, controller;
  std::vector<std::string> base_sets;  // e.g. a forced fallback
  double start = 1.0, duration = 3.0;  // push start [s] task time, run's task duration
  Eigen::Vector2d dir = Eigen::Vector2d::UnitX();
  double lo = 0.0, hi = 80.0;  // [N s] recovered / not recovered (hi: an upper bound)
};

int pushLimitBench(const BenchFaultsOptions& o, const fs::path& base) {
  std::vector<Series> series;
  const std::vector<std::pair<std::string, Eigen::Vector2d>> dirs{
      {"+x", {1, 0}}, {"-x", {-1, 0}}, {"+y", {0, 1}}, {"-y", {0, -1}}};
  for (const auto& [name, d] : dirs) {
    series.push_back({"standing, MPC", name, "balance", "none", {}, 1.0, 3.0, d});
    series.push_back({"light door at 2 s, MPC + MRAC", name, "door_light", "mrac", {}, 2.0, -1, d});
    // the fallback alone: every MPC update fails from the start (the supervisor hands over at
    // 0.1 s of task time)
    series.push_back({"standing, fallback LQR alone",
                      name,
                      "balance",
                      "none",
                      {"faults=[{kind: mpc_failure, start: 0.0, duration: 100.0}]"},
                      1.0,
                      3.0,
                      d});
  }
  const int iterations = 7;  // 80 N s / 2^7: 0.6 N s resolution
  for (int it = 0; it < iterations; ++it) {
    std::vector<Case> trial(series.size());
    for (std::size_t i = 0; i < series.size(); ++i) {
      const Series& s = series[i];
      const double impulse = 0.5 * (s.lo + s.hi);
      const double f = impulse / 0.1;
      std::string item = push("base", f * s.dir.x(), f * s.dir.y(), 0.0, s.start, 0.1);
      std::vector<std::string> sets = s.base_sets;
      if (!sets.empty())  // merge into the forced failure's list
        sets[0] = sets[0].substr(0, sets[0].size() - 1) + ", " + item + "]";
      else
        sets.push_back(faultList(item));
      trial[i].name = fmt::format("{} {} {:.2f} N s", s.situation, s.direction, impulse);
      trial[i].command = command(o, s.scenario, s.controller, sets, s.duration,
                                 fs::path("push_limit") / fmt::format("series{}_iter{}", i, it));
    }
    runCases(trial, o.jobs,
             fmt::format("push trials (bisection step {} of {})", it + 1, iterations), base);
    if (stopRequested()) return stopExitCode();
    for (std::size_t i = 0; i < series.size(); ++i) {
      const double impulse = 0.5 * (series[i].lo + series[i].hi);
      const sim::RunSummary& r = trial[i].summary;
      if (r.fell || r.frame_contact || trial[i].code == 2)
        series[i].hi = impulse;
      else
        series[i].lo = impulse;  // recovered: completed, or aborted safely
    }
  }
  nlohmann::json out = nlohmann::json::array();
  std::string table =
      "# Push limit\n\nThe largest 0.1 s push on the base's centre of mass the robot recovers "
      "from (no fall, no frame contact; an abort counts as recovered), by bisection over [0, 80] "
      "N s; the next trial did not recover (80: the search's bound).\n\n| situation | "
      "direction | recovered [N s] | not recovered at [N s] |\n|---|---|---|---|\n";
  for (const Series& s : series) {
    out.push_back({{"situation", s.situation},
                   {"direction", s.direction},
                   {"recovered_ns", s.lo},
                   {"not_recovered_ns", s.hi}});
    table += fmt::format("| {} | {} | {:.1f} | {:.1f} |\n", s.situation, s.direction, s.lo, s.hi);
  }
  const bool written = writeText(base / "push_limit.md", table) &&
                       writeText(base / "push_limit.json", out.dump(2) + "\n");
  fmt::print("{}", table);
  return written ? 0 : 2;
}

}  // namespace

int benchFaults(const BenchFaultsOptions& o) {
  installStopHandlers();
  std::optional<OutputFolder> folder;
  try {
    folder.emplace(o.out, o.overwrite);
  } catch (const std::exception& e) {
    fmt::print(stderr, "aimpc bench faults: {}\n", e.what());
    return 2;
  }
  fmt::print("aimpc bench faults: into {}\n", folder->path().string());
  int code =
      o.push_limit ? pushLimitBench(o, folder->staging()) : catalogueBench(o, folder->staging());
  try {
    folder->commit();
  } catch (const std::exception& e) {
    fmt::print(stderr, "aimpc bench faults: {}\n", e.what());
    return 1;
  }
  if (stopRequested()) {
    fmt::print(stderr, "aimpc bench faults: stopped by a signal; what ran is in {}\n",
               folder->path().string());
    return stopExitCode();
  }
  return code;
}

}  // namespace aimpc::apps
