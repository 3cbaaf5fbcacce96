// `aimpc bench paper`: the paper's experiments (section IV) reproduced in simulation. Runs PD,
// MIAC and MRAC (config/controllers/*.yaml, one gains file per controller for every task) on
// the light door, the heavy door and the lift (config/scenarios/{door_light,door_heavy,lift}.yaml)
// in the `sim` and `hardware` profiles (`hardware` with `seeds` noise seeds, `sim` once: it has
// no noise), `jobs` runs at a time, one progress line per finished run with the time left.
// Writes DIR/<scenario>_<controller>_<profile>[_seed<S>]/ (as `aimpc run`; the first seed's
// folder has no suffix),
// DIR/table.md (the paper's Table I form, medians and worst over seeds, with lift rows and the
// paper's hardware numbers; the runs' MPC update times),
// DIR/summary.json (every run's metrics and the targets, judged on the worst seed) and the
// figures DIR/fig3..fig6*.png through scripts/plot_paper.py (python3-matplotlib).
// Exit code: 0 every target met, 1 a run failed or a target was missed, 2 bad input.
#pragma once

#include <string>
#include <vector>

namespace aimpc::apps {

struct BenchPaperOptions {
  std::string out = "results/paper";
  int jobs = 0;  // 0 = one per hardware thread
  std::vector<std::string> profiles{"sim", "hardware"};
  std::vector<std::string> scenarios{"door_light", "door_heavy", "lift"};
  std::vector<std::string> controllers{"pd", "miac", "mrac"};
  unsigned seed = 1;  // the first seed of the sensor noise
  int seeds = 5;      // hardware runs per cell: seeds seed .. seed + seeds - 1 (sim runs once)
  bool plots = true;
};

int benchPaper(const BenchPaperOptions& options);

}  // namespace aimpc::apps
