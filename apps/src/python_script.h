// The shipped Python scripts (scripts/*.py: the figures of `aimpc bench paper` and `aimpc plot`,
// the experiment report) run through Debian's python3 with python3-matplotlib. One way to start
// them for every command: posix_spawnp with an argument vector (never a shell, so a folder name
// is never interpreted), the script found in config::scriptsDirectory(), the caller waiting for
// it. After a stop signal (stop_signal.h) the script is asked to end (SIGTERM) and made to
// (SIGKILL 5 s later).
#pragma once

#include <string>
#include <vector>

namespace aimpc::apps {

// Exit code of a shipped script whose python has no matplotlib (the scripts check it first and
// say so on stderr).
inline constexpr int kScriptNoMatplotlib = 3;

struct ScriptResult {
  std::string python;       // the interpreter
  std::string script;       // the script's path ("" when the scripts folder was not found)
  std::string start_error;  // "" when it ran; else why it could not be started
  int exit_code = -1;       // its exit code; -1 when it did not start or ended on a signal
  bool stopped = false;     // a stop signal came while it ran (it was ended)
  bool ok() const { return start_error.empty() && exit_code == 0 && !stopped; }
};

// The interpreter: $AIMPC_PYTHON when set, else /usr/bin/python3 when it exists (Debian's, with
// python3-matplotlib), else python3 on PATH.
std::string pythonInterpreter();

// Runs scripts/NAME.py ARGS... and waits for it; its output goes to ours.
ScriptResult runScript(const std::string& name, const std::vector<std::string>& args);

}  // namespace aimpc::apps
