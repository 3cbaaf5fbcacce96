// SIGINT and SIGTERM as a request to stop (`aimpc run`, `aimpc bench paper`): the first one sets
// stopRequested(), which every sim::RunOptions::stop_requested points at (the episode then ends
// at the next tick boundary), and remembers the signal for the exit code 128 + signal (130 for
// SIGINT, 143 for SIGTERM). The handler of that signal is reset as it runs (SA_RESETHAND): a
// second one ends the process at once.
#pragma once

#include <atomic>

namespace aimpc::apps {

// Installs the handlers of SIGINT and SIGTERM (idempotent).
void installStopHandlers();
const std::atomic<bool>& stopRequested();
// 0, or the first stop signal received (SIGINT, SIGTERM).
int stopSignal();
// 128 + stopSignal().
int stopExitCode();

}  // namespace aimpc::apps
