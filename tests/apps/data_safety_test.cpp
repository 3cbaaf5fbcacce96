// The safety of what `aimpc run` and `aimpc bench paper` write (apps/src/output.h,
// stop_signal.h), end to end on the real binary in subprocesses: a write that fails is an error
// naming the file, the output folder appears only when complete (staging folder renamed), an
// existing folder is replaced only with --overwrite, two writers of one folder are refused,
// SIGINT / SIGTERM end a run with a complete last log row and an interrupted summary,
// summary.json is real JSON, and scene errors come before any output.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "output.h"
#include "temp_dir.h"

#ifndef AIMPC_BINARY
#error "AIMPC_BINARY must point at the aimpc executable"
#endif
#ifndef AIMPC_CONFIG_DIR
#error "AIMPC_CONFIG_DIR must point at config/"
#endif

namespace {

namespace fs = std::filesystem;
using aimpc::testing::readFile;
using aimpc::testing::UniqueTempDir;
using Clock = std::chrono::steady_clock;

nlohmann::json readJson(const fs::path& p) {
  return nlohmann::json::parse(readFile(p));  // throws (fails the test) on a broken file
}

// A running `aimpc ARGS...` with stdout and stderr into a file.
class Aimpc {
 public:
  // before_exec runs in the child (resource limits, signal dispositions, environment).
  Aimpc(const std::vector<std::string>& args, const fs::path& output,
        const std::function<void()>& before_exec = {})
      : output_(output) {
    std::vector<std::string> argv{AIMPC_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    pid_ = fork();
    if (pid_ == 0) {
      std::FILE* f = std::fopen(output.c_str(), "w");
      if (!f) _exit(127);
      dup2(fileno(f), STDOUT_FILENO);
      dup2(fileno(f), STDERR_FILENO);
      if (before_exec) before_exec();
      std::vector<char*> c;
      for (std::string& a : argv)
        c.push_back(a.data());
      c.push_back(nullptr);
      execv(c[0], c.data());
      _exit(127);
    }
  }
  ~Aimpc() {
    if (pid_ > 0 && code_ == kRunning) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  pid_t pid() const { return pid_; }
  void signal(int s) const { kill(pid_, s); }
  // The exit code (-signal when it was killed by one); fails the test after `timeout` seconds.
  int wait(double timeout = 600.0) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout);
    int status = 0;
    while (Clock::now() < end) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
        return code_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ADD_FAILURE() << "aimpc did not end within " << timeout << " s";
    return kRunning;
  }
  std::string output() const { return readFile(output_); }

 private:
  static constexpr int kRunning = -1000;
  fs::path output_;
  pid_t pid_ = -1;
  int code_ = kRunning;
};

struct Result {
  int code;
  std::string output;
};

Result run(const UniqueTempDir& dir, const std::vector<std::string>& args,
           const std::function<void()>& before_exec = {}) {
  static int n = 0;
  Aimpc a(args, dir / ("output" + std::to_string(n++) + ".txt"), before_exec);
  const int code = a.wait();
  return {code, a.output()};
}

// Waits until `ready` holds; false after `timeout` seconds.
bool waitFor(const std::function<bool()>& ready, double timeout = 300.0) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout);
  while (Clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// The folders and files beside `out` whose names start with its name and a dot (the staging
// folder out.tmp-*, the lock out.lock, an old folder out.old-*).
std::vector<fs::path> siblings(const fs::path& out) {
  std::vector<fs::path> found;
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    if (e.path().filename().string().rfind(out.filename().string() + ".", 0) == 0)
      found.push_back(e.path());
  return found;
}

// The staging folder of `out` while a run writes it ("" when there is none).
fs::path staging(const fs::path& out) {
  for (const fs::path& p : siblings(out))
    if (p.filename().string().rfind(out.filename().string() + ".tmp-", 0) == 0) return p;
  return {};
}

// `file` in the staging folder of `out` has bytes on disk.
bool hasBytes(const fs::path& out, const std::string& file) {
  const fs::path s = staging(out);
  std::error_code ec;
  return !s.empty() && fs::file_size(s / file, ec) > 0 && !ec;
}

long fields(const std::string& line) {
  return std::count(line.begin(), line.end(), ',') + 1;
}

// The shipped scenario NAME with one piece of text replaced.
std::string scenarioVariant(const std::string& name, const std::string& from,
                            const std::string& to) {
  std::string s = readFile(fs::path(AIMPC_CONFIG_DIR) / "scenarios" / (name + ".yaml"));
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

// ---- checked writes ----

// A file on a full device: the failure names the file and the reason, from close().
TEST(DataSafety, AWriteToDevFullNamesTheFileAndTheReason) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  try {
    aimpc::apps::writeTextFile("/dev/full", std::string(200000, 'x'));
    ADD_FAILURE() << "a write to /dev/full was taken as a success";
  } catch (const aimpc::apps::WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write '/dev/full': No space left on device"),
              std::string::npos)
        << e.what();
  }
  // a short text stays in the buffer until close(): that is where it fails
  aimpc::apps::FileWriter f("/dev/full");
  f.stream() << "one row\n";
  EXPECT_THROW(f.close(), aimpc::apps::WriteError);
}

