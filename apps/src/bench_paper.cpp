#include "bench_paper.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "aimpc/config/mpc_settings.h"
#include "aimpc/config/scenario.h"
#include "run_command.h"

namespace aimpc::apps {
namespace {

using Clock = std::chrono::steady_clock;

struct Job {
  RunCommandOptions command;
  sim::RunOptions run;
  std::string effective;
  sim::RunSummary summary;
  int code = -1;
  std::string error;
  double wall = 0.0;  // [s]
};

std::string key(const std::string& scenario, const std::string& controller,
                const std::string& profile) {
  return scenario + "_" + controller + "_" + profile;
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

// The paper's Table I (hardware): door-angle RMSE / final error [deg], desired vs estimated.
struct PaperRow {
  double light_rmse, light_final, heavy_rmse, heavy_final;
};
const std::map<std::string, PaperRow>& paperTable() {
  static const std::map<std::string, PaperRow> t{{"pd", {9.5, 8.74, 19.5, 19.7}},
                                                 {"miac", {2.7, -1.64, 4.9, -1.7}},
                                                 {"mrac", {2.6, -3.9, 5.8, -3.9}}};
  return t;
}

std::string failure(const Job& j) {
  if (j.code == 2) return "ERROR";
  if (j.summary.frame_contact) return "FRAME";
  if (j.summary.fell) return "FELL";
  return j.summary.succeeded() ? "" : "FAULT";
}

// The runs of one scenario, controller and profile: one per seed.
using Cell = std::vector<const Job*>;
using Metric = double (*)(const sim::RunSummary&);

double median(const Cell& c, Metric m) {
  std::vector<double> v;
  for (const Job* j : c)
    v.push_back(m(j->summary));
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}
// The worst over seeds: the largest m, or the smallest when `smallest`.
double worst(const Cell& c, Metric m, bool smallest = false) {
  double w = smallest ? INFINITY : -INFINITY;
  for (const Job* j : c)
    w = smallest ? std::min(w, m(j->summary)) : std::max(w, m(j->summary));
  return w;
}
bool allSucceeded(const Cell& c) {
  return std::all_of(c.begin(), c.end(), [](const Job* j) { return j->code == 0; });
}
std::string failures(const Cell& c) {
  std::string f;
  int n = 0;
  for (const Job* j : c)
    if (const std::string x = failure(*j); !x.empty()) {
      f = x;
      ++n;
    }
  if (n == 0) return "";
  return c.size() == 1 ? " " + f : fmt::format(" {} ({} of {})", f, n, c.size());
}

double doorRmseEst(const sim::RunSummary& s) { return s.door_rmse_estimated_deg; }
double doorRmseTrue(const sim::RunSummary& s) { return s.door_rmse_true_deg; }
double doorFinalEst(const sim::RunSummary& s) { return s.door_final_error_estimated_deg; }
double doorFinalTrue(const sim::RunSummary& s) { return s.door_final_error_true_deg; }
double doorMaxAngle(const sim::RunSummary& s) { return s.door_max_angle_deg; }
double liftRmse(const sim::RunSummary& s) { return s.lift_rmse; }
double liftFinalAbs(const sim::RunSummary& s) { return std::abs(s.lift_final_error); }
double liftFinal(const sim::RunSummary& s) { return s.lift_final_error; }

// "RMSE / final" as medians over the seeds, and the worst RMSE when there are several.
std::string cellText(const Cell* c, Metric rmse, Metric final_error, double scale,
                     const char* format) {
  if (!c) return "-";
  std::string t = fmt::format(fmt::runtime(format), scale * median(*c, rmse),
                              scale * median(*c, final_error));
  if (c->size() > 1) t += fmt::format(" (worst {:.2f})", scale * worst(*c, rmse));
  return t + failures(*c);
}
std::string doorCell(const Cell* c, bool vs_true) {
  return vs_true ? cellText(c, doorRmseTrue, doorFinalTrue, 1.0, "{:.2f} / {:.2f}")
                 : cellText(c, doorRmseEst, doorFinalEst, 1.0, "{:.2f} / {:.2f}");
}
std::string liftCell(const Cell* c) {
  return cellText(c, liftRmse, liftFinal, 1e3, "{:.1f} / {:.1f}");
}

struct Target {
  std::string name;
  bool pass;
  std::string detail;
};

}  // namespace

int benchPaper(const BenchPaperOptions& o) {
  std::vector<Job> jobs;
  if (o.seeds < 1) {
    fmt::print(stderr, "aimpc bench paper: --seeds must be >= 1, got {}\n", o.seeds);
    return 2;
  }
  for (const std::string& profile : o.profiles)
    for (const std::string& scenario : o.scenarios)
      for (const std::string& controller : o.controllers)
        // `sim` has no noise: every seed gives the same run, so it runs once
        for (int i = 0; i < (profile == "sim" ? 1 : o.seeds); ++i) {
          Job j;
          j.command.scenario = scenario;
          j.command.profile = profile;
          j.command.controller = controller;
          j.command.seed = o.seed + static_cast<unsigned>(i);
          // the first seed's run keeps the plain name (the figures read it)
          const std::string name = key(scenario, controller, profile) +
                                   (i == 0 ? "" : fmt::format("_seed{}", j.command.seed));
          j.command.out = (std::filesystem::path(o.out) / name).string();
          jobs.push_back(std::move(j));
        }
  try {  // every input checked before the first run
    for (Job& j : jobs)
      prepareRun(j.command, j.run, j.effective);
  } catch (const std::exception& e) {
    fmt::print(stderr, "aimpc bench paper: {}\n", e.what());
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) {
    fmt::print(stderr, "aimpc bench paper: cannot create '{}': {}\n", o.out, ec.message());
    return 2;
  }
  const int workers = std::max(
      1, std::min<int>(o.jobs > 0 ? o.jobs : static_cast<int>(std::thread::hardware_concurrency()),
                       static_cast<int>(jobs.size())));
  fmt::print("aimpc bench paper: {} runs, {} at a time, into {}\n", jobs.size(), workers, o.out);
  std::fflush(stdout);
  std::atomic<size_t> next{0};
  std::mutex print;
  size_t done = 0;
  const auto start = Clock::now();
  const auto work = [&]() {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      Job& j = jobs[i];
      const auto t0 = Clock::now();
      j.code = runToFolder(j.run, j.effective, j.command.out, j.summary, j.error);
      j.wall = std::chrono::duration<double>(Clock::now() - t0).count();
      const std::lock_guard<std::mutex> lock(print);
      ++done;
      const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      const double left = elapsed / done * (jobs.size() - done);
      const sim::RunSummary& s = j.summary;
      std::string metric;
      if (j.run.scenario.task == sim::TaskType::kDoor)
        metric = fmt::format("door RMSE {:.2f} deg, final {:.2f} deg", s.door_rmse_estimated_deg,
                             s.door_final_error_estimated_deg);
      else
        metric = fmt::format("height RMSE {:.1f} mm, final {:.1f} mm", 1e3 * s.lift_rmse,
                             1e3 * s.lift_final_error);
      fmt::print("[{:2}/{}] {} {} {} seed {}: {} ({}), {:.1f} s; about {:.0f} s left{}\n", done,
                 jobs.size(), j.command.scenario, j.command.controller, j.command.profile,
                 j.command.seed,
                 j.code == 0 ? "success" : (j.code == 2 ? "ERROR" : "FAILED"), metric, j.wall, left,
                 j.code == 2 ? " - " + j.error : (s.fault.empty() ? "" : " - " + s.fault));
      std::fflush(stdout);
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w)
    pool.emplace_back(work);
  for (std::thread& t : pool)
    t.join();

  std::map<std::string, Cell> by;
  for (const Job& j : jobs)
    by[key(j.command.scenario, j.command.controller, j.command.profile)].push_back(&j);
  const auto find = [&](const std::string& s, const std::string& c,
                        const std::string& p) -> const Cell* {
    const auto it = by.find(key(s, c, p));
    return it == by.end() ? nullptr : &it->second;
  };

  // Table in the form of the paper's Table I, one block per profile.
  std::string table =
      "# aimpc bench paper\n\nDoor-angle error [deg] as RMSE / final error (target minus angle "
      "at the end), desired vs EKF-estimated angle (as the paper's Table I) and desired vs true "
      "angle; the paper's hardware numbers beside. Lift: grasp-point height error [mm], RMSE / "
      "final. FELL, FRAME (door-frame contact) and FAULT mark a failed run. With several seeds "
      "a cell gives the medians over the seeds and the worst RMSE; `sim` has no noise and runs "
      "once. The targets are judged on the worst seed.\n";
  for (const std::string& p : o.profiles) {
    table += fmt::format(
        "\n## Profile `{}`\n\n| controller | light door (est.) | light door (true) | heavy door "
        "(est.) | heavy door (true) | paper hw light | paper hw heavy | lift height [mm] |\n"
        "|---|---|---|---|---|---|---|---|\n",
        p);
    for (const std::string& c : o.controllers) {
      const auto paper = paperTable().find(c);
      const std::string pl =
          paper == paperTable().end()
              ? "-"
              : fmt::format("{:.1f} / {:.2f}", paper->second.light_rmse, paper->second.light_final);
      const std::string ph =
          paper == paperTable().end()
              ? "-"
              : fmt::format("{:.1f} / {:.2f}", paper->second.heavy_rmse, paper->second.heavy_final);
      table += fmt::format(
          "| {} | {} | {} | {} | {} | {} | {} | {} |\n", upper(c),
          doorCell(find("door_light", c, p), false), doorCell(find("door_light", c, p), true),
          doorCell(find("door_heavy", c, p), false), doorCell(find("door_heavy", c, p), true), pl,
          ph, liftCell(find("lift", c, p)));
    }
  }

  // The targets.
  std::vector<Target> targets;
  {
    bool all = true;
    std::string bad;
    for (const Job& j : jobs)
      if (j.code != 0) {
        all = false;
        bad += (bad.empty() ? "" : ", ") +
               key(j.command.scenario, j.command.controller, j.command.profile) + " " + failure(j);
      }
    targets.push_back({"no run falls or touches the frame", all, all ? "all succeeded" : bad});
  }
  // Judged on the worst seed: the PD baseline's best run against each adaptive controller's
  // worst, the largest door angle PD reached, the hardware's worst RMSE against sim.
  for (const std::string& p : o.profiles) {
    for (const char* door : {"door_light", "door_heavy"}) {
      const Cell *pd = find(door, "pd", p), *mi = find(door, "miac", p), *mr = find(door, "mrac", p);
      if (!pd || !mi || !mr) continue;
      const double rp = worst(*pd, doorRmseEst, true);
      const double bad = std::max(worst(*mi, doorRmseEst), worst(*mr, doorRmseEst));
      targets.push_back({fmt::format("{} {}: PD RMSE >= 2x MIAC's and MRAC's", door, p),
                         rp >= 2.0 * bad,
                         fmt::format("PD best {:.2f}, adaptive worst {:.2f}", rp, bad)});
      const double limit = std::string(door) == "door_light" ? 2.6 : 4.9;
      targets.push_back(
          {fmt::format("{} {}: MIAC and MRAC RMSE below the paper's {:.1f} deg", door, p, limit),
           bad < limit && allSucceeded(*mi) && allSucceeded(*mr),
           fmt::format("worst {:.2f} deg", bad)});
    }
    if (const Cell* pd = find("door_heavy", "pd", p)) {
      const double largest = worst(*pd, doorMaxAngle);
      targets.push_back({fmt::format("door_heavy {}: PD does not reach 70 deg", p),
                         largest < 70.0, fmt::format("largest angle {:.2f} deg", largest)});
    }
    const Cell *lpd = find("lift", "pd", p), *lmr = find("lift", "mrac", p);
    if (lpd && lmr) {
      const double pd_final = worst(*lpd, liftFinalAbs, true), mr_final = worst(*lmr, liftFinalAbs);
      targets.push_back({fmt::format("lift {}: PD final height error >= 3x MRAC's", p),
                         pd_final >= 3.0 * mr_final,
                         fmt::format("PD smallest {:.1f} mm, MRAC largest {:.1f} mm",
                                     1e3 * pd_final, 1e3 * mr_final)});
    }
  }
  for (const std::string& s : o.scenarios) {
    const Cell *sim = find(s, "mrac", "sim"), *hw = find(s, "mrac", "hardware");
    if (!sim || !hw || sim->empty()) continue;
    const bool door = sim->front()->run.scenario.task == sim::TaskType::kDoor;
    const Metric m = door ? doorRmseEst : liftRmse;
    const double a = median(*sim, m), b = worst(*hw, m);
    targets.push_back({fmt::format("{}: MRAC hardware RMSE within 1.5x of sim", s),
                       allSucceeded(*hw) && b <= 1.5 * a,
                       fmt::format("sim {:.4g}, hardware worst {:.4g} (median {:.4g})", a, b,
                                   median(*hw, m))});
  }
  // The runs' own MPC update times (synchronous: wall time of each update inside the loop).
  table +=
      "\n## MPC update times\n\nPer run: wall time of the MPC updates [ms] and the updates "
      "slower than the MPC period (`overruns`), measured inside the runs.\n\n| run | updates | "
      "p50 | p99 | max | overruns |\n|---|---|---|---|---|---|\n";
  for (const Job& j : jobs)
    table += fmt::format("| {} | {} | {:.2f} | {:.2f} | {:.2f} | {} |\n",
                         std::filesystem::path(j.command.out).filename().string(),
                         j.summary.mpc_updates, j.summary.solve_ms_p50, j.summary.solve_ms_p99,
                         j.summary.solve_ms_max, j.summary.overruns);
  bool all_pass = true;
  table += "\n## Targets (judged on the worst seed)\n\n| target | met | detail |\n|---|---|---|\n";
  for (const Target& t : targets) {
    all_pass = all_pass && t.pass;
    table += fmt::format("| {} | {} | {} |\n", t.name, t.pass ? "yes" : "**no**", t.detail);
  }
  std::ofstream(std::filesystem::path(o.out) / "table.md") << table;

  std::string json = "{\n  \"runs\": [\n";
  for (size_t i = 0; i < jobs.size(); ++i) {
    const Job& j = jobs[i];
    const sim::RunSummary& s = j.summary;
    json += fmt::format(
        "    {{\"scenario\": \"{}\", \"controller\": \"{}\", \"profile\": \"{}\", \"seed\": {}, "
        "\"exit_code\": "
        "{}, \"fault\": \"{}\", \"max_tilt_deg\": {:.3f}, \"door_rmse_estimated_deg\": {:.4f}, "
        "\"door_rmse_true_deg\": {:.4f}, \"door_final_error_estimated_deg\": {:.4f}, "
        "\"door_final_error_true_deg\": {:.4f}, \"door_max_angle_deg\": {:.3f}, "
        "\"lift_rmse_m\": {:.5f}, \"lift_final_error_m\": {:.5f}, \"grasp_force_mean_n\": {:.3f}, "
        "\"mpc_p50_ms\": {:.4f}, \"mpc_p99_ms\": {:.4f}, \"mpc_max_ms\": {:.4f}, "
        "\"mpc_updates\": {}, \"mpc_overruns\": {}, \"wall_s\": {:.2f}}}{}\n",
        j.command.scenario, j.command.controller, j.command.profile, j.command.seed, j.code,
        j.code == 2 ? j.error : s.fault, s.max_tilt_deg, s.door_rmse_estimated_deg,
        s.door_rmse_true_deg, s.door_final_error_estimated_deg, s.door_final_error_true_deg,
        s.door_max_angle_deg, s.lift_rmse, s.lift_final_error, s.grasp_force_mean, s.solve_ms_p50,
        s.solve_ms_p99, s.solve_ms_max, s.mpc_updates, s.overruns, j.wall,
        i + 1 < jobs.size() ? "," : "");
  }
  json += "  ],\n  \"targets\": [\n";
  for (size_t i = 0; i < targets.size(); ++i)
    json += fmt::format("    {{\"target\": \"{}\", \"met\": {}, \"detail\": \"{}\"}}{}\n",
                        targets[i].name, targets[i].pass, targets[i].detail,
                        i + 1 < targets.size() ? "," : "");
  json += fmt::format("  ],\n  \"all_targets_met\": {}\n}}\n", all_pass);
  std::ofstream(std::filesystem::path(o.out) / "summary.json") << json;

  fmt::print("\n{}", table);
  if (o.plots) {
    const std::string script = config::scriptsDirectory() + "/plot_paper.py";
    // Debian's interpreter (python3-matplotlib) before whatever python3 the PATH finds first
    const char* python =
        std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string cmd = fmt::format("{} '{}' '{}'", python, script, o.out);
    if (std::system(cmd.c_str()) != 0)
      fmt::print(stderr,
                 "aimpc bench paper: the figures were not made ({} failed); the table and "
                 "runs are written\n",
                 cmd);
  }
  return all_pass ? 0 : 1;
}

}  // namespace aimpc::apps
