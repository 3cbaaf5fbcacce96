// Quadratic tracking cost of paper eq. 1: |x_d(t) - x|^2_Q + |u_d(t) - u|^2_R with diagonal
// weights Q (size nx) and R (size nu) [cost units per unit^2], references from the Reference.
// As a terminal term (R empty) it is |x_d(T) - x|^2_Qf. Exact Hessian (2 Q, 2 R).
#pragma once

#include "aimpc/ocp/cost.h"

namespace aimpc::ocp {

class QuadraticTrackingCost : public CostTerm {
 public:
  // r_weights may be empty for a state-only (e.g. terminal) cost. Throws std::invalid_argument
  // for negative or non-finite weights.
  QuadraticTrackingCost(std::string name, Vector q_weights, Vector r_weights);
  std::unique_ptr<CostData> createData() const override;
  double value(CostData& data, const Reference& ref, double t, ConstVectorRef x,
               ConstVectorRef u) const override;
  void addQuadratic(CostData& data, const Reference& ref, double t, ConstVectorRef x,
                    ConstVectorRef u, double scale, QuadraticApproximation& q) const override;
  int residualSize() const override { return static_cast<int>(q_.size() + r_.size()); }
  void residual(CostData& data, const Reference& ref, double t, ConstVectorRef x, ConstVectorRef u,
                VectorRef r) const override;
  const Vector& stateWeights() const { return q_; }
  const Vector& inputWeights() const { return r_; }

 private:
  Vector q_, r_;
};

}  // namespace aimpc::ocp
