// `aimpc plot RUN_DIR`: one run's figure set (scripts/plot_run.py, through python_script.h) drawn
// into RUN_DIR: states, torques, forces, estimates, the door angle or the grasp-point height, and
// the MPC update times from timing.csv. Column names as in docs/log-format.md.
// Returns the exit code: 0 the figures were written; 2 bad input or setup, with the reason on
// stderr (RUN_DIR missing or not a folder, no RUN_DIR/log.csv, python3 or matplotlib missing, the
// scripts folder not found); 1 the script failed otherwise; 130 / 143 stopped by a signal.
#pragma once

#include <string>

namespace aimpc::apps {

int plotCommand(const std::string& run_dir);

}  // namespace aimpc::apps
