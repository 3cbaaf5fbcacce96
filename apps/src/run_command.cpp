#include "run_command.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "aimpc/config/controller_settings.h"
#include "aimpc/config/mpc_settings.h"
#include "aimpc/config/robot_spec.h"
#include "aimpc/config/scenario.h"
#include "aimpc/sim/episode.h"
#include "aimpc/sim/mujoco_handle.h"
#include "aimpc/sim/recorder.h"
#include "aimpc/sim/world.h"
#include "output.h"
#include "stop_signal.h"

namespace aimpc::apps {
namespace {

namespace fs = std::filesystem;

std::string indent(const std::string& yaml) {
  std::istringstream in(yaml);
  std::string line, out;
  while (std::getline(in, line))
    out += "  " + line + "\n";
  return out;
}

// A double-quoted YAML scalar (JSON's string syntax, which YAML reads alike).
std::string yamlQuoted(const std::string& s) {
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// Every occurrence of `from` in `text` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  if (from.empty() || from == to) return text;
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// The truth world of `run` as sim::runEpisode builds it, made once and thrown away: the scene
// (the scenario's `scene:`, --scene-file or the robot's truth model) first without the door
// overrides, then with them, so that each error names its source.
void checkWorld(const sim::RunOptions& run, const std::string& scenario_file) {
  control::ControllerConfig config;
  try {
    config = sim::controllerConfig(run.scenario, run.robot, run.mpc, nullptr, false);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: planning model: {}", run.robot.file, e.what()));
  }
  sim::RobotSpec robot = run.robot;
  sim::Scenario scenario = run.scenario;
  std::string source;
  if (!run.truth_model.empty()) {
    robot.truth_model = run.truth_model;
    scenario.scene.clear();
    source = fmt::format("--scene-file '{}'", run.truth_model);
  } else if (!scenario.scene.empty()) {
    source = scenario_file + ": scene";
  } else {
    source = run.robot.file + ": truth_model";
  }
  const Eigen::VectorXd x0 = control::initialState(*config.robot, config.task);
  sim::Scenario plain = scenario;
  plain.door_overrides = sim::DoorSceneParameters{};
  double timestep = 0.0;
  try {
    const sim::World world(plain, run.profile, robot, *config.robot, x0, run.seed);
    timestep = world.timestep();
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: {}", source, e.what()));
  }
  config::checkLoopTiming(run.scenario, timestep, scenario_file);
  try {
    const sim::FaultInjector faults(run.scenario.faults, *config.robot, run.seed);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: {}", scenario_file, e.what()));
  }
  if (scenario.task != sim::TaskType::kDoor) return;
  try {
    const sim::World world(scenario, run.profile, robot, *config.robot, x0, run.seed);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: door.scene: {}", scenario_file, e.what()));
  }
}

}  // namespace

namespace {

// An earlier run's effective_config.yaml given as the scenario: every setting comes from it
// (run: profile, mode, seed, robot, scene file; scenario:, mpc:, controller:); --set keys are
// scenario keys, --duration sets scenario.duration. The new effective configuration is the same
// document again, so a run from it reproduces the first run.
void prepareFromEffective(const RunCommandOptions& o, const std::string& file, sim::RunOptions& run,
                          std::string& effective) {
  std::vector<std::string> sets;
  for (const std::string& s : o.sets)
    sets.push_back("scenario." + s);
  if (o.duration > 0) {
    sets.push_back(fmt::format("scenario.duration={}", o.duration));
    sets.push_back(fmt::format("run.duration={}", o.duration));
  }
  const config::YamlDocument doc = config::loadYamlFile(file, sets);
  const config::YamlNode r = doc.root().child("run");
  r.string("scenario_file");
  const std::string robot_file = r.string("robot_file");
  r.string("mpc_file");
  const std::string scene_file = r.has("scene_file") ? r.string("scene_file") : "";
  const std::string profile = r.choice("profile", {"sim", "hardware"});
  const std::string mode = r.choice("mode", {"sync", "realtime"});
  run.seed = static_cast<unsigned>(r.integer("seed", 0));
  r.number("duration");
  r.finish();
  run.scenario = config::readScenario(doc.root().child("scenario"));
  run.robot = config::loadRobotSpec(o.robot.empty() ? robot_file : o.robot);
  run.mpc = config::readMpcSettings(doc.root().child("mpc"));
  run.profile = sim::applyOverrides(sim::simProfile(profile), run.scenario.profile_overrides);
  run.realtime = mode == "realtime";
  run.truth_model = scene_file;
  run.controller.reset();
  if (doc.root().isMap("controller"))
    run.controller = config::readController(doc.root().child("controller"), 0.001);
  doc.root().finish();
  checkWorld(run, file);
  effective = "# aimpc run: the configuration this run used, defaults applied\n" +
              config::effectiveYaml(doc);
}

bool isEffectiveConfig(const std::string& file) {
  const config::YamlDocument doc = config::loadYamlFile(file);
  return doc.root().isMap("run") && doc.root().isMap("scenario");
}

}  // namespace

void prepareRun(const RunCommandOptions& o, sim::RunOptions& run, std::string& effective) {
  const std::string scenario_file = config::scenarioPath(o.scenario);
  if (isEffectiveConfig(scenario_file))
    return prepareFromEffective(o, scenario_file, run, effective);
  std::vector<std::string> sets = o.sets;  // --duration as a key, so the effective scenario has it
  if (o.duration > 0) sets.push_back(fmt::format("duration={}", o.duration));
  const config::YamlDocument sdoc = config::loadYamlFile(scenario_file, sets);
  run.scenario = config::readScenario(sdoc.root());
  const std::string robot = o.robot.empty() ? run.scenario.robot : o.robot;
  run.robot = config::loadRobotSpec(robot);
  const std::string mpc_file =
      o.mpc_config.empty() ? config::configDirectory() + "/mpc.yaml" : o.mpc_config;
  const config::YamlDocument mdoc = config::loadYamlFile(mpc_file);
  run.mpc = config::readMpcSettings(mdoc.root());
  run.profile = sim::applyOverrides(sim::simProfile(o.profile), run.scenario.profile_overrides);
  if (o.mode != "sync" && o.mode != "realtime")
    throw std::invalid_argument("--mode must be sync or realtime, got '" + o.mode + "'");
  run.realtime = o.mode == "realtime";
  run.seed = o.seed;
  if (o.duration > 0) run.scenario.duration = o.duration;
  run.truth_model.clear();
  if (!o.scene_file.empty()) {
    std::error_code ec;
    if (!fs::is_regular_file(o.scene_file, ec))
      throw std::invalid_argument(fmt::format("--scene-file '{}': no such file", o.scene_file));
    run.truth_model = fs::absolute(o.scene_file).lexically_normal().string();
  }
  std::string controller_yaml;
  run.controller.reset();
  if (o.controller != "none") {
    const config::YamlDocument cdoc = config::loadYamlFile(config::controllerPath(o.controller));
    run.controller = config::readController(cdoc.root(), 0.001);
    controller_yaml = "controller:\n" + indent(config::effectiveYaml(cdoc));
  }
  checkWorld(run, scenario_file);
  effective = fmt::format(
      "# aimpc run: the configuration this run used, defaults applied\n"
      "run:\n  scenario_file: {}\n  robot_file: {}\n  mpc_file: {}\n{}  profile: {}\n  mode: {}\n"
      "  seed: {}\n  duration: {}\nscenario:\n{}mpc:\n{}{}",
      yamlQuoted(scenario_file), yamlQuoted(run.robot.file), yamlQuoted(mpc_file),
      run.truth_model.empty() ? "" : "  scene_file: " + yamlQuoted(run.truth_model) + "\n",
      yamlQuoted(o.profile), yamlQuoted(o.mode), o.seed, run.scenario.duration,
      indent(config::effectiveYaml(sdoc)), indent(config::effectiveYaml(mdoc)), controller_yaml);
}

void parseVideoSize(const std::string& text, int& width, int& height) {
  char x = 0, rest = 0;
  std::istringstream in(text);
  if (!(in >> width >> x >> height) || x != 'x' || (in >> rest) || width < 16 || height < 16 ||
      width > 4096 || height > 4096 || width % 2 || height % 2)
    throw std::invalid_argument("--video-size '" + text +
                                "': expected WxH in pixels, each even and in [16, 4096]");
}

namespace {

// The progress line of `aimpc run` on a terminal: simulated time, tilt and mode, rewritten in
// place at most once per wall second (stderr, so stdout keeps only the result line).
class ProgressLine : public sim::EpisodeObserver {
 public:
  explicit ProgressLine(double end) : end_(end) {}
  ~ProgressLine() override {
    if (printed_) std::fputs("\r\033[K", stderr);
  }
  void tick(const sim::EpisodeTick& tick, sim::World&,
            const control::WholeBodyController& controller) override {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::seconds(1)) return;
    last_ = now;
    printed_ = true;
    fmt::print(stderr, "\r\033[K  t = {:.1f} / {:.1f} s, tilt {:.1f} deg, {}", tick.time, end_,
               tick.tilt_deg, control::toString(controller.mode()));
    std::fflush(stderr);
  }

