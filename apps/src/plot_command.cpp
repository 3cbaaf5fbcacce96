#include "plot_command.h"

#include <fmt/format.h>

#include <filesystem>

#include "python_script.h"
#include "stop_signal.h"

namespace aimpc::apps {

int plotCommand(const std::string& run_dir) {
  namespace fs = std::filesystem;
  const auto fail = [](int code, const std::string& why) {
    fmt::print(stderr, "aimpc plot: {}\n", why);
    return code;
  };
  std::error_code ec;
  if (!fs::exists(run_dir, ec)) return fail(2, fmt::format("no folder '{}'", run_dir));
  if (!fs::is_directory(run_dir, ec)) return fail(2, fmt::format("'{}' is not a folder", run_dir));
  if (!fs::is_regular_file(fs::path(run_dir) / "log.csv", ec))
    return fail(2,
                fmt::format("no log.csv in '{}' (an `aimpc run --out` folder has one)", run_dir));
  installStopHandlers();
  const ScriptResult r = runScript("plot_run", {run_dir});
  if (r.stopped) return stopExitCode();
  if (!r.start_error.empty())
    return fail(2, fmt::format("{} (python3 with python3-matplotlib is needed; $AIMPC_PYTHON "
                               "names another interpreter)",
                               r.start_error));
  if (r.exit_code == kScriptNoMatplotlib)
    return fail(2, fmt::format("{} has no matplotlib (Debian: apt-get install python3-matplotlib)",
                               r.python));
  if (r.exit_code != 0)
    return fail(r.exit_code == 2 ? 2 : 1, fmt::format("{} {} {} failed (exit code {})", r.python,
                                                      r.script, run_dir, r.exit_code));
  return 0;
}

}  // namespace aimpc::apps
