// The targets of `aimpc bench paper` (issue 11 item 6), computed from the runs' metrics alone so
// that they can be tested on known inputs. Judged on the worst seed of each cell.
//   ours (the shipped scenarios: EE weight 1e5, guide):
//     door_light: MIAC and MRAC RMSE < 1.5 deg; door_heavy: < 2.5 deg; both doors |final| < 1 deg;
//     lift: MIAC and MRAC |final height error| < 1 cm;                        (our goals)
//     every controller: hardware worst RMSE <= 1.5 x sim + floor, the floor being the hardware
//     profile's measurement noise seen in the metric (0.1 deg, 1 mm);
//   paper-like (EE weight 1e3, the paper's ordering of the baseline against the adaptive ones):
//     each door: PD best RMSE >= 2 x each adaptive worst, and >= 1 deg (a lag, not two floors);
//     door_heavy: PD's largest angle <= 67 deg (short of 70 by at least 3 deg);
//     lift: PD's smallest |final| >= 1 cm and MIAC's and MRAC's largest < 1 cm (the paper's
//     simulation: the baseline cannot track the unknown payload, the adaptive ones can);
//   every run of each variant succeeds (no fall, no frame contact, no fault), one target each.
// A target whose cells are missing is not listed; no target is met by a ratio to a value at
// its floor: ratios are paired with an absolute threshold.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace aimpc::apps {

struct RunMetrics {
  bool succeeded = false;
  std::string failure;              // "FELL", "FRAME", "FAULT", "ERROR" or ""
  double door_rmse_deg = 0.0;       // desired vs EKF-estimated angle (as the paper)
  double door_final_deg = 0.0;      // target minus estimated angle at the end
  double door_max_angle_deg = 0.0;  // largest true angle
  double lift_rmse_m = 0.0, lift_final_m = 0.0;
};

// The runs of one (variant, scenario, controller, profile), one per seed.
using Cells = std::map<std::string, std::vector<RunMetrics>>;
std::string cellKey(const std::string& variant, const std::string& scenario,
                    const std::string& controller, const std::string& profile);

struct Target {
  std::string name;
  bool pass = false;
  std::string detail;
};

// Variants "ours" and "paper_like"; profiles and scenarios as run.
std::vector<Target> paperTargets(const Cells& cells, const std::vector<std::string>& profiles,
                                 const std::vector<std::string>& scenarios);

}  // namespace aimpc::apps