 private:
  double end_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

int runToFolder(const sim::RunOptions& run_options, const std::string& effective,
                const std::string& dir, sim::RunSummary& summary, std::string& error,
                const std::string& shown_dir, const viz::VideoSettings* video_settings) {
  const auto shown = [&](const std::string& message) {
    return shown_dir.empty() ? message : replaced(message, dir, shown_dir);
  };
  const fs::path folder(dir);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) {
    error = shown(fmt::format("cannot create output folder '{}': {}", dir, ec.message()));
    return 2;
  }
  std::optional<FileWriter> log, timing;
  try {
    writeTextFile(folder / "effective_config.yaml", effective);
    log.emplace(folder / "log.csv");
    timing.emplace(folder / "timing.csv");
  } catch (const WriteError& e) {
    error = shown(e.what());
    return 2;
  }
  sim::RunOptions run = run_options;
  std::optional<viz::RunVideo> video;
  try {
    if (video_settings) {
      video.emplace(*video_settings, run.robot);
      run.observers.push_back(&*video);
    }
    summary = sim::runEpisode(run, log->stream(), timing->stream());
  } catch (const std::exception& e) {
    error = e.what();
    return 2;
  }
  const auto add = [&](const std::string& message) {
    error += (error.empty() ? "" : "; ") + shown(message);
  };
  if (video) try {
      video->close();
    } catch (const std::exception& e) {
      add(e.what());
    }
  for (FileWriter* file : {&*log, &*timing})
    try {
      file->close();
    } catch (const WriteError& e) {
      add(e.what());
    }
  // the summary says that the log is not complete
  if (!error.empty()) summary.fault += (summary.fault.empty() ? "" : "; ") + error;
  try {
    writeTextFile(folder / "summary.json", sim::summaryJson(run, summary));
  } catch (const WriteError& e) {
    add(e.what());
  }
  if (!error.empty()) return 1;
  return summary.succeeded() ? 0 : 1;
}

int runCommand(const RunCommandOptions& o) {
  installStopHandlers();
  sim::RunOptions run;
  std::string effective, error;
  try {
    prepareRun(o, run, effective);
  } catch (const std::exception& e) {
    fmt::print(stderr, "aimpc run: {}\n", e.what());
    return 2;
  }
  if (stopRequested()) return stopExitCode();  // before anything was written
  run.stop_requested = &stopRequested();
  std::optional<OutputFolder> folder;
  try {
    folder.emplace(o.out, o.overwrite);
  } catch (const SetupError& e) {
    fmt::print(stderr, "aimpc run: {}\n", e.what());
    return 2;
  }
  std::optional<viz::VideoSettings> video;
  if (!o.video.empty()) {
    video.emplace();
    video->path = o.video;
    video->fps = o.video_fps;
    try {
      parseVideoSize(o.video_size, video->width, video->height);
    } catch (const std::exception& e) {
      fmt::print(stderr, "aimpc run: {}\n", e.what());
      return 2;
    }
  }
  std::optional<ProgressLine> progress;
  if (!o.quiet && ::isatty(STDERR_FILENO)) {
    progress.emplace(run.scenario.settle_time + run.scenario.duration);
    run.observers.push_back(&*progress);
  }
  sim::RunSummary summary;
  int code = runToFolder(run, effective, folder->staging().string(), summary, error,
                         folder->path().string(), video ? &*video : nullptr);
  progress.reset();
  if (code == 2) {  // nothing ran: the staging folder goes with `folder`
    fmt::print(stderr, "aimpc run: {}\n", error);
    return 2;
  }
  try {
    folder->commit();
  } catch (const WriteError& e) {
    error += (error.empty() ? "" : "; ") + std::string(e.what());
  }
  fmt::print(
      "{}: {} (max tilt {:.2f} deg, MPC p50 {:.3f} ms, real-time factor {:.2f}){}\n",
      run.scenario.name,
      summary.succeeded() && error.empty()
          ? "success"
          : (summary.interrupted ? "INTERRUPTED" : (summary.safety_aborted ? "ABORTED" : "FAILED")),
      summary.max_tilt_deg, summary.solve_ms_p50, summary.real_time_factor,
      (summary.fault.empty() ? "" : " - " + summary.fault) +
          (summary.safety_aborted ? " - safety: " + summary.safety_reason : ""));
  std::fflush(stdout);
  if (!error.empty()) {
    fmt::print(stderr, "aimpc run: {}\n", error);
    return 1;
  }
  if (summary.interrupted && stopSignal() != 0) return stopExitCode();
  return code;
}

}  // namespace aimpc::apps