// The disk fills up during a run (a file-size limit on the process: log.csv, the biggest file,
// fails first): exit code 1, a message naming log.csv and the reason, never "success"; what was
// written is kept and its summary says the run failed and why.
TEST(DataSafety, FullDiskIsAFailureNamingTheFile) {
  const UniqueTempDir dir("full_disk");
  const fs::path out = dir / "out";
  const Result r =
      run(dir, {"run", "--scenario", "drive", "--duration", "0.5", "--out", out.string()}, [] {
        signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG instead
        const rlimit limit{64 * 1024, 64 * 1024};
        setrlimit(RLIMIT_FSIZE, &limit);
      });
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write '" + (out / "log.csv").string() + "': File too large"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("success"), std::string::npos) << r.output;
  const nlohmann::json summary = readJson(out / "summary.json");
  EXPECT_EQ(summary["success"], false);
  EXPECT_NE(summary["fault"].get<std::string>().find("log.csv"), std::string::npos) << summary;
  EXPECT_TRUE(siblings(out).empty());
}

// ---- signals ----

// SIGINT or SIGTERM during a long run: the run ends at a row boundary, the folder is in place
// with a complete last log row and a summary that says "interrupted", exit code 128 + signal.
void expectCleanStop(int sig, int code) {
  const UniqueTempDir dir(sig == SIGINT ? "sigint" : "sigterm");
  const fs::path out = dir / "out";
  Aimpc a({"run", "--scenario", "balance", "--duration", "60", "--out", out.string()},
          dir / "output.txt");
  ASSERT_TRUE(waitFor([&] { return hasBytes(out, "log.csv"); })) << a.output();
  EXPECT_FALSE(fs::exists(out)) << "the folder appears only at the end";
  a.signal(sig);
  EXPECT_EQ(a.wait(), code) << a.output();
  const nlohmann::json summary = readJson(out / "summary.json");
  EXPECT_EQ(summary["interrupted"], true) << summary;
  EXPECT_EQ(summary["success"], false) << summary;
  EXPECT_NE(summary["fault"].get<std::string>().find("interrupted at t = "), std::string::npos);
  const std::string log = readFile(out / "log.csv");
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log.back(), '\n') << "the log ends with a complete row";
  std::istringstream lines(log);
  std::string header, line, last;
  std::getline(lines, header);
  long rows = 0;
  while (std::getline(lines, line)) {
    last = line;
    ++rows;
  }
  EXPECT_GT(rows, 0);
  EXPECT_EQ(fields(last), fields(header)) << last;
  EXPECT_TRUE(fs::exists(out / "timing.csv"));
  EXPECT_TRUE(fs::exists(out / "effective_config.yaml"));
  EXPECT_TRUE(siblings(out).empty()) << "no staging folder or lock left";
}

TEST(DataSafety, SigintFlushesTheLogAndWritesAnInterruptedSummary) {
  expectCleanStop(SIGINT, 130);
}

TEST(DataSafety, SigtermFlushesTheLogAndWritesAnInterruptedSummary) {
  expectCleanStop(SIGTERM, 143);
}

