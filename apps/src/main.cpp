// aimpc: adaptive interaction MPC for mobile manipulators. Command-line entry point.
//   aimpc bench dynamics [--states N] [--repeats N] [--seed N] [--model FILE]
//   aimpc bench mpc [--problem ballbot-manipulator|ballbot-base] [--updates N] ...
// Exit codes: 0 success, 1 task failure, 2 bad input.
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "bench_dynamics.h"
#include "bench_mpc.h"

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
  bench_mpc->add_option("--problem", mpc.problem, "ballbot-manipulator | ballbot-base")
      ->check(CLI::IsMember({"ballbot-manipulator", "ballbot-base"}));
  bench_mpc->add_option("--updates", mpc.updates, "MPC updates (5 ms apart)")
      ->check(CLI::Range(10, 1000000));
  bench_mpc->add_option("--config", mpc.config, "MPC settings YAML (default config/mpc.yaml)")
      ->check(CLI::ExistingFile);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (bench_dyn->parsed()) fmt::print("{}\n", aimpc::apps::benchDynamics(dyn));
    if (bench_mpc->parsed()) fmt::print("{}\n", aimpc::apps::benchMpc(mpc));
  } catch (const std::exception& e) {
    fmt::print(stderr, "aimpc: error: {}\n", e.what());
    return 2;
  }
  return 0;
}
