// The horizon grid of the optimal control problem: interval lengths h_k [s], k = 0..N-1, with
// node times t_k = t0 + sum_{j<k} h_j (DESIGN.md section 6).
#pragma once

#include <vector>

namespace aimpc::solver {

struct TimeGrid {
  std::vector<double> steps;
  static TimeGrid uniform(int intervals, double horizon);
  // Lengths growing geometrically from first_step so that they sum to horizon: fine where the
  // policy is used (the next few milliseconds), coarse at the far end. Throws
  // std::invalid_argument when first_step * intervals > horizon.
  static TimeGrid geometric(int intervals, double horizon, double first_step);
  int intervals() const { return static_cast<int>(steps.size()); }
  double horizon() const;
};

}  // namespace aimpc::solver
