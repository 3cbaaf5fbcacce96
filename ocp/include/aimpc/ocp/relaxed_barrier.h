// Relaxed logarithmic barrier of Hauser and Saccon (2006), as used for the soft inequality
// constraints h >= 0 of paper eq. 4 (Grandia et al. 2019):
//   p(h) = -mu ln(h)                                            for h > delta,
//   p(h) = -mu ln(delta) + mu/2 (((h - 2 delta) / delta)^2 - 1)   for h <= delta.
// C2 at h = delta; the curvature is capped at mu / delta^2; defined (finite) for every h.
// mu > 0 [cost units], delta > 0 [units of h].
#pragma once

namespace aimpc::ocp {

struct BarrierValue {
  double value, first, second;  // p, dp/dh, d2p/dh2
};

BarrierValue relaxedBarrier(double h, double mu, double delta);

}  // namespace aimpc::ocp
