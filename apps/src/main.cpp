// aimpc: adaptive interaction MPC for mobile manipulators. Command-line entry point.
//   aimpc bench dynamics [--states N] [--repeats N] [--seed N] [--model FILE]
//   aimpc run --scenario NAME|FILE [--profile sim|hardware] [--mode sync|realtime] [--seed N]
//             [--duration S] [--mpc-config FILE] [--scene-file FILE] --out DIR [--overwrite]
//   aimpc bench mpc [--problem ballbot-manipulator|ballbot-environment|ballbot-base] ...
//   aimpc bench paper [--out DIR] [--overwrite] ...
//   aimpc plot RUN_DIR
// Exit codes: 0 success, 1 task failure or a file not written, 2 bad input or setup (nothing
// written), 130 / 143 stopped by SIGINT / SIGTERM (the output so far kept, marked interrupted).
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "aimpc/config/mpc_settings.h"
#include "aimpc/sim/mujoco_handle.h"
#include "bench_dynamics.h"
#include "bench_faults.h"
#include "bench_mpc.h"
#include "bench_paper.h"
#include "plot_command.h"
#include "run_command.h"
#include "view_command.h"

namespace {

// A number that is finite ("nan", "inf" refused, with the flag's name from CLI11).
const CLI::Validator kFinite(
    [](std::string& input) -> std::string {
      double value = 0.0;
      if (!CLI::detail::lexical_cast(input, value) || !std::isfinite(value))
        return "must be a finite number, got '" + input + "'";
      return "";
    },
    "FINITE", "Finite");

// The names of the shipped YAML files in `folder` (sorted) with the first line of each one's
// leading comment.
std::vector<std::pair<std::string, std::string>> shipped(const std::string& folder) {
  std::vector<std::pair<std::string, std::string>> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    if (e.path().extension() != ".yaml") continue;
    std::ifstream in(e.path());
    std::string text;
    std::getline(in, text);
    text = text.rfind("#", 0) == 0 ? text.substr(1) : "";
    text.erase(0, text.find_first_not_of(' '));
    if (text.size() > 78) text = text.substr(0, text.rfind(' ', 75)) + " ...";
    out.emplace_back(e.path().stem().string(), text);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string names(const std::vector<std::pair<std::string, std::string>>& list) {
  std::string s;
  for (const auto& [name, text] : list)
    s += (s.empty() ? "" : ", ") + name;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"aimpc: adaptive interaction MPC for mobile manipulators"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("aimpc ") + AIMPC_VERSION);
  app.option_defaults()->always_capture_default();
  std::vector<std::pair<std::string, std::string>> scenarios, controllers, robots;
  try {
    scenarios = shipped(aimpc::config::configDirectory() + "/scenarios");
    controllers = shipped(aimpc::config::configDirectory() + "/controllers");
    robots = shipped(aimpc::sim::modelsDirectory() + "/robots");
  } catch (const std::exception&) {  // no data folder: `aimpc list` says so
  }
  const std::string shipped_footer = "Shipped scenarios: " + names(scenarios) +
                                     "\nControllers: none, " + names(controllers) +
                                     "\nRobots: " + names(robots);
  app.footer(shipped_footer);
  auto* list_cmd = app.add_subcommand("list", "Print the shipped scenarios, controllers, robots");
  auto* bench = app.add_subcommand("bench", "Benchmarks printing JSON");
  bench->require_subcommand(1);

  aimpc::apps::BenchDynamicsOptions dyn;
  auto* bench_dyn = bench->add_subcommand(
      "dynamics", "Forward dynamics and linearization of the planning model vs mjd_transitionFD");
  bench_dyn->add_option("--states", dyn.states, "number of random seeded states")
      ->check(CLI::Range(1, 100000));
  bench_dyn->add_option("--repeats", dyn.repeats, "timed calls per state")
      ->check(CLI::Range(1, 100000));
  bench_dyn->add_option("--seed", dyn.seed, "random seed");
  bench_dyn->add_option("--model", dyn.model_path, "planning MJCF (default: shipped model)")
      ->check(CLI::ExistingFile);

  aimpc::apps::BenchMpcOptions mpc;
  auto* bench_mpc = bench->add_subcommand(
      "mpc", "MPC update time on the ballbot in closed loop with its planning model");
  bench_mpc
      ->add_option("--problem", mpc.problem,
                   "ballbot-manipulator | ballbot-environment | ballbot-base | door")
      ->check(
          CLI::IsMember({"ballbot-manipulator", "ballbot-environment", "ballbot-base", "door"}));
  bench_mpc
      ->add_option("--updates", mpc.updates,
                   "MPC updates (5 ms apart; default 600, door: the whole task)")
      ->check(CLI::Range(10, 1000000));
  bench_mpc->add_option("--config", mpc.config, "MPC settings YAML (default config/mpc.yaml)")
      ->check(CLI::ExistingFile);
  bench_mpc
      ->add_option("--solvers", mpc.solvers,
                   "solvers to time, the first one in the top-level keys (default: the configured "
                   "one, then the other)")
      ->delimiter(',')
      ->check(CLI::IsMember({"slq", "sqp"}));
  bench_mpc->add_option("--threads", mpc.threads, "worker thread counts to time (default 1,2)")
      ->delimiter(',')
      ->check(CLI::Range(1, 64));

  aimpc::apps::BenchPaperOptions paper;
  auto* bench_paper = bench->add_subcommand(
      "paper", "The paper's door and lift experiments: table, summary and figures");
  bench_paper->add_option("--out", paper.out, "output folder (default results/paper)");
  bench_paper->add_flag("--overwrite", paper.overwrite,
                        "replace an existing output folder (once the new one is complete)");
  bench_paper->add_option("--jobs", paper.jobs, "runs at a time (0 = one per hardware thread)")
      ->check(CLI::Range(0, 256));
  bench_paper->add_option("--profiles", paper.profiles, "profiles to run (default sim hardware)")
      ->check(CLI::IsMember({"sim", "hardware"}));
  bench_paper->add_option("--scenarios", paper.scenarios,
                          "scenarios (default door_light door_heavy lift)");
  bench_paper->add_option("--controllers", paper.controllers, "controllers (default pd miac mrac)");
  bench_paper->add_option("--seed", paper.seed, "first random seed of the sensor noise");
  bench_paper
      ->add_option("--seeds", paper.seeds,
                   "noise seeds per hardware cell (default 5; sim runs once)")
      ->check(CLI::Range(1, 100));
  bench_paper->add_flag("!--no-plots", paper.plots, "skip the figures");
  bench_paper->add_flag("--videos", paper.videos,
                        "also render every run into <run folder>/video.mp4 (shown in report.html)");
  bench_paper->add_flag("!--no-paper-like", paper.paper_like,
                        "skip the paper-like variant (end-effector weight 1e3)");
  bench_paper->add_flag("--ablation", paper.ablation,
                        "also controller x end-effector weight x guide, one seed each");

  aimpc::apps::BenchFaultsOptions faults;
  auto* bench_faults = bench->add_subcommand(
      "faults", "The fault catalogue (sensor, push, actuator, MPC, beyond-capacity cases)");
  bench_faults->add_option("--out", faults.out, "output folder (default results/faults)");
  bench_faults->add_option("--jobs", faults.jobs, "runs at a time (0 = one per hardware thread)")
      ->check(CLI::Range(0, 256));
  bench_faults->add_option("--profile", faults.profile, "sim | hardware (default hardware)")
      ->check(CLI::IsMember({"sim", "hardware"}));
  bench_faults->add_option("--seed", faults.seed, "random seed of the sensor noise");
  bench_faults->add_option(
      "--cases", faults.filter,
      "run only the cases whose name contains one of these comma-separated texts");
  bench_faults
      ->add_option("--grasp-force-limit", faults.grasp_force_limit,
                   "[N] bound on the true grasp force of the beyond-capacity cases (default 150)")
      ->check(CLI::Range(1.0, 1e4));
  bench_faults->add_flag("--push-limit", faults.push_limit,
                         "search the largest recovered push per direction instead");
  bench_faults->add_flag("--overwrite", faults.overwrite, "replace a non-empty --out folder");

  aimpc::apps::RunCommandOptions run;
  auto* run_cmd = app.add_subcommand("run", "Run one closed-loop scenario in MuJoCo");
  run_cmd->add_option("--scenario", run.scenario, "NAME (config/scenarios/NAME.yaml) or FILE")
      ->required();
  run_cmd->add_option("--profile", run.profile, "sim | hardware")
      ->check(CLI::IsMember({"sim", "hardware"}));
  run_cmd->add_option("--mode", run.mode, "sync | realtime")
      ->check(CLI::IsMember({"sync", "realtime"}));
  run_cmd->add_option("--seed", run.seed, "random seed of the sensor noise");
  run_cmd->add_option("--duration", run.duration, "simulated time [s], overrides the scenario")
      ->check(kFinite)
      ->check(CLI::Range(1e-3, 3600.0));
  run_cmd->add_option("--mpc-config", run.mpc_config, "MPC settings (default config/mpc.yaml)");
  run_cmd->add_option("--controller", run.controller,
                      "interaction controller: none | pd | miac | mrac | FILE");
  run_cmd->add_option("--robot", run.robot,
                      "robot description: NAME (models/robots/NAME.yaml) or FILE; default: the "
                      "scenario's robot");
  run_cmd
      ->add_option("--scene-file", run.scene_file,
                   "truth scene MJCF, any file (overrides the scenario's scene:)")
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out, "output folder (made when the run ends; must not exist)")
      ->required();
  run_cmd->add_flag("--overwrite", run.overwrite,
                    "replace an existing output folder (once the new one is complete)");
  run_cmd->add_flag("--quiet", run.quiet, "no progress line on the terminal");
  run_cmd->add_option("--video", run.video,
                      "also render the run headless into this MP4 (H.264; needs ffmpeg)");
  run_cmd->add_option("--video-fps", run.video_fps, "video frames per second of simulated time")
      ->check(kFinite)
      ->check(CLI::Range(1.0, 240.0));
  run_cmd->add_option("--video-size", run.video_size, "video frame size WxH [px], even");
  run_cmd->add_option("--set", run.sets,
                      "scenario key over the file, KEY.PATH=VALUE (repeatable), e.g. "
                      "door.position_weight=1e3");

