// Soft box constraints on state and input entries (joint ranges, torque limits) of paper
// eq. 4, h >= 0 with h = z - lower and h = upper - z, each penalized by the relaxed barrier
// (relaxed_barrier.h) with one (mu, delta) per constraint set. Linear h: the Hessian
// p''(h) h_z^2 is exact.
#pragma once

#include <vector>

#include "aimpc/ocp/cost.h"

namespace aimpc::ocp {

struct BoxBound {
  enum class Kind { kState, kInput } kind = Kind::kInput;
  int index = 0;
  double lower = -1.0, upper = 1.0;  // finite, lower < upper
};

class BoxSoftConstraint : public CostTerm {
 public:
  // Throws std::invalid_argument (naming the bound) for bad indices, bounds, mu or delta.
  BoxSoftConstraint(std::string name, int nx, int nu, std::vector<BoxBound> bounds, double mu,
                    double delta);
  double value(CostData& data, const Reference& ref, double t, ConstVectorRef x,
               ConstVectorRef u) const override;
  void addQuadratic(CostData& data, const Reference& ref, double t, ConstVectorRef x,
                    ConstVectorRef u, double scale, QuadraticApproximation& q) const override;
  const std::vector<BoxBound>& bounds() const { return bounds_; }
  double mu() const { return mu_; }
  double delta() const { return delta_; }

 private:
  std::vector<BoxBound> bounds_;
  double mu_, delta_;
};

}  // namespace aimpc::ocp
