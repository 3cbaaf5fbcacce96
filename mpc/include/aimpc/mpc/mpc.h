// Receding-horizon MPC (paper section II) over the solver that settings.solver.algorithm names
// (solver/ocp_solver.h: SLQ as the paper, or the multiple-shooting SQP): every update takes the
// measured (t, x) and the current references, warm-starts from the previous solution shifted in
// time, runs `iterations_per_update` iterations (default 1, as the paper) and, when the solve
// succeeded, publishes a new Policy. A failed warm-started update (the shifted solution rolled
// out from the new state diverged, or the regularization limit was hit) is retried at once from
// a cold start (solver reset: Riccati gains around the measured state, the inputs that hold it
// still, solver/hold_input.h), because a diverged warm start would fail again at every later
// update. When that fails too (or the input is non-finite) nothing is published: the last good
// policy stays in force.
// Model parameters that change between updates are set on the problem's dynamics before
// update(); nothing is rebuilt. No allocation per update after the first one.
#pragma once

#include <memory>
#include "aimpc/mpc/policy.h"
#include "aimpc/ocp/problem.h"

#include "aimpc/solver/ocp_solver.h"

namespace aimpc::mpc {

struct MpcSettings {
  solver::TimeGrid grid = solver::TimeGrid::geometric(40, 1.5, 0.01);
  solver::SolverSettings solver;
  int iterations_per_update = 1;
};

struct MpcUpdate {
  solver::SolverResult solve;
  bool published = false;
  bool restarted = false;  // the warm start failed and this update solved from a cold start
};

// One finished update, for logs (timing.csv) and statistics.
struct UpdateRecord {
  double time = 0.0;      // [s] time of the observation it solved from
  double solve_ms = 0.0;  // [ms] wall time of the update, a cold-start retry included
  solver::SolverStatus status = solver::SolverStatus::kConverged;  // of the retry, if any
  int iterations = 0;
  double cost = 0.0;
  bool published = false, restarted = false;
  bool exact_model_retry = false;  // the SLQ retried its rollout with the exact models' gains
};
// The record of update u from the observation at t [s] that took solve_ms [ms].
UpdateRecord recordOf(double t, double solve_ms, const MpcUpdate& u);

class Mpc {
 public:
  Mpc(const ocp::OptimalControlProblem& problem, MpcSettings settings);
  MpcUpdate update(double t, ocp::ConstVectorRef x, const ocp::Reference& ref);
  // The last published policy (empty before the first success).
  const Policy& policy() const { return policy_; }
  // Forget the warm start (the next update solves from the reference inputs).
  void reset() { solver_->reset(); }
  const solver::OcpSolver& solver() const { return *solver_; }
  const MpcSettings& settings() const { return settings_; }
  long updates() const { return updates_; }
  long failures() const { return failures_; }
  long restarts() const { return restarts_; }
  // updates whose SLQ rollout was retried with the exact models' gains (SolverResult)
  long exactModelRetries() const { return exact_model_retries_; }

 private:
  void publish();
  MpcSettings settings_;
  std::unique_ptr<solver::OcpSolver> solver_;
  Policy policy_;
  long updates_ = 0, failures_ = 0, restarts_ = 0, exact_model_retries_ = 0;
};

// Copies the solver's solution into a policy (same sizes: no allocation).
void copySolution(const solver::OcpSolver& solver, Policy& policy);

}  // namespace aimpc::mpc
