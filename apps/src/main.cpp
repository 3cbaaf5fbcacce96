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
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "bench_dynamics.h"
#include "bench_faults.h"
#include "bench_mpc.h"
#include "bench_paper.h"
#include "plot_command.h"
#include "run_command.h"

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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"aimpc: adaptive interaction MPC for mobile manipulators"};
  app.require_subcommand(1);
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
  run_cmd->add_option("--set", run.sets,
                      "scenario key over the file, KEY.PATH=VALUE (repeatable), e.g. "
                      "door.position_weight=1e3");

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
    if (run_cmd->parsed()) return aimpc::apps::runCommand(run);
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
