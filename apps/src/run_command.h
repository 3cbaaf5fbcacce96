// `aimpc run`: one closed-loop scenario in MuJoCo (sim/episode.h). Writes
// DIR/effective_config.yaml, DIR/log.csv, DIR/timing.csv and DIR/summary.json, atomically: into
// a staging folder beside DIR that is renamed to DIR at the end (output.h), also when the run
// failed or was stopped by SIGINT/SIGTERM (stop_signal.h; the summary then has
// "interrupted": true). Every write is checked.
// Returns the exit code: 0 success; 1 task failure (fall, fault) or a file that could not be
// written; 2 bad input or setup (nothing written: no DIR); 130 / 143 stopped by SIGINT / SIGTERM.
#pragma once

#include <string>
#include <vector>

#include "aimpc/sim/episode.h"
#include "aimpc/viz/run_video.h"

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
  // The truth scene MJCF, any file (sim::RunOptions::truth_model): overrides the scenario's
  // `scene:` and the robot's truth model ("" = those).
  std::string scene_file;
  std::string out;         // output folder (must not exist, or be empty, unless overwrite)
  bool overwrite = false;  // replace an existing `out` (when the new output is complete)
  // scenario keys set over the file, "key.path=value" (config::loadYamlFile with assignments)
  std::vector<std::string> sets;
  // --video FILE.mp4: the run rendered headless at video_fps frames per simulated second
  // (viz/run_video.h); "" = none. video_size "WxH" [px].
  std::string video;
  double video_fps = 30.0;
  std::string video_size = "640x480";
  // No progress line (it is printed on stderr only when stderr is a terminal).
  bool quiet = false;
};

// "WxH" [px] -> width, height; throws std::invalid_argument naming the text (each side even, in
// [16, 4096]).
void parseVideoSize(const std::string& text, int& width, int& height);

int runCommand(const RunCommandOptions& options);

// The pieces of runCommand, shared with `aimpc bench paper`:
// the run options and the effective configuration text of `options`; the truth world is built
// once (and thrown away), so that a scene that does not load and a bad `door.scene:` override
// fail here, before any output. Throws on bad input, naming the file, line and key path.
void prepareRun(const RunCommandOptions& options, sim::RunOptions& run, std::string& effective);
// One run writing dir/effective_config.yaml, log.csv, timing.csv, summary.json (`dir` is made
// when missing; the caller owns it: a staging folder). Every file is flushed, fsynced and
// checked. Returns the exit code: 0 success; 1 task failure, interrupted run, or a file of the
// run that could not be written (`error` names it and the reason; summary.fault says it too);
// 2 nothing ran: the folder or effective_config.yaml could not be written, or bad options
// (`error` set). Messages name `shown_dir` in place of `dir` when given (the folder `dir`
// becomes).
// video: also render the run into this MP4 (null = no video); a video that fails is an error
// (exit 1) that leaves the run's files in place.
int runToFolder(const sim::RunOptions& run, const std::string& effective, const std::string& dir,
                sim::RunSummary& summary, std::string& error, const std::string& shown_dir = "",
                const viz::VideoSettings* video = nullptr);

}  // namespace aimpc::apps
