#include "aimpc/ocp/quadratic_cost.h"

#include <stdexcept>

namespace aimpc::ocp {
namespace {
struct TrackingData : CostData {
  TrackingData(int nx, int nu) : ex(nx), eu(nu) {}
  Vector ex, eu;  // x - x_d, u - u_d
};

void errors(const Reference& ref, double t, ConstVectorRef x, ConstVectorRef u, bool with_input,
            TrackingData& d) {
  ref.state(t, d.ex);
  d.ex = x - d.ex;
  if (with_input) {
    ref.input(t, d.eu);
    d.eu = u - d.eu;
  }
}
}  // namespace

QuadraticTrackingCost::QuadraticTrackingCost(std::string name, Vector q_weights, Vector r_weights)
    : CostTerm(std::move(name)), q_(std::move(q_weights)), r_(std::move(r_weights)) {
  if (!q_.allFinite() || !r_.allFinite() || (q_.array() < 0).any() || (r_.array() < 0).any())
    throw std::invalid_argument("cost '" + this->name() + "': weights must be finite and >= 0");
}

std::unique_ptr<CostData> QuadraticTrackingCost::createData() const {
  return std::make_unique<TrackingData>(static_cast<int>(q_.size()), static_cast<int>(r_.size()));
}

double QuadraticTrackingCost::value(CostData& data, const Reference& ref, double t,
                                    ConstVectorRef x, ConstVectorRef u) const {
  auto& d = static_cast<TrackingData&>(data);
  errors(ref, t, x, u, r_.size() > 0, d);
  double v = (d.ex.array().square() * q_.array()).sum();
  if (r_.size() > 0) v += (d.eu.array().square() * r_.array()).sum();
  return v;
}

void QuadraticTrackingCost::addQuadratic(CostData& data, const Reference& ref, double t,
                                         ConstVectorRef x, ConstVectorRef u, double scale,
                                         QuadraticApproximation& q) const {
  auto& d = static_cast<TrackingData&>(data);
  errors(ref, t, x, u, r_.size() > 0, d);
  q.value += scale * (d.ex.array().square() * q_.array()).sum();
  q.dx.array() += 2.0 * scale * q_.array() * d.ex.array();
  q.dxx.diagonal().array() += 2.0 * scale * q_.array();
  if (r_.size() > 0) {
    q.value += scale * (d.eu.array().square() * r_.array()).sum();
    q.du.array() += 2.0 * scale * r_.array() * d.eu.array();
    q.duu.diagonal().array() += 2.0 * scale * r_.array();
  }
}

void QuadraticTrackingCost::residual(CostData& data, const Reference& ref, double t,
                                     ConstVectorRef x, ConstVectorRef u, VectorRef r) const {
  auto& d = static_cast<TrackingData&>(data);
  errors(ref, t, x, u, r_.size() > 0, d);
  const int nx = static_cast<int>(q_.size());
  r.head(nx) = q_.array().sqrt() * d.ex.array();
  if (r_.size() > 0) r.tail(r_.size()) = r_.array().sqrt() * d.eu.array();
}

}  // namespace aimpc::ocp
