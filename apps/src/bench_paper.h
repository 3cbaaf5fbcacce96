// `aimpc bench paper`: the paper's experiments (section IV) reproduced in simulation. Runs PD,
// MIAC and MRAC (config/controllers/*.yaml, one gains file per controller for every task) on
// the light door, the heavy door and the lift (config/scenarios/{door_light,door_heavy,lift}.yaml)
// in the `sim` and `hardware` profiles (`hardware` with `seeds` noise seeds, `sim` once: it has
// no noise), `jobs` runs at a time, one progress line per finished run with the time left.
// Two variants: ours (the scenarios as shipped, end-effector position weight 1e5) and, unless
// paper_like is false, the paper's baseline setting: the same runs with the end-effector
// position weight paper_like_weight (1e3: the paper gives no Q_ee; at 1e5 the MPC's own
// end-effector cost, not the interaction controller, does most of the tracking).
// With `ablation`, also controller (none, PD, MIAC, MRAC) x weight (ablation_weights) x guide
// (on, off; doors only) on every scenario and profile, one seed each.
// Writes DIR/<scenario>_<controller>_<profile>[_seed<S>]/ (as `aimpc run`; the first seed's
// folder has no suffix), DIR/paperlike/... the same, DIR/ablation/<...>_w<W>[_guide<on|off>]/,
// DIR/table.md (the paper's Table I form per variant, medians and worst over seeds, with lift
// rows and the paper's hardware numbers; the runs' MPC update times; the targets; the
// ablation), DIR/summary.json (every run's metrics and the targets of paper_targets.h, judged on
// the worst seed), DIR/ablation.json, and the figures DIR/fig3..fig6*.png,
// DIR/paperlike/fig*.png (scripts/plot_paper.py) and DIR/fig_ablation.png
// (scripts/plot_ablation.py), through python3-matplotlib, run without a shell.
// DIR is written as `aimpc run` writes its folder (output.h): into a staging folder beside it,
// renamed to DIR at the end; the lock DIR.lock keeps a second writer out; an existing DIR is
// replaced only with `overwrite`. SIGINT / SIGTERM stop it: the running runs end at their next
// tick (their summaries say "interrupted"), no run starts, a running plot script is ended; the
// tables and DIR/summary.json ("interrupted": true, "runs_not_started") of what ran are written.
// Exit code: 0 every target met, 1 a run failed, a target was missed or a file was not written,
// 2 bad input or setup (nothing written), 130 / 143 stopped by SIGINT / SIGTERM.
#pragma once

#include <string>
#include <vector>

namespace aimpc::apps {

struct BenchPaperOptions {
  std::string out = "results/paper";  // must not exist, or be empty, unless overwrite
  bool overwrite = false;             // replace an existing `out` when the new one is complete
  int jobs = 0;                       // 0 = one per hardware thread
  std::vector<std::string> profiles{"sim", "hardware"};
  std::vector<std::string> scenarios{"door_light", "door_heavy", "lift"};
  std::vector<std::string> controllers{"pd", "miac", "mrac"};
  unsigned seed = 1;  // the first seed of the sensor noise
  int seeds = 5;      // hardware runs per cell: seeds seed .. seed + seeds - 1 (sim runs once)
  bool plots = true;
  // Each run also renders <run folder>/video.mp4 (viz/run_video.h, 640x480, 30 frames/s), which
  // report.html shows.
  bool videos = false;
  bool paper_like = true;
  double paper_like_weight = 1e3;  // [1/m^2]
  bool ablation = false;
  std::vector<double> ablation_weights{1e3, 1e4, 1e5};  // [1/m^2]
};

int benchPaper(const BenchPaperOptions& options);

}  // namespace aimpc::apps
