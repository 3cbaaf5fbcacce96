#include "python_script.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <thread>

#include "aimpc/config/mpc_settings.h"
#include "stop_signal.h"

extern char** environ;

namespace aimpc::apps {
namespace {

using Clock = std::chrono::steady_clock;

// Waits for the child; after a stop signal it is asked to end (SIGTERM), then made to (SIGKILL
// after 5 s). Returns its wait status (-1 when it could not be waited for).
int waitForChild(pid_t pid) {
  int status = -1;
  std::optional<Clock::time_point> terminated;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return status;
    if (r < 0 && errno != EINTR) return -1;
    if (stopRequested() && !terminated) {
      kill(pid, SIGTERM);
      terminated = Clock::now();
    }
    if (terminated && Clock::now() - *terminated > std::chrono::seconds(5)) {
      kill(pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      return status;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

std::string pythonInterpreter() {
  if (const char* p = std::getenv("AIMPC_PYTHON"); p && *p) return p;
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

ScriptResult runScript(const std::string& name, const std::vector<std::string>& args) {
  ScriptResult r;
  r.python = pythonInterpreter();
  try {
    r.script = config::scriptsDirectory() + "/" + name + ".py";
  } catch (const std::exception& e) {
    r.start_error = e.what();
    return r;
  }
  if (!std::filesystem::exists(r.script)) {
    r.start_error = "no script '" + r.script + "'";
    return r;
  }
  std::vector<std::string> words{r.python, r.script};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words)
    argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid;
  if (const int e = posix_spawnp(&pid, r.python.c_str(), nullptr, nullptr, argv.data(), environ);
      e != 0) {
    r.start_error = "cannot start '" + r.python + "': " + std::strerror(e);
    return r;
  }
  const int status = waitForChild(pid);
  r.stopped = stopRequested();
  if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  return r;
}

}  // namespace aimpc::apps
