// `aimpc run`: one closed-loop scenario in MuJoCo (sim/episode.h). Writes
// DIR/effective_config.yaml, DIR/log.csv, DIR/timing.csv and DIR/summary.json.
// Returns the exit code: 0 success, 1 task failure (fall, fault), 2 bad input.
#pragma once

#include <string>
#include <vector>

#include "aimpc/sim/episode.h"

namespace aimpc::apps {

struct RunCommandOptions {
  std::string scenario;         // NAME (config/scenarios/NAME.yaml) or FILE
  std::string profile = "sim";  // sim | hardware
  std::string mode = "sync";    // sync | realtime
  unsigned seed = 1;
  double duration = -1.0;           // [s] overrides the scenario's when > 0
  std::string mpc_config;           // default config/mpc.yaml
  std::string controller = "none";  // none | pd | miac | mrac | FILE (controller YAML)
  std::string robot;                // robot description NAME (models/robots/NAME.yaml) or FILE;
                                    // "" = the scenario's robot (default ballbot)
  std::string out;                  // output folder (created)
  // scenario keys set over the file, "key.path=value" (config::loadYamlFile with assignments)
  std::vector<std::string> sets;
};

int runCommand(const RunCommandOptions& options);

// The pieces of runCommand, shared with `aimpc bench paper`:
// the run options and the effective configuration text of `options` (throws on bad input,
// naming the file, line and key path);
void prepareRun(const RunCommandOptions& options, sim::RunOptions& run, std::string& effective);
// one run writing out/effective_config.yaml, log.csv, timing.csv, summary.json; returns the
// exit code (0 success, 1 task failure, 2 bad input or I/O, with `error` set).
int runToFolder(const sim::RunOptions& run, const std::string& effective, const std::string& out,
                sim::RunSummary& summary, std::string& error);

}  // namespace aimpc::apps
