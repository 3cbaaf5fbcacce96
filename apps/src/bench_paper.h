// `aimpc bench paper`: the paper's experiments (section V) reproduced in simulation. Runs PD,
// MIAC and MRAC (config/controllers/*.yaml, one gains file per controller for every task) on
// the light door, the heavy door and the lift (config/scenarios/{door_light,door_heavy,lift}.yaml)
// in the `sim` and `hardware` profiles, `jobs` runs at a time, one progress line per finished
// run with the time left. Writes DIR/<scenario>_<controller>_<profile>/ (as `aimpc run`),
// DIR/table.md (the paper's Table I form, with lift rows and the paper's hardware numbers),
// DIR/summary.json (every run's metrics and the targets, each passed or not) and the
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
  unsigned seed = 1;
  bool plots = true;
};

int benchPaper(const BenchPaperOptions& options);

}  // namespace aimpc::apps
