#include "aimpc/ocp/box_soft_constraint.h"

#include <cmath>
#include <stdexcept>

#include "aimpc/ocp/relaxed_barrier.h"

namespace aimpc::ocp {

BoxSoftConstraint::BoxSoftConstraint(std::string name, int nx, int nu, std::vector<BoxBound> bounds,
                                     double mu, double delta)
    : CostTerm(std::move(name)), bounds_(std::move(bounds)), mu_(mu), delta_(delta) {
  const std::string who = "constraint '" + this->name() + "'";
  if (!(mu > 0.0) || !std::isfinite(mu)) throw std::invalid_argument(who + ": mu must be > 0");
  if (!(delta > 0.0) || !std::isfinite(delta))
    throw std::invalid_argument(who + ": delta must be > 0");
  for (size_t i = 0; i < bounds_.size(); ++i) {
    const BoxBound& b = bounds_[i];
    const int n = b.kind == BoxBound::Kind::kState ? nx : nu;
    if (b.index < 0 || b.index >= n)
      throw std::invalid_argument(who + ": bound " + std::to_string(i) + " index out of range");
    if (!std::isfinite(b.lower) || !std::isfinite(b.upper) || !(b.lower < b.upper))
      throw std::invalid_argument(who + ": bound " + std::to_string(i) +
                                  " needs finite lower < upper");
  }
}

double BoxSoftConstraint::value(CostData&, const Reference&, double, ConstVectorRef x,
                                ConstVectorRef u) const {
  double v = 0.0;
  for (const BoxBound& b : bounds_) {
    const double z = b.kind == BoxBound::Kind::kState ? x[b.index] : u[b.index];
    v += relaxedBarrier(z - b.lower, mu_, delta_).value +
         relaxedBarrier(b.upper - z, mu_, delta_).value;
  }
  return v;
}

void BoxSoftConstraint::addQuadratic(CostData&, const Reference&, double, ConstVectorRef x,
                                     ConstVectorRef u, double scale,
                                     QuadraticApproximation& q) const {
  for (const BoxBound& b : bounds_) {
    const bool state = b.kind == BoxBound::Kind::kState;
    const double z = state ? x[b.index] : u[b.index];
    const BarrierValue lo = relaxedBarrier(z - b.lower, mu_, delta_);
    const BarrierValue hi = relaxedBarrier(b.upper - z, mu_, delta_);
    q.value += scale * (lo.value + hi.value);
    const double g = scale * (lo.first - hi.first), h = scale * (lo.second + hi.second);
    if (state) {
      q.dx[b.index] += g;
      q.dxx(b.index, b.index) += h;
    } else {
      q.du[b.index] += g;
      q.duu(b.index, b.index) += h;
    }
  }
}

}  // namespace aimpc::ocp
