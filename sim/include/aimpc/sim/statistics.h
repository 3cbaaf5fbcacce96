// Summary statistics of run and benchmark samples (not for hot paths: copies and sorts).
#pragma once

#include <algorithm>
#include <vector>

namespace aimpc::sim {

// Linearly interpolated percentile, p in [0, 1]; 0 for no samples.
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double idx = p * (v.size() - 1);
  const size_t i = static_cast<size_t>(idx);
  return i + 1 < v.size() ? v[i] + (idx - i) * (v[i + 1] - v[i]) : v[i];
}

}  // namespace aimpc::sim