// `bench paper` on SIGINT: the running run stops (its summary says so), the next one never
// starts, the bench's own table and summary of what ran are written, exit code 130.
TEST(DataSafety, SigintStopsBenchPaperRunsAndStartsNoMore) {
  const UniqueTempDir dir("bench_sigint");
  const fs::path out = dir / "out";
  Aimpc a(
      {"bench", "paper", "--scenarios", "door_light", "--controllers", "pd", "miac", "--profiles",
       "sim", "--no-paper-like", "--no-plots", "--jobs", "1", "--out", out.string()},
      dir / "output.txt");
  ASSERT_TRUE(waitFor([&] { return hasBytes(out, "door_light_pd_sim/log.csv"); })) << a.output();
  a.signal(SIGINT);
  EXPECT_EQ(a.wait(), 130) << a.output();
  const nlohmann::json run = readJson(out / "door_light_pd_sim" / "summary.json");
  EXPECT_EQ(run["interrupted"], true);
  EXPECT_FALSE(fs::exists(out / "door_light_miac_sim")) << "no run starts after the signal";
  const nlohmann::json bench = readJson(out / "summary.json");
  EXPECT_EQ(bench["interrupted"], true);
  EXPECT_EQ(bench["runs_not_started"], 1);
  ASSERT_EQ(bench["runs"].size(), 1u);
  EXPECT_EQ(bench["runs"][0]["failure"], "STOPPED");
  EXPECT_NE(readFile(out / "table.md").find("Stopped by a signal"), std::string::npos);
  EXPECT_TRUE(siblings(out).empty());
}

// `bench paper` on SIGTERM while its plot script runs (a stand-in that sleeps, through
// $AIMPC_DATA_DIR): the script is ended and waited for (no process left), the output is in
// place, exit code 143.
TEST(DataSafety, SigtermDuringBenchPaperPlotsEndsThePlotScript) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const UniqueTempDir dir("bench_plot_sigterm");
  const fs::path data = dir / "data", pid_file = dir / "plot.pid", out = dir / "out";
  fs::create_directories(data / "scripts");
  fs::create_directory_symlink(fs::canonical(AIMPC_CONFIG_DIR), data / "config");
  fs::create_directory_symlink(fs::canonical(fs::path(AIMPC_CONFIG_DIR) / ".." / "models"),
                               data / "models");
  std::ofstream(data / "scripts" / "plot_paper.py")
      << "import os, time\nopen('" << pid_file.string() << ".tmp', 'w').write(str(os.getpid()))\n"
      << "os.rename('" << pid_file.string() << ".tmp', '" << pid_file.string() << "')\n"
      << "time.sleep(600)\n";
  const std::string env = "AIMPC_DATA_DIR=" + data.string();
  Aimpc a({"bench", "paper", "--scenarios", "lift", "--controllers", "pd", "--profiles", "sim",
           "--no-paper-like", "--jobs", "1", "--out", out.string()},
          dir / "output.txt", [&] { putenv(const_cast<char*>(env.c_str())); });
  ASSERT_TRUE(waitFor([&] { return fs::exists(pid_file); })) << a.output();
  const pid_t plot = std::stoi(readFile(pid_file));
  ASSERT_EQ(kill(plot, 0), 0) << "the plot script runs";
  a.signal(SIGTERM);
  EXPECT_EQ(a.wait(), 143) << a.output();
  errno = 0;
  EXPECT_EQ(kill(plot, 0), -1) << "the plot script " << plot << " was left running";
  EXPECT_EQ(errno, ESRCH);
  EXPECT_NE(a.output().find("stopped; the figures of " + out.string() + " were not made"),
            std::string::npos)
      << a.output();
  // the runs had ended: their tables and summary were written before the figures
  EXPECT_TRUE(fs::exists(out / "lift_pd_sim" / "log.csv"));
  EXPECT_EQ(readJson(out / "summary.json")["runs"].size(), 1u);
  EXPECT_TRUE(siblings(out).empty());
}

// ---- the output folder ----

