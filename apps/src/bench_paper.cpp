#include "bench_paper.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "aimpc/config/mpc_settings.h"
#include "aimpc/config/scenario.h"
#include "aimpc/sim/statistics.h"
#include "job_pool.h"
#include "output.h"
#include "paper_targets.h"
#include "python_script.h"
#include "run_command.h"
#include "stop_signal.h"

namespace aimpc::apps {
namespace {

using Clock = std::chrono::steady_clock;
using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

struct Job {
  RunCommandOptions command;
  std::string variant;  // "ours", "paper_like" or "ablation"
  double weight = 0.0;  // ablation: the EE position weight [1/m^2]
  std::string guide;    // ablation: "on", "off" or "n/a" (the lift has none)
  sim::RunOptions run;
  std::string effective;
  sim::RunSummary summary;
  int code = -1;  // -1: not run (stopped before it started)
  std::string error;
  double wall = 0.0;  // [s]
};

// Every occurrence of `from` in `text` replaced by `to`.
std::string replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); !from.empty() && at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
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

bool ran(const Job& j) {
  return j.code >= 0;
}

std::string failure(const Job& j) {
  if (!ran(j)) return "NOT RUN";
  if (j.code == 2) return "ERROR";
  if (j.summary.interrupted) return "STOPPED";
  if (j.summary.frame_contact) return "FRAME";
  if (j.summary.fell) return "FELL";
  return j.summary.succeeded() ? "" : "FAULT";
}

bool isDoor(const Job& j) {
  return j.run.scenario.task == sim::TaskType::kDoor;
}

RunMetrics metrics(const Job& j) {
  RunMetrics m;
  m.succeeded = j.code == 0;
  m.failure = failure(j);
  m.door_rmse_deg = j.summary.door_rmse_estimated_deg;
  m.door_final_deg = j.summary.door_final_error_estimated_deg;
  m.door_max_angle_deg = j.summary.door_max_angle_deg;
  m.lift_rmse_m = j.summary.lift_rmse;
  m.lift_final_m = j.summary.lift_final_error;
  return m;
}

// The scenario's task section ("door", "lift", ...), where its position weight lives.
std::string taskSection(const std::string& scenario) {
  return config::loadYamlFile(config::scenarioPath(scenario)).root().string("task");
}

// folder: the run's folder relative to the bench's output folder.
Job job(const std::string& variant, const std::string& scenario, const std::string& controller,
        const std::string& profile, unsigned seed, const fs::path& folder) {
  Job j;
  j.variant = variant;
  j.command.scenario = scenario;
  j.command.profile = profile;
  j.command.controller = controller;
  j.command.seed = seed;
  j.command.out = folder.string();
  return j;
}

std::string weightText(double w) {
  return fmt::format("1e{}", std::lround(std::log10(w)));
}

std::vector<Job> makeJobs(const BenchPaperOptions& o) {
  std::vector<Job> jobs;
  std::vector<std::string> variants{"ours"};
  if (o.paper_like) variants.push_back("paper_like");
  for (const std::string& v : variants)
    for (const std::string& p : o.profiles)
      for (const std::string& s : o.scenarios)
        for (const std::string& c : o.controllers)
          // `sim` has no noise: every seed gives the same run, so it runs once
          for (int i = 0; i < (p == "sim" ? 1 : o.seeds); ++i) {
            const unsigned seed = o.seed + static_cast<unsigned>(i);
            // the first seed's run keeps the plain name (the figures read it)
            const std::string name =
                s + "_" + c + "_" + p + (i == 0 ? "" : fmt::format("_seed{}", seed));
            const fs::path dir = v == "ours" ? fs::path() : fs::path("paperlike");
            Job j = job(v, s, c, p, seed, dir / name);
            if (v == "paper_like")
              j.command.sets.push_back(
                  fmt::format("{}.position_weight={}", taskSection(s), o.paper_like_weight));
            jobs.push_back(std::move(j));
          }
  if (!o.ablation) return jobs;
  for (const std::string& p : o.profiles)
    for (const std::string& s : o.scenarios) {
      const std::string section = taskSection(s);
      const std::vector<std::string> guides = section == "door"
                                                  ? std::vector<std::string>{"on", "off"}
                                                  : std::vector<std::string>{"n/a"};
      for (const char* c : {"none", "pd", "miac", "mrac"})
        for (const double w : o.ablation_weights)
          for (const std::string& g : guides) {
            const std::string name = fmt::format("{}_{}_{}_w{}{}", s, c, p, weightText(w),
                                                 g == "n/a" ? "" : "_guide" + g);
            Job j = job("ablation", s, c, p, o.seed, fs::path("ablation") / name);
            j.weight = w;
            j.guide = g;
            j.command.sets.push_back(fmt::format("{}.position_weight={}", section, w));
            if (g == "off")
              for (const char* k : {"guide_mass", "guide_stiffness", "guide_damping"})
                j.command.sets.push_back(fmt::format("interaction.{}=0", k));
            jobs.push_back(std::move(j));
          }
    }
  return jobs;
}

// Every job into base/<its folder> (messages name shown/<its folder>); after a stop signal no
// job starts and the running ones end at their next tick.
void runAll(std::vector<Job>& jobs, int requested, const fs::path& base, const fs::path& shown,
            bool videos) {
  fmt::print("aimpc bench paper: {} runs, {} at a time\n", jobs.size(),
             workerCount(requested, jobs.size()));
  std::fflush(stdout);
  size_t done = 0;
  const auto start = Clock::now();
  const auto work = [&](size_t i) {
    Job& j = jobs[i];
    const auto t0 = Clock::now();
    j.run.stop_requested = &stopRequested();
    viz::VideoSettings video;
    video.path = (base / j.command.out / "video.mp4").string();
    j.code = runToFolder(j.run, j.effective, (base / j.command.out).string(), j.summary, j.error,
                         (shown / j.command.out).string(), videos ? &video : nullptr);
    j.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const auto report = [&](size_t i) {
    const Job& j = jobs[i];
    ++done;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const double left = elapsed / done * (jobs.size() - done);
    const sim::RunSummary& s = j.summary;
    const std::string metric =
        isDoor(j) ? fmt::format("door RMSE {:.2f} deg, final {:.2f} deg", s.door_rmse_estimated_deg,
                                s.door_final_error_estimated_deg)
                  : fmt::format("height RMSE {:.1f} mm, final {:.1f} mm", 1e3 * s.lift_rmse,
                                1e3 * s.lift_final_error);
    fmt::print("[{:3}/{}] {}: {} ({}), {:.1f} s; about {:.0f} s left{}\n", done, jobs.size(),
               j.command.out,
               j.code == 0   ? "success"
               : j.code == 2 ? "ERROR"
                             : (s.interrupted ? "STOPPED" : "FAILED"),
               metric, j.wall, left,
               j.code == 2 ? " - " + j.error : (s.fault.empty() ? "" : " - " + s.fault));
    std::fflush(stdout);
  };
  runParallel(jobs.size(), requested, work, report, &stopRequested());
}

// ---- tables ----

using Cell = std::vector<const Job*>;
using Metric = double (*)(const sim::RunSummary&);

double median(const Cell& c, Metric m) {
  std::vector<double> v;
  for (const Job* j : c)
    v.push_back(m(j->summary));
  return sim::percentile(std::move(v), 0.5);
}
double worst(const Cell& c, Metric m) {
  double w = -INFINITY;
  for (const Job* j : c)
    w = std::max(w, m(j->summary));
  return w;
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

double doorRmseEst(const sim::RunSummary& s) {
  return s.door_rmse_estimated_deg;
}
double doorRmseTrue(const sim::RunSummary& s) {
  return s.door_rmse_true_deg;
}
double doorFinalEst(const sim::RunSummary& s) {
  return s.door_final_error_estimated_deg;
}
double doorFinalTrue(const sim::RunSummary& s) {
  return s.door_final_error_true_deg;
}
double liftRmse(const sim::RunSummary& s) {
  return s.lift_rmse;
}
double liftFinal(const sim::RunSummary& s) {
  return s.lift_final_error;
}

// "RMSE / final" as medians over the seeds, and the worst RMSE when there are several.
std::string cellText(const Cell* c, Metric rmse, Metric final_error, double scale,
                     const char* format) {
  if (!c) return "-";
  std::string t =
      fmt::format(fmt::runtime(format), scale * median(*c, rmse), scale * median(*c, final_error));
  if (c->size() > 1) t += fmt::format(" (worst {:.2f})", scale * worst(*c, rmse));
  return t + failures(*c);
}

struct Index {
  std::map<std::string, Cell> cells;
  const Cell* operator()(const std::string& v, const std::string& s, const std::string& c,
                         const std::string& p) const {
    const auto it = cells.find(cellKey(v, s, c, p));
    return it == cells.end() ? nullptr : &it->second;
  }
};

std::string resultsTable(const Index& find, const BenchPaperOptions& o, const std::string& v) {
  std::string t;
  for (const std::string& p : o.profiles) {
    t += fmt::format(
        "\n### Profile `{}`\n\n| controller | light door (est.) | light door (true) | heavy door "
        "(est.) | heavy door (true) | paper hw light | paper hw heavy | lift height [mm] |\n"
        "|---|---|---|---|---|---|---|---|\n",
        p);
    for (const std::string& c : o.controllers) {
      const auto paper = paperTable().find(c);
      const bool known = paper != paperTable().end();
      const Cell *light = find(v, "door_light", c, p), *heavy = find(v, "door_heavy", c, p);
      t += fmt::format(
          "| {} | {} | {} | {} | {} | {} | {} | {} |\n", upper(c),
          cellText(light, doorRmseEst, doorFinalEst, 1.0, "{:.2f} / {:.2f}"),
          cellText(light, doorRmseTrue, doorFinalTrue, 1.0, "{:.2f} / {:.2f}"),
          cellText(heavy, doorRmseEst, doorFinalEst, 1.0, "{:.2f} / {:.2f}"),
          cellText(heavy, doorRmseTrue, doorFinalTrue, 1.0, "{:.2f} / {:.2f}"),
          known
              ? fmt::format("{:.1f} / {:.2f}", paper->second.light_rmse, paper->second.light_final)
              : "-",
          known
              ? fmt::format("{:.1f} / {:.2f}", paper->second.heavy_rmse, paper->second.heavy_final)
              : "-",
          cellText(find(v, "lift", c, p), liftRmse, liftFinal, 1e3, "{:.1f} / {:.1f}"));
    }
  }
  return t;
}

// One row per ablation run: RMSE / final of its task, or the failure with its time.
std::string ablationTable(const std::vector<Job>& jobs) {
  std::string t =
      "\n## Ablation\n\nOne seed per cell. Door: RMSE / final error [deg], desired vs estimated "
      "angle; lift: grasp-point height RMSE / final error [mm]. A failed run shows its fault.\n\n"
      "| scenario | profile | guide | controller | EE weight 1e3 | 1e4 | 1e5 |\n"
      "|---|---|---|---|---|---|---|\n";
  std::map<std::string, std::map<double, const Job*>> rows;
  std::vector<std::string> order;
  for (const Job& j : jobs) {
    if (j.variant != "ablation" || !ran(j)) continue;
    const std::string row = fmt::format("| {} | {} | {} | {} |", j.command.scenario,
                                        j.command.profile, j.guide, j.command.controller);
    if (!rows.count(row)) order.push_back(row);
    rows[row][j.weight] = &j;
  }
  for (const std::string& row : order) {
    t += row;
    for (const auto& [w, j] : rows[row]) {
      const sim::RunSummary& s = j->summary;
      if (j->code != 0)
        t += fmt::format(" {} |", j->code == 2 ? "ERROR" : s.fault.substr(0, 40));
      else if (isDoor(*j))
        t += fmt::format(" {:.2f} / {:.2f} |", s.door_rmse_estimated_deg,
                         s.door_final_error_estimated_deg);
      else
        t += fmt::format(" {:.1f} / {:.1f} |", 1e3 * s.lift_rmse, 1e3 * s.lift_final_error);
    }
    t += "\n";
  }
  return t;
}

Json runJson(const Job& j) {
  const sim::RunSummary& s = j.summary;
  Json r;
  r["variant"] = j.variant;
  r["scenario"] = j.command.scenario;
  r["controller"] = j.command.controller;
  r["profile"] = j.command.profile;
  r["seed"] = j.command.seed;
  r["position_weight"] = j.variant == "ablation" ? j.weight : j.run.scenario.ee_position_weight;
  r["guide"] = j.variant == "ablation" ? j.guide : "on";
  r["folder"] = fs::path(j.command.out).filename().string();
  r["exit_code"] = j.code;
  r["failure"] = failure(j);
  // the metrics that apply to the run, as in its own summary.json
  const sim::ApplicableMetrics a = sim::applicableMetrics(j.run, s);
  r["max_tilt_deg"] = s.max_tilt_deg;
  if (a.door) {
    r["door_rmse_estimated_deg"] = s.door_rmse_estimated_deg;
    r["door_rmse_true_deg"] = s.door_rmse_true_deg;
    r["door_final_error_estimated_deg"] = s.door_final_error_estimated_deg;
    r["door_final_error_true_deg"] = s.door_final_error_true_deg;
    r["door_max_angle_deg"] = s.door_max_angle_deg;
  }
  if (a.lift) {
    r["lift_rmse_m"] = s.lift_rmse;
    r["lift_final_error_m"] = s.lift_final_error;
  }
  if (a.grasp_force) r["grasp_force_mean_n"] = s.grasp_force_mean;
  r["mpc_p50_ms"] = s.solve_ms_p50;
  r["mpc_p99_ms"] = s.solve_ms_p99;
  r["mpc_max_ms"] = s.solve_ms_max;
  r["mpc_updates"] = s.mpc_updates;
  r["mpc_overruns"] = s.overruns;
  r["wall_s"] = j.wall;
  return r;
}

std::string dump(const Json& j) {
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

// scripts/NAME.py DIR (python_script.h); messages name `shown` for DIR and call what the
// script makes `what` ("the figures of DIR were", "report.html of DIR was"). A stop signal
// ends it.
void plot(const std::string& name, const std::string& dir, const std::string& shown,
          const std::string& what) {
  const std::string made = fmt::format(fmt::runtime(what), shown);
  const ScriptResult r = runScript(name, {dir});
  if (r.stopped)
    fmt::print(stderr, "aimpc bench paper: stopped; {} not made\n", made);
  else if (!r.ok())
    fmt::print(stderr,
               "aimpc bench paper: {} not made ({} {} failed{}); the tables and runs are "
               "written\n",
               made, r.python, r.script, r.start_error.empty() ? "" : ": " + r.start_error);
}

}  // namespace

int benchPaper(const BenchPaperOptions& o) {
  installStopHandlers();
  if (o.seeds < 1) {
    fmt::print(stderr, "aimpc bench paper: --seeds must be >= 1, got {}\n", o.seeds);
    return 2;
  }
  std::vector<Job> jobs;
  try {  // every input checked before the first run
    jobs = makeJobs(o);
    for (Job& j : jobs)
      prepareRun(j.command, j.run, j.effective);
  } catch (const std::exception& e) {
    fmt::print(stderr, "aimpc bench paper: {}\n", e.what());
    return 2;
  }
  if (stopRequested()) return stopExitCode();  // before anything was written
  std::optional<OutputFolder> folder;
  try {
    folder.emplace(o.out, o.overwrite);
  } catch (const SetupError& e) {
    fmt::print(stderr, "aimpc bench paper: {}\n", e.what());
    return 2;
  }
  const fs::path& base = folder->staging();
  const std::string shown = folder->path().string();
  fmt::print("aimpc bench paper: into {}\n", shown);
  runAll(jobs, o.jobs, base, folder->path(), o.videos);
  const size_t not_run =
      std::count_if(jobs.begin(), jobs.end(), [](const Job& j) { return !ran(j); });

  Index find;
  Cells cells;
  for (const Job& j : jobs) {
    if (j.variant == "ablation" || !ran(j)) continue;
    const std::string k =
        cellKey(j.variant, j.command.scenario, j.command.controller, j.command.profile);
    find.cells[k].push_back(&j);
    cells[k].push_back(metrics(j));
  }
  const std::vector<Target> targets = paperTargets(cells, o.profiles, o.scenarios);

  std::string table = fmt::format(
      "# aimpc bench paper\n\nDoor-angle error [deg] as RMSE / final error (target minus angle "
      "at the end), desired vs EKF-estimated angle (as the paper's Table I) and desired vs true "
      "angle; the paper's hardware numbers beside. Lift: grasp-point height error [mm], RMSE / "
      "final. FELL, FRAME (door-frame contact) and FAULT mark a failed run. With several seeds "
      "a cell gives the medians over the seeds and the worst RMSE; `sim` has no noise and runs "
      "once. The targets are judged on the worst seed.\n{}\n## Ours (the shipped scenarios)\n{}",
      stopRequested()
          ? fmt::format("\n**Stopped by a signal**: STOPPED marks a run cut short; {} of {} runs "
                        "did not start and are left out.\n",
                        not_run, jobs.size())
          : "",
      resultsTable(find, o, "ours"));
  if (o.paper_like)
    table += fmt::format(
        "\n## Paper-like (end-effector position weight {:g} instead of the scenarios' 1e5)\n{}",
        o.paper_like_weight, resultsTable(find, o, "paper_like"));
  table +=
      "\n## MPC update times\n\nPer run: wall time of the MPC updates [ms] and the updates "
      "slower than the MPC period (`overruns`), measured inside the runs.\n\n| run | updates | "
      "p50 | p99 | max | overruns |\n|---|---|---|---|---|---|\n";
  for (const Job& j : jobs)
    if (j.variant != "ablation" && ran(j))
      table += fmt::format("| {}{} | {} | {:.2f} | {:.2f} | {:.2f} | {} |\n",
                           j.variant == "ours" ? "" : "paperlike/",
                           fs::path(j.command.out).filename().string(), j.summary.mpc_updates,
                           j.summary.solve_ms_p50, j.summary.solve_ms_p99, j.summary.solve_ms_max,
                           j.summary.overruns);
  bool all_pass = true;
  table += "\n## Targets (judged on the worst seed)\n\n| target | met | detail |\n|---|---|---|\n";
  for (const Target& t : targets) {
    all_pass = all_pass && t.pass;
    table += fmt::format("| {} | {} | {} |\n", replace(t.name, "|", "\\|"),  // |x| in a cell
                         t.pass ? "yes" : "**no**", replace(t.detail, "|", "\\|"));
  }
  if (o.ablation) table += ablationTable(jobs);

  Json summary, ablation = Json::array();
  summary["runs"] = Json::array();
  for (const Job& j : jobs)
    if (ran(j)) (j.variant == "ablation" ? ablation : summary["runs"]).push_back(runJson(j));
  summary["targets"] = Json::array();
  for (const Target& t : targets)
    summary["targets"].push_back({{"target", t.name}, {"met", t.pass}, {"detail", t.detail}});
  summary["all_targets_met"] = all_pass;
  summary["interrupted"] = stopRequested().load();
  summary["runs_not_started"] = not_run;

  std::string error;  // the files that could not be written
  const auto write = [&](const std::string& name, const std::string& text) {
    try {
      writeTextFile(base / name, text);
    } catch (const WriteError& e) {
      error += (error.empty() ? "" : "; ") + std::string(e.what());
    }
  };
  write("table.md", table);
  write("summary.json", dump(summary));
  if (o.ablation) write("ablation.json", dump(ablation));
  for (const Job& j : jobs)  // a run whose files were not all written
    if (j.code == 1 && !j.error.empty()) error += (error.empty() ? "" : "; ") + j.error;

  fmt::print("\n{}", table);
  std::fflush(stdout);
  const auto figures = [&](const std::string& name, const std::string& sub,
                           const std::string& what) {
    if (stopRequested()) return;
    const auto in = [&](const fs::path& dir) { return (sub.empty() ? dir : dir / sub).string(); };
    plot(name, in(base), in(folder->path()), what);
  };
  if (o.plots) {
    figures("plot_paper", "", "the figures of {} were");
    if (o.paper_like) figures("plot_paper", "paperlike", "the figures of {} were");
    if (o.ablation) figures("plot_ablation", "", "the figures of {} were");
  }
  // report.html: the tables, targets, figures and videos of the folder (scripts/report.py)
  figures("report", "", "report.html of {} was");
  try {
    folder->commit();
  } catch (const WriteError& e) {
    error += (error.empty() ? "" : "; ") + std::string(e.what());
  }
  if (!error.empty()) {
    fmt::print(stderr, "aimpc bench paper: {}\n", replace(error, base.string(), shown));
    return 1;
  }
  if (stopRequested()) {
    fmt::print(stderr, "aimpc bench paper: stopped by a signal; what ran is in {}\n", shown);
    return stopExitCode();
  }
  return all_pass ? 0 : 1;
}

}  // namespace aimpc::apps
