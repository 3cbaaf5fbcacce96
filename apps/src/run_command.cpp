#include "run_command.h"

#include <fmt/format.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "aimpc/config/controller_settings.h"
#include "aimpc/config/mpc_settings.h"
#include "aimpc/config/robot_spec.h"
#include "aimpc/config/scenario.h"
#include "aimpc/sim/episode.h"
#include "aimpc/sim/mujoco_handle.h"
#include "aimpc/sim/recorder.h"

namespace aimpc::apps {
namespace {

std::string indent(const std::string& yaml) {
  std::istringstream in(yaml);
  std::string line, out;
  while (std::getline(in, line))
    out += "  " + line + "\n";
  return out;
}

}  // namespace

void prepareRun(const RunCommandOptions& o, sim::RunOptions& run, std::string& effective) {
  const std::string scenario_file = config::scenarioPath(o.scenario);
  const config::YamlDocument sdoc = config::loadYamlFile(scenario_file, o.sets);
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
  std::string controller_yaml;
  run.controller.reset();
  if (o.controller != "none") {
    const config::YamlDocument cdoc = config::loadYamlFile(config::controllerPath(o.controller));
    run.controller = config::readController(cdoc.root(), 0.001);
    controller_yaml = "controller:\n" + indent(config::effectiveYaml(cdoc));
  }
  effective = fmt::format(
      "# aimpc run: the configuration this run used, defaults applied\n"
      "run:\n  scenario_file: \"{}\"\n  robot_file: \"{}\"\n  mpc_file: \"{}\"\n  profile: "
      "\"{}\"\n  mode: \"{}\"\n"
      "  seed: {}\n  duration: {}\nscenario:\n{}mpc:\n{}{}",
      scenario_file, run.robot.file, mpc_file, o.profile, o.mode, o.seed, run.scenario.duration,
      indent(config::effectiveYaml(sdoc)), indent(config::effectiveYaml(mdoc)), controller_yaml);
}

int runToFolder(const sim::RunOptions& run, const std::string& effective, const std::string& out,
                sim::RunSummary& summary, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    error = fmt::format("cannot create output folder '{}': {}", out, ec.message());
    return 2;
  }
  const std::filesystem::path dir(out);
  std::ofstream(dir / "effective_config.yaml") << effective;
  std::ofstream log(dir / "log.csv"), timing(dir / "timing.csv");
  if (!log || !timing) {
    error = fmt::format("cannot write into '{}'", out);
    return 2;
  }
  try {
    summary = sim::runEpisode(run, log, timing);
  } catch (const std::exception& e) {
    error = e.what();
    return 2;
  }
  std::ofstream(dir / "summary.json") << sim::summaryJson(run, summary);
  return summary.succeeded() ? 0 : 1;
}

int runCommand(const RunCommandOptions& o) {
  sim::RunOptions run;
  std::string effective, error;
  try {
    prepareRun(o, run, effective);
  } catch (const std::exception& e) {
    fmt::print(stderr, "aimpc run: {}\n", e.what());
    return 2;
  }
  sim::RunSummary summary;
  const int code = runToFolder(run, effective, o.out, summary, error);
  if (code == 2) {
    fmt::print(stderr, "aimpc run: {}\n", error);
    return 2;
  }
  fmt::print("{}: {} (max tilt {:.2f} deg, MPC p50 {:.3f} ms, real-time factor {:.2f}){}\n",
             run.scenario.name, summary.succeeded() ? "success" : "FAILED", summary.max_tilt_deg,
             summary.solve_ms_p50, summary.real_time_factor,
             summary.fault.empty() ? "" : " - " + summary.fault);
  return code;
}

}  // namespace aimpc::apps