// An existing folder with files is refused (exit 2, pointing at --overwrite) and left as it
// was; an empty one is fine; --overwrite replaces it, nothing of the old one left.
TEST(DataSafety, OutOnANonEmptyFolderIsRefusedWithoutOverwrite) {
  const UniqueTempDir dir("non_empty_out");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  std::ofstream(out / "old.txt") << "an older run\n";
  const std::vector<std::string> args{"run", "--scenario", "balance",   "--duration",
                                      "0.2", "--out",      out.string()};
  Result r = run(dir, args);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("use --overwrite"), std::string::npos) << r.output;
  EXPECT_EQ(readFile(out / "old.txt"), "an older run\n");
  EXPECT_FALSE(fs::exists(out / "log.csv"));
  EXPECT_TRUE(siblings(out).empty());

  std::vector<std::string> overwrite = args;
  overwrite.push_back("--overwrite");
  r = run(dir, overwrite);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "old.txt"));
  EXPECT_EQ(readJson(out / "summary.json")["success"], true);
  EXPECT_TRUE(siblings(out).empty()) << "no old folder, staging folder or lock left";

  const fs::path empty = dir / "empty";
  fs::create_directories(empty);
  std::vector<std::string> into_empty = args;
  into_empty.back() = empty.string();
  r = run(dir, into_empty);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(empty / "summary.json"));
}

// A second run into the folder that a first one is writing is refused at once (exit 2, naming
// the first one's pid); the first one's output is not touched.
TEST(DataSafety, TwoRunsIntoOneFolderAreRefused) {
  const UniqueTempDir dir("two_runs");
  const fs::path out = dir / "out";
  Aimpc first({"run", "--scenario", "balance", "--duration", "60", "--out", out.string()},
              dir / "first.txt");
  ASSERT_TRUE(waitFor([&] { return fs::exists(staging(out)); })) << first.output();
  const Result second = run(dir, {"run", "--scenario", "drive", "--duration", "0.2", "--out",
                                  out.string(), "--overwrite"});
  EXPECT_EQ(second.code, 2) << second.output;
  EXPECT_NE(second.output.find("pid " + std::to_string(first.pid())), std::string::npos)
      << second.output;
  first.signal(SIGTERM);
  EXPECT_EQ(first.wait(), 143) << first.output();
  const nlohmann::json summary = readJson(out / "summary.json");
  EXPECT_EQ(summary["scenario"], "balance") << "the first run's output";
  EXPECT_EQ(summary["interrupted"], true);
  EXPECT_TRUE(siblings(out).empty());
}

// ---- summary.json ----

// A scenario name with quotes and a backslash: summary.json is still JSON and gives it back.
TEST(DataSafety, SummaryJsonEscapesAQuoteInTheScenarioName) {
  const UniqueTempDir dir("quote_name");
  const std::string name = R"(drive "quoted" \ name)";
  const std::string file =
      dir.write("scenario.yaml", scenarioVariant("drive", "name: drive", "name: '" + name + "'"));
  const Result r =
      run(dir, {"run", "--scenario", file, "--duration", "0.2", "--out", (dir / "out").string()});
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json summary = readJson(dir / "out" / "summary.json");
  EXPECT_EQ(summary["scenario"], name);
  EXPECT_EQ(summary["interrupted"], false);
  EXPECT_EQ(summary["success"], true);
  EXPECT_TRUE(summary["sim_warnings"].is_array());
  EXPECT_TRUE(summary["mpc_solve_ms"]["p50"].is_number());
}

// ---- validation before output ----

// A door override that the truth door cannot take (a leaf lower than the handle at 1.16 m) is
// bad input: exit 2, a message naming the scenario file, door.scene and leaf_height, and nothing
// written (no folder, staging folder or lock).
TEST(DataSafety, SceneErrorsComeBeforeAnyOutput) {
  const UniqueTempDir dir("scene_error");
  const std::string file = dir.write(
      "low_door.yaml",
      scenarioVariant("door_light", "  # scene:", "  scene:\n    leaf_height: 0.5\n  # scene:"));
  const fs::path out = dir / "out";
  const Result r = run(dir, {"run", "--scenario", file, "--out", out.string()});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("low_door.yaml: door.scene: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("leaf_height"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(siblings(out).empty());
}

}  // namespace
