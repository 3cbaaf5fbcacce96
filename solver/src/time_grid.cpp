#include "aimpc/solver/time_grid.h"

#include <cmath>
#include <stdexcept>

namespace aimpc::solver {

TimeGrid TimeGrid::uniform(int intervals, double horizon) {
  if (intervals < 1 || !(horizon > 0.0))
    throw std::invalid_argument("TimeGrid: intervals >= 1 and horizon > 0 required");
  return {std::vector<double>(intervals, horizon / intervals)};
}

TimeGrid TimeGrid::geometric(int intervals, double horizon, double first_step) {
  if (intervals < 1 || !(horizon > 0.0) || !(first_step > 0.0))
    throw std::invalid_argument("TimeGrid: intervals >= 1, horizon > 0, first_step > 0 required");
  if (first_step * intervals > horizon * (1 + 1e-12))
    throw std::invalid_argument("TimeGrid: first_step * intervals exceeds the horizon");
  // Solve first_step * (r^N - 1) / (r - 1) = horizon for r >= 1 by bisection.
  double lo = 1.0, hi = 2.0;
  const auto sum = [&](double r) {
    return std::abs(r - 1.0) < 1e-12 ? first_step * intervals
                                     : first_step * (std::pow(r, intervals) - 1.0) / (r - 1.0);
  };
  while (sum(hi) < horizon)
    hi *= 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (sum(mid) < horizon ? lo : hi) = mid;
  }
  TimeGrid g;
  double h = first_step, total = 0.0;
  for (int k = 0; k < intervals; ++k, h *= hi) {
    g.steps.push_back(h);
    total += h;
  }
  for (double& s : g.steps)
    s *= horizon / total;  // exact sum
  return g;
}

double TimeGrid::horizon() const {
  double t = 0.0;
  for (double s : steps)
    t += s;
  return t;
}

}  // namespace aimpc::solver
