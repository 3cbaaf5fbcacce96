// Continuous-time system dynamics xdot = f(t, x, u) of paper eq. 3, with exact Jacobians.
// Model/data split (Crocoddyl's ActionModel/ActionData): a Dynamics object is shared and const
// during an MPC iteration; every thread works on its own DynamicsData from createData().
// Parameters that change between MPC iterations (e.g. the environment of eq. 8) are set on the
// concrete class between iterations, never during one. Implementations must not allocate in
// flow() or linearize(), and return false (never throw) when they cannot evaluate.
#pragma once

#include <memory>

#include "aimpc/ocp/types.h"

namespace aimpc::ocp {

struct DynamicsData {
  virtual ~DynamicsData() = default;
};

class Dynamics {
 public:
  virtual ~Dynamics() = default;
  virtual int nx() const = 0;
  virtual int nu() const = 0;
  virtual std::unique_ptr<DynamicsData> createData() const = 0;
  // xdot = f(t, x, u).
  virtual bool flow(DynamicsData& data, double t, ConstVectorRef x, ConstVectorRef u,
                    VectorRef xdot) const = 0;
  // xdot and A = df/dx (nx x nx), B = df/du (nx x nu). xdot must be flow()'s, bit for bit (the
  // SLQ rollout on one thread takes its states from the interval models' RK4 stages).
  virtual bool linearize(DynamicsData& data, double t, ConstVectorRef x, ConstVectorRef u,
                         VectorRef xdot, MatrixRef a, MatrixRef b) const = 0;
};

}  // namespace aimpc::ocp
