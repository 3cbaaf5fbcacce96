// `aimpc run` end to end: bad input is rejected before anything runs, with exit code 2 and a
// message naming the key path and the file line; a good run writes its four files.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "temp_dir.h"

#ifndef AIMPC_BINARY
#error "AIMPC_BINARY must point at the aimpc executable"
#endif
#ifndef AIMPC_CONFIG_DIR
#error "AIMPC_CONFIG_DIR must point at config/"
#endif

namespace {

namespace fs = std::filesystem;
using aimpc::testing::readFile;
using aimpc::testing::UniqueTempDir;

struct Result {
  int code;
  std::string output;
};

// Runs a shell command line, stderr into stdout.
Result shell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe))
    out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

Result aimpc(const std::string& args) {
  return shell(std::string(AIMPC_BINARY) + " " + args);
}

// The shipped drive scenario with one line replaced (or appended when `from` is empty).
std::string variant(const std::string& from, const std::string& to) {
  std::string s = readFile(fs::path(AIMPC_CONFIG_DIR) / "scenarios" / "drive.yaml");
  if (from.empty()) return s + to;
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

class BadScenario : public ::testing::Test {
 protected:
  Result runWith(const std::string& yaml) {
    const fs::path file = dir_ / "scenario.yaml";
    std::ofstream(file) << yaml;
    return aimpc("run --scenario " + file.string() + " --out " + (dir_ / "out").string());
  }
  void expectRejected(const std::string& yaml, const std::string& message) {
    const Result r = runWith(yaml);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << "output: " << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << "nothing may run or be written";
  }
  UniqueTempDir dir_{::testing::UnitTest::GetInstance()->current_test_info()->name()};
};

TEST_F(BadScenario, UnknownKey) {
  expectRejected(variant("  move_time: 4.0", "  move_time: 4.0\n  movetime: 3.0"),
                 "scenario.yaml:15: drive.movetime: unknown key (did you mean 'move_time'?)");
}

TEST_F(BadScenario, MissingKey) {
  expectRejected(
      variant(
          "  move_time: 4.0             # [s] rest-to-rest quintic from the start to the goal\n",
          ""),
      "scenario.yaml:12: drive.move_time: missing key");
}

TEST_F(BadScenario, MistypedValue) {
  expectRejected(variant("duration: 8.0", "duration: eight"),
                 "scenario.yaml:4: duration: expected a number, got 'eight'");
}

TEST_F(BadScenario, NonFiniteValue) {
  expectRejected(variant("  move_time: 4.0", "  move_time: .nan"),
                 "scenario.yaml:14: drive.move_time: must be finite");
}

TEST_F(BadScenario, OutOfRange) {
  expectRejected(variant("  fall_tilt_deg: 30.0", "  fall_tilt_deg: 120.0"),
                 "loop.fall_tilt_deg: must be in (0, 90], got 120");
}

TEST_F(BadScenario, WrongListLength) {
  expectRejected(variant("  goal: [1.0, 0.0]", "  goal: [1.0, 0.0, 2.0]"), "drive.goal:");
}

TEST_F(BadScenario, MalformedYaml) {
  expectRejected("name: drive\ntask: [drive\n", "scenario.yaml:");
}

TEST_F(BadScenario, SectionOfAnotherTask) {
  expectRejected(variant("", "reach:\n  period: 3.0\n"), "reach: unknown key");
}

TEST(Cli, MissingScenarioFileAndBadFlags) {
  const UniqueTempDir dir("cli_missing");
  const fs::path never = dir / "never";
  Result r = aimpc("run --scenario /nonexistent/x.yaml --out " + never.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/nonexistent/x.yaml"), std::string::npos) << r.output;
  r = aimpc("run --scenario drive --profile lab --out " + never.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--profile"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(never));
}

// A --duration that is not a finite number in range is refused by the parser, naming the flag,
// before anything runs.
TEST(Cli, NonFiniteDurationIsRefused) {
  const UniqueTempDir dir("cli_non_finite");
  for (const char* value : {"nan", "NaN", "inf", "-inf", "-1", "0"}) {
    const Result r = aimpc("run --scenario drive --duration " + std::string(value) + " --out " +
                           (dir / "out").string());
    EXPECT_EQ(r.code, 2) << value << ": " << r.output;
    EXPECT_NE(r.output.find("--duration"), std::string::npos) << value << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << value;
  }
  const Result seed = aimpc("run --scenario drive --seed -1 --out " + (dir / "out").string());
  EXPECT_EQ(seed.code, 2) << seed.output;
  EXPECT_NE(seed.output.find("--seed"), std::string::npos) << seed.output;
}

// --scene-file replaces the scenario's scene by any MJCF: a copy of the door scene whose handle
// is 16 cm lower than the gripper is the one simulated (the grasp misses it, exit code 1), and it
// is recorded in effective_config.yaml; a file that is not there is bad input.
TEST(Cli, SceneFileReplacesTheScenariosScene) {
  const UniqueTempDir dir("cli_scene_file");
  const fs::path models = fs::canonical(fs::path(AIMPC_CONFIG_DIR) / ".." / "models");
  fs::create_directories(dir / "truth");
  fs::create_directory_symlink(models / "common", dir / "common");  // ../common/*.xml
  for (const auto& e : fs::directory_iterator(models / "truth"))
    fs::create_symlink(e.path(), dir / "truth" / e.path().filename());
  std::string scene = readFile(models / "truth" / "door.xml");
  const std::string handle = R"(<site name="door_handle" pos="0 -0.75 1.16")";
  ASSERT_NE(scene.find(handle), std::string::npos);
  scene.replace(scene.find(handle), handle.size(), R"(<site name="door_handle" pos="0 -0.75 1.0")");
  const fs::path file = dir / "truth" / "low_handle.xml";
  std::ofstream(file) << scene;
  Result r = aimpc("run --scenario door_light --duration 0.5 --scene-file " + file.string() +
                   " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("grasp missed"), std::string::npos) << r.output;
  EXPECT_NE(readFile(dir / "out" / "effective_config.yaml").find("scene_file: \"" + file.string()),
            std::string::npos);
  r = aimpc("run --scenario door_light --scene-file " + (dir / "none.xml").string() + " --out " +
            (dir / "out2").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--scene-file"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out2"));
}

TEST(Cli, GoodRunWritesItsFilesAndExitsZero) {
  const UniqueTempDir dir("cli_good_run");
  const fs::path out = dir / "out";
  const Result r = aimpc("run --scenario drive --duration 0.5 --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char* f : {"effective_config.yaml", "log.csv", "timing.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string summary = readFile(out / "summary.json");
  for (const char* key : {"\"fell\": false", "\"max_tilt_deg\"", "\"sim_warnings\": []",
                          "\"mpc_solve_ms\"", "\"overruns\"", "\"real_time_factor\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  // log.csv: time first, strictly increasing, then the task time.
  std::istringstream log(readFile(out / "log.csv"));
  std::string line;
  std::getline(log, line);
  EXPECT_EQ(line.rfind("time_s,task_time_s,q_ball_x_m,", 0), 0u) << line;
  double last = -1.0;
  int rows = 0;
  while (std::getline(log, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_GT(t, last);
    last = t;
    ++rows;
  }
  EXPECT_GT(rows, 100);
  // effective_config.yaml loads again as the same scenario.
  EXPECT_NE(readFile(out / "effective_config.yaml").find("move_time"), std::string::npos);
}

}  // namespace

namespace {
// An earlier run's effective_config.yaml is a scenario: `aimpc run` accepts it and reproduces
// the run byte for byte, --set and --duration included (a door handle moved by --set, MRAC).
TEST(Cli, EffectiveConfigIsAScenarioThatReproducesTheRunByteForByte) {
  const UniqueTempDir dir("cli_effective");
  const fs::path first = dir / "first", again = dir / "again";
  const Result a = aimpc(
      "run --scenario door_light --controller mrac --duration 0.6 --set "
      "door.scene.handle_height=1.1 --set door.handle_height=1.1 --out " +
      first.string());
  ASSERT_EQ(a.code, 0) << a.output;
  const Result b = aimpc("run --scenario " + (first / "effective_config.yaml").string() +
                         " --out " + again.string());
  ASSERT_EQ(b.code, 0) << b.output;
  const std::string log = readFile(first / "log.csv");
  EXPECT_GT(log.size(), 10000u);
  EXPECT_TRUE(log == readFile(again / "log.csv")) << "the log differs";
  const std::string effective = readFile(again / "effective_config.yaml");
  EXPECT_NE(effective.find("handle_height: 1.1"), std::string::npos) << effective;
  EXPECT_NE(effective.find("controller:"), std::string::npos);
  // a misspelled key in it is reported with its key path
  UniqueTempDir bad("cli_effective_bad");
  std::string text = readFile(first / "effective_config.yaml");
  text.replace(text.find("  profile:"), 10, "  profiel:");
  const Result c =
      aimpc("run --scenario " + bad.write("e.yaml", text) + " --out " + (bad / "o").string());
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_NE(c.output.find("profile"), std::string::npos) << c.output;
}

// `aimpc replay` rebuilds an earlier run's world and plays its log into an MP4 of the run's
// duration; a folder that is not a run is refused by name.
TEST(Cli, ReplayPlaysAnEarlierRunIntoAnMp4) {
  const UniqueTempDir dir("cli_replay");
  const fs::path out = dir / "run", video = dir / "replay.mp4";
  ASSERT_EQ(aimpc("run --scenario door_light --duration 0.4 --out " + out.string()).code, 0);
  const Result r =
      aimpc("replay " + out.string() + " --video " + video.string() + " --video-size 160x120");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("frames"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(video));
  const Result probe = shell(
      "ffprobe -v error -show_entries format=duration -of default=nw=1:nk=1 " + video.string());
  ASSERT_EQ(probe.code, 0) << probe.output;
  EXPECT_NEAR(std::atof(probe.output.c_str()), 2.4, 0.05)
      << "settle 2 s + 0.4 s";  // door_light settles 2 s
  const Result bad = aimpc("replay " + dir.path().string() + " --video " + video.string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("is not a run folder"), std::string::npos) << bad.output;
}

// The viewer's controls with synthetic X input (tests/apps/viewer_controls.sh, xdotool): a
// double-click selects the robot, Ctrl + drag pushes it (the push reaches the world), space
// pauses, backspace restarts, q quits long before --max-time.
TEST(Cli, ViewerControlsSelectPushPauseResetAndQuit) {
  const UniqueTempDir dir("cli_viewer_controls");
  const Result r = shell("xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(AIMPC_SOURCE_DIR) +
                         "/tests/apps/viewer_controls.sh " + std::string(AIMPC_BINARY) + " " +
                         (dir / "view.txt").string());
  const std::string& out = r.output;
  ASSERT_EQ(r.code, 0) << out;
  EXPECT_NE(out.find("1 pauses, 1 resets"), std::string::npos) << out;
  const std::size_t at = out.find("largest mouse push ");
  ASSERT_NE(at, std::string::npos) << out;
  EXPECT_GT(std::stod(out.substr(at + 19)), 1.0) << out;
  const std::size_t after = out.find("after ");
  ASSERT_NE(after, std::string::npos) << out;
  EXPECT_LT(std::stod(out.substr(after + 6)), 60.0) << "q ended it before --max-time";
}

// `aimpc view` under a virtual X server: it opens its window, draws frames and ends after
// --max-time.
TEST(Cli, ViewOpensDrawsFramesAndQuitsAfterMaxTime) {
  const Result r = shell("xvfb-run -a -s '-screen 0 800x600x24' " + std::string(AIMPC_BINARY) +
                         " view --scenario balance --max-time 1.5");
  const std::string& out = r.output;
  ASSERT_EQ(r.code, 0) << out;
  const std::size_t at = out.find(" frames drawn");
  ASSERT_NE(at, std::string::npos) << out;
  const std::size_t start = out.rfind(' ', at - 1);
  EXPECT_GT(std::stoi(out.substr(start + 1, at - start - 1)), 5) << out;
  EXPECT_NE(out.find("after 1.50 s simulated"), std::string::npos) << out;
}

TEST(Cli, EveryLogRowHasAsManyFieldsAsTheHeader) {
  const UniqueTempDir dir("cli_columns");
  const fs::path out = dir / "out";
  ASSERT_EQ(aimpc("run --scenario balance --duration 0.2 --out " + out.string()).code, 0);
  std::istringstream log(readFile(out / "log.csv"));
  std::string line;
  std::getline(log, line);
  const auto fields = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
  const long header = fields(line);
  EXPECT_GT(header, 50);
  while (std::getline(log, line))
    ASSERT_EQ(fields(line), header) << line;
}
}  // namespace

namespace {

// `aimpc bench mpc --problem ballbot-environment`: the MPC with the robot-environment model in
// closed loop prints one JSON object naming the problem, with no failed update.
TEST(Cli, BenchMpcWithTheEnvironmentModelPrintsItsJson) {
  const Result r = aimpc("bench mpc --problem ballbot-environment --updates 20");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"benchmark\": \"mpc\", \"problem\": \"ballbot-environment\""),
            std::string::npos)
      << r.output;
  // Both solvers with one and two threads, the configured one (SLQ) also at the top level.
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j.at("solver"), "slq");
  EXPECT_EQ(j.at("one_thread"), j.at("solvers").at("slq").at("one_thread"));
  for (const char* solver : {"sqp", "slq"})
    for (const char* threads : {"one_thread", "two_threads"}) {
      const nlohmann::json& s = j.at("solvers").at(solver).at(threads);
      EXPECT_EQ(s.at("failures"), 0) << solver << " " << threads;
      EXPECT_GT(s.at("update_us").at("p50").get<double>(), 0.0);
      EXPECT_LT(s.at("max_tilt_deg").get<double>(), 5.0) << solver << " " << threads;
    }
  const Result one =
      aimpc("bench mpc --problem ballbot-base --updates 10 --solvers slq --threads 1");
  ASSERT_EQ(one.code, 0) << one.output;
  const nlohmann::json k = nlohmann::json::parse(one.output);
  EXPECT_EQ(k.at("solver"), "slq");
  EXPECT_TRUE(k.contains("one_thread"));
  EXPECT_FALSE(k.contains("two_threads"));
  EXPECT_EQ(k.at("solvers").size(), 1u);
  const Result bad = aimpc("bench mpc --problem ballbot-door --updates 20");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.output.find("--problem"), std::string::npos) << bad.output;
}

}  // namespace

namespace {

// `--robot NAME` picks the robot description: the fixed-base arm reaches with its own model.
TEST(CliRobot, RobotFlagRunsTheSecondRobot) {
  const UniqueTempDir dir("cli_robot");
  const Result r = aimpc("run --scenario arm4_reach --robot arm4 --duration 0.5 --out " +
                         (dir / "out").string());
  EXPECT_EQ(r.code, 0) << r.output;
  const std::string summary = readFile(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"robot\": \"arm4\""), std::string::npos) << summary;
  EXPECT_NE(readFile(dir / "out" / "log.csv").find(",q_wrist_pitch_rad,"), std::string::npos);
}

// A robot description is strict like every other file: a misspelled key names file, line and
// the key, and nothing is written.
TEST(CliRobot, MisspelledRobotKeyIsRejectedBeforeAnythingRuns) {
  const UniqueTempDir dir("cli_bad_robot");
  std::string robot =
      readFile(fs::path(AIMPC_CONFIG_DIR) / ".." / "models" / "robots" / "arm4.yaml");
  const std::string from = "gripper_body: gripper";
  robot.replace(robot.find(from), from.size(), "gripper_body: gripper\ngriper_body: gripper");
  // the model paths are relative to the file: write it beside the shipped one's models
  const fs::path file = dir / "arm4_typo.yaml";
  std::string fixed = robot;
  for (const char* key : {"truth_model: ", "planning_model: "}) {
    const size_t at = fixed.find(key) + std::string(key).size();
    fixed.insert(at, (fs::path(AIMPC_CONFIG_DIR) / ".." / "models" / "robots").string() + "/");
  }
  std::ofstream(file) << fixed;
  const Result r = aimpc("run --scenario arm4_reach --robot " + file.string() + " --out " +
                         (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("arm4_typo.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("griper_body: unknown key"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace

namespace {

// The number after "key": in a one-line JSON object (NaN when absent).
double jsonNumber(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return std::nan("");
  return std::stod(json.substr(at + key.size() + 4));
}

// `bench dynamics` prints one JSON object with every timing, and its speed-ups are the ratios
// of the printed medians (the discrete RK4-step derivative beside MuJoCo's finite differences
// of the same transition).
TEST(Cli, BenchDynamicsPrintsItsJsonWithConsistentRatios) {
  const Result r = aimpc("bench dynamics --states 3 --repeats 2");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* key :
       {"forward_dynamics_us_median", "linearization_us_median", "mujoco_forward_us_median",
        "own_forward_difference_linearization_us_median", "mjd_transitionFD_us_median",
        "rk4_step_derivatives_us_median", "timestep_s"})
    EXPECT_GT(jsonNumber(r.output, key), 0.0) << key << " in " << r.output;
  const double mj = jsonNumber(r.output, "mjd_transitionFD_us_median");
  EXPECT_NEAR(jsonNumber(r.output, "speedup_linearization_vs_mjd_transitionFD"),
              mj / jsonNumber(r.output, "linearization_us_median"), 0.01);
  EXPECT_NEAR(jsonNumber(r.output, "speedup_rk4_step_derivatives_vs_mjd_transitionFD"),
              mj / jsonNumber(r.output, "rk4_step_derivatives_us_median"), 0.01);
  EXPECT_EQ(jsonNumber(r.output, "timestep_s"), 0.001);
}

}  // namespace

namespace {

// A short `bench paper` (the lift with MRAC in `sim`, ours and paper-like): its table, its
// summary with every run's metrics (those of a lift) and MPC update times, report.html, the
// paper-like run's weight in its effective configuration, and the exit code of its targets.
TEST(Cli, ShortBenchPaperWritesTableSummaryAndUpdateTimes) {
  const UniqueTempDir dir("cli_bench_paper");
  const Result r = aimpc(
      "bench paper --scenarios lift --controllers mrac --profiles sim "
      "--no-plots --jobs 1 --out " +
      (dir / "out").string());
  EXPECT_EQ(r.code, 0) << r.output;  // the one target that applies: no run fell
  const std::string table = readFile(dir / "out" / "table.md");
  EXPECT_NE(table.find("## MPC update times"), std::string::npos) << table;
  EXPECT_NE(table.find("## Paper-like (end-effector position weight 1000"), std::string::npos)
      << table;
  // (2 s settle + 8 s task) / 5 ms = 2000 updates
  EXPECT_NE(table.find("| lift_mrac_sim | 2000 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| paperlike/lift_mrac_sim | 2000 |"), std::string::npos) << table;
  const std::string summary = readFile(dir / "out" / "summary.json");
  for (const char* key : {"\"lift_rmse_m\"", "\"mpc_p99_ms\"", "\"mpc_max_ms\"",
                          "\"mpc_updates\": 2000", "\"mpc_overruns\"", "\"all_targets_met\": true",
                          "\"variant\": \"paper_like\"", "\"position_weight\": 1000"})
    EXPECT_NE(summary.find(key), std::string::npos) << key << " in " << summary;
  EXPECT_TRUE(fs::exists(dir / "out" / "lift_mrac_sim" / "log.csv"));
  EXPECT_EQ(summary.find("door_rmse"), std::string::npos) << "a lift has no door metrics";
  // the report, also without figures: the targets and the tables
  const std::string report = readFile(dir / "out" / "report.html");
  EXPECT_NE(report.find("<table id=\"targets\">"), std::string::npos);
  EXPECT_NE(report.find("paperlike/lift_mrac_sim"), std::string::npos) << report;
  const std::string effective =
      readFile(dir / "out" / "paperlike" / "lift_mrac_sim" / "effective_config.yaml");
  EXPECT_NE(effective.find("position_weight: 1000"), std::string::npos) << effective;
}

// A short `bench faults` (two cases, `sim`): a 100 ms IMU dropout standing is completed, the
// 6 kg lift is aborted by the safety supervisor without a fall; summary.json has each case's
// outcome and the targets, table.md the rows; a name that matches no case is exit 2.
TEST(Cli, ShortBenchFaultsJudgesOutcomesAndTargets) {
  const UniqueTempDir dir("cli_bench_faults");
  const Result r = aimpc(
      "bench faults --profile sim --jobs 2 --cases balance_imu_dropout,lift_6kg "
      "--out " +
      (dir / "out").string());
  EXPECT_EQ(r.code, 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(readFile(dir / "out" / "summary.json"));
  ASSERT_EQ(s["cases"].size(), 3u) << "dropout and dropout_hold, and the lift";
  for (const auto& c : s["cases"]) {
    const std::string name = c["name"];
    EXPECT_EQ(c["outcome"], name == "lift_6kg" ? "aborted" : "completed") << name;
    EXPECT_TRUE(c["expectation_met"].get<bool>()) << name;
    if (name == "lift_6kg") {
      EXPECT_TRUE(c["safety"]["aborted"].get<bool>());
      EXPECT_FALSE(c["safety"]["events"].empty());
      // the payload is welded to the gripper (no grasp equality): no grasp force to report
      EXPECT_FALSE(c.contains("grasp_force_max_n")) << c;
      EXPECT_TRUE(c.contains("lift_final_error_m")) << c;
      EXPECT_FALSE(c.contains("door_rmse_true_deg")) << c;
    }
  }
  EXPECT_EQ(s["falls"], 0);
  EXPECT_TRUE(s["all_targets_met"].get<bool>());
  const std::string table = readFile(dir / "out" / "table.md");
  EXPECT_NE(table.find("| lift_6kg | capacity | aborted | aborted |"), std::string::npos) << table;
  const Result none = aimpc("bench faults --cases no_such_case --out " + (dir / "none").string());
  EXPECT_EQ(none.code, 2) << none.output;
  EXPECT_NE(none.output.find("no case matches"), std::string::npos) << none.output;
}

// `--set` changes a scenario key over the file (recorded in the effective configuration); a
// misspelled key or a malformed assignment is a clear error naming it, before any output.
TEST(Cli, RunSetOverridesAScenarioKeyAndRejectsBadOnes) {
  const UniqueTempDir dir("cli_set");
  Result r = aimpc("run --scenario balance --duration 0.2 --set loop.fall_tilt_deg=25 --out " +
                   (dir / "ok").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(readFile(dir / "ok" / "effective_config.yaml").find("fall_tilt_deg: 25"),
            std::string::npos);
  r = aimpc("run --scenario balance --set loop.fall_tilt_degs=25 --out " + (dir / "bad").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("loop.fall_tilt_degs: unknown key"), std::string::npos) << r.output;
  r = aimpc("run --scenario balance --set loop.fall_tilt_deg --out " + (dir / "bad").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--set: expected key.path=value, got 'loop.fall_tilt_deg'"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

// `bench mpc --problem door` times the door task's own problem in closed loop: one JSON object
// with both thread counts, every update timed, the task still standing.
TEST(Cli, BenchMpcDoorTimesTheDoorTasksProblem) {
  const Result r = aimpc("bench mpc --problem door --updates 700 --solvers sqp");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"problem\": \"door\""), std::string::npos) << r.output;
  EXPECT_EQ(jsonNumber(r.output, "updates"), 700.0) << r.output;
  EXPECT_GT(jsonNumber(r.output, "p50"), 0.0) << r.output;
  EXPECT_NE(r.output.find("\"two_threads\": {\"update_us\""), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("\"task_succeeded\": false"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"solver\": \"sqp\""), std::string::npos) << r.output;
}

}  // namespace

namespace {

// `aimpc plot RUN_DIR` on a short door run: the six figures of scripts/plot_run.py are PNGs in
// the run's folder.
TEST(CliPlot, DrawsOneRunsFiguresIntoItsFolder) {
  const UniqueTempDir dir("cli_plot");
  const fs::path out = dir / "out";
  ASSERT_EQ(
      aimpc("run --scenario door_light --controller miac --duration 0.5 --out " + out.string())
          .code,
      0);
  const Result r = aimpc("plot " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* png : {"plot_states.png", "plot_torques.png", "plot_forces.png",
                          "plot_estimates.png", "plot_task.png", "plot_mpc.png"}) {
    const std::string bytes = readFile(out / png);
    EXPECT_GT(bytes.size(), 10000u) << png;
    EXPECT_EQ(bytes.substr(0, 8), "\x89PNG\r\n\x1a\n") << png;
  }
}

// Each reason `aimpc plot` cannot draw is exit code 2 with the reason: no folder, no log.csv, a
// log without the unit columns, no python, a python without matplotlib.
TEST(CliPlot, ErrorsNameTheReason) {
  const UniqueTempDir dir("cli_plot_errors");
  const auto expect = [](const Result& r, const std::string& message) {
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  };
  expect(aimpc("plot " + (dir / "none").string()),
         "aimpc plot: no folder '" + (dir / "none").string() + "'");
  fs::create_directories(dir / "empty");
  expect(aimpc("plot " + (dir / "empty").string()), "no log.csv in '");
  fs::create_directories(dir / "old");
  std::ofstream(dir / "old" / "log.csv") << "time,q_ball_x\n0,0\n";
  expect(aimpc("plot " + (dir / "old").string()), "no time_s column");
  fs::create_directories(dir / "run");
  std::ofstream(dir / "run" / "log.csv") << "time_s,task_time_s\n0,-2\n";
  setenv("AIMPC_PYTHON", (dir / "no" / "python3").string().c_str(), 1);
  expect(aimpc("plot " + (dir / "run").string()),
         "cannot start '" + (dir / "no" / "python3").string() + "'");
  unsetenv("AIMPC_PYTHON");
  // a python whose matplotlib does not import
  fs::create_directories(dir / "site" / "matplotlib");
  std::ofstream(dir / "site" / "matplotlib" / "__init__.py")
      << "raise ImportError('matplotlib hidden by the test')\n";
  setenv("PYTHONPATH", (dir / "site").string().c_str(), 1);
  expect(aimpc("plot " + (dir / "run").string()), "has no matplotlib");
  unsetenv("PYTHONPATH");
}

}  // namespace