  aimpc::apps::ViewOptions view;
  auto* view_cmd = app.add_subcommand(
      "view", "Run a scenario's closed loop live in a window (mouse camera, pause, push)");
  view_cmd->add_option("--scenario", view.run.scenario, "NAME or FILE")->required();
  view_cmd->add_option("--controller", view.run.controller, "none | pd | miac | mrac | FILE");
  view_cmd->add_option("--profile", view.run.profile, "sim | hardware")
      ->check(CLI::IsMember({"sim", "hardware"}));
  view_cmd->add_option("--robot", view.run.robot, "robot description NAME or FILE");
  view_cmd->add_option("--seed", view.run.seed, "random seed of the sensor noise");
  view_cmd->add_option("--duration", view.run.duration, "simulated time [s]")
      ->check(kFinite)
      ->check(CLI::Range(1e-3, 3600.0));
  view_cmd->add_option("--set", view.run.sets, "scenario key over the file, KEY.PATH=VALUE");
  view_cmd->add_option("--max-time", view.max_time, "[s] simulated; end there (0 = never)")
      ->check(kFinite)
      ->check(CLI::Range(0.0, 3600.0));

  aimpc::apps::ReplayOptions replay;
  auto* replay_cmd = app.add_subcommand(
      "replay", "Play an earlier run back from its log (no simulation) into an MP4 or a window");
  replay_cmd->add_option("RUN_DIR", replay.run_dir, "the run's output folder")->required();
  replay_cmd->add_option("--video", replay.video, "write this MP4");
  replay_cmd->add_flag("--view", replay.view, "show it in a window");
  replay_cmd->add_option("--video-fps", replay.video_fps, "frames per second of the run's time")
      ->check(kFinite)
      ->check(CLI::Range(1.0, 240.0));
  replay_cmd->add_option("--video-size", replay.video_size, "WxH [px], even");
  replay_cmd->add_option("--max-time", replay.max_time, "[s] of the run to play (0 = all)")
      ->check(kFinite)
      ->check(CLI::Range(0.0, 1e6));

