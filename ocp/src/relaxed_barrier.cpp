#include "aimpc/ocp/relaxed_barrier.h"

#include <cmath>

namespace aimpc::ocp {

BarrierValue relaxedBarrier(double h, double mu, double delta) {
  if (h > delta) return {-mu * std::log(h), -mu / h, mu / (h * h)};
  const double z = (h - 2.0 * delta) / delta;
  return {-mu * std::log(delta) + 0.5 * mu * (z * z - 1.0), mu * z / delta, mu / (delta * delta)};
}

}  // namespace aimpc::ocp
