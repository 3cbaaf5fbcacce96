// `aimpc view` and `aimpc replay` (issue 13).
//   view:   the closed loop of a scenario in the live viewer (viz/viewer.h), paced to real time
//           times the viewer's speed; the mouse push acts in the world
//           (World::setPerturbation), never known to the controller; backspace starts it again.
//           Nothing is written. --max-time ends it after that much simulated time (for tests).
//   replay: an earlier run played back kinematically from RUN_DIR/log.csv (the true state and
//           door angle of every row; no simulation) in the world that RUN_DIR/effective_config.yaml
//           rebuilds, into an MP4 (--video) or the viewer (--view), at video_fps rows per second.
// Both return 0, or 2 with a message for bad input (no display, a folder that is not a run).
#pragma once

#include <string>

#include "run_command.h"

namespace aimpc::apps {

struct ViewOptions {
  RunCommandOptions run;  // scenario, controller, profile, seed, duration, --set (no --out)
  double max_time = 0.0;  // [s] simulated; 0 = until the window is closed
};
int viewCommand(const ViewOptions& options);

struct ReplayOptions {
  std::string run_dir;
  std::string video;  // MP4 path ("" = none)
  double video_fps = 30.0;
  std::string video_size = "640x480";
  bool view = false;
  double max_time = 0.0;  // [s] of the log to show in the viewer, 0 = all
};
int replayCommand(const ReplayOptions& options);

}  // namespace aimpc::apps