  run_cmd->footer(shipped_footer);
  view_cmd->footer(shipped_footer);
  std::string plot_dir;
  auto* plot_cmd = app.add_subcommand("plot", "Draw one run's figures into its folder");
  plot_cmd->add_option("RUN_DIR", plot_dir, "an `aimpc run --out` folder")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (list_cmd->parsed()) {
      if (scenarios.empty()) throw std::runtime_error("no shipped scenarios found");
      for (const auto& [title, list] :
           {std::pair{"scenarios", &scenarios}, std::pair{"controllers", &controllers},
            std::pair{"robots", &robots}}) {
        fmt::print("{}:\n", title);
        for (const auto& [name, text] : *list)
          fmt::print("  {:<12} {}\n", name, text);
      }
      return 0;
    }
    if (run_cmd->parsed()) return aimpc::apps::runCommand(run);
    if (view_cmd->parsed()) return aimpc::apps::viewCommand(view);
    if (replay_cmd->parsed()) return aimpc::apps::replayCommand(replay);
    if (plot_cmd->parsed()) return aimpc::apps::plotCommand(plot_dir);
    if (bench_paper->parsed()) return aimpc::apps::benchPaper(paper);
    if (bench_faults->parsed()) return aimpc::apps::benchFaults(faults);
    if (bench_dyn->parsed()) fmt::print("{}\n", aimpc::apps::benchDynamics(dyn));
    if (bench_mpc->parsed()) fmt::print("{}\n", aimpc::apps::benchMpc(mpc));
  } catch (const std::exception& e) {
    fmt::print(stderr, "aimpc: error: {}\n", e.what());
    return 2;
  }
  return 0;
}
