// The optimal control problem of paper eqs. 1-4: dynamics (eq. 3), running cost terms
// (tracking, end-effector pose, soft constraints as relaxed barriers) integrated over the
// horizon, and terminal terms. The problem is shared read-only by the solver's threads; each
// thread evaluates it through its own ProblemData. Reference values live in a Reference that the
// MPC sets between iterations.
#pragma once

#include <memory>
#include <vector>

#include "aimpc/ocp/cost.h"
#include "aimpc/ocp/dynamics.h"

namespace aimpc::ocp {

struct OptimalControlProblem {
  std::shared_ptr<Dynamics> dynamics;  // parameters may be set between iterations
  std::vector<std::shared_ptr<const CostTerm>> running;
  std::vector<std::shared_ptr<const CostTerm>> terminal;
};

struct ProblemData {
  std::unique_ptr<DynamicsData> dynamics;
  std::vector<std::unique_ptr<CostData>> running, terminal;
};

ProblemData createProblemData(const OptimalControlProblem& problem);

// Sum of the running terms active at t (a rate: integrate it over time).
double runningCost(const OptimalControlProblem& p, ProblemData& d, const Reference& ref, double t,
                   ConstVectorRef x, ConstVectorRef u);
// q = scale * quadratic approximation of the active running terms (q is overwritten).
void runningQuadratic(const OptimalControlProblem& p, ProblemData& d, const Reference& ref,
                      double t, ConstVectorRef x, ConstVectorRef u, double scale,
                      QuadraticApproximation& q);
double terminalCost(const OptimalControlProblem& p, ProblemData& d, const Reference& ref, double t,
                    ConstVectorRef x);
void terminalQuadratic(const OptimalControlProblem& p, ProblemData& d, const Reference& ref,
                       double t, ConstVectorRef x, QuadraticApproximation& q);

}  // namespace aimpc::ocp
