#include "aimpc/mpc/mpc.h"

namespace aimpc::mpc {

void copySolution(const solver::OcpSolver& s, Policy& p) {
  p.times = s.times();
  p.x = s.states();
  p.u = s.inputs();
  p.gains = s.gains();
}

UpdateRecord recordOf(double t, double solve_ms, const MpcUpdate& u) {
  UpdateRecord r;
  r.time = t;
  r.solve_ms = solve_ms;
  r.status = u.solve.status;
  r.iterations = u.solve.iterations;
  r.cost = u.solve.cost;
  r.published = u.published;
  r.restarted = u.restarted;
  r.exact_model_retry = u.solve.exact_model_retry;
  return r;
}

Mpc::Mpc(const ocp::OptimalControlProblem& problem, MpcSettings settings)
    : settings_(std::move(settings)),
      solver_(solver::makeOcpSolver(problem, settings_.grid, settings_.solver)) {}

MpcUpdate Mpc::update(double t, ocp::ConstVectorRef x, const ocp::Reference& ref) {
  MpcUpdate out;
  const bool warm = solver_->hasSolution();
  out.solve = solver_->solve(t, x, ref, settings_.iterations_per_update);
  if (out.solve.exact_model_retry) ++exact_model_retries_;
  if (warm && !solver::succeeded(out.solve.status) && x.allFinite()) {
    solver_->reset();
    out.solve = solver_->solve(t, x, ref, settings_.iterations_per_update);
    out.restarted = true;
    ++restarts_;
  }
  ++updates_;
  if (solver::succeeded(out.solve.status) && solver_->hasSolution()) {
    copySolution(*solver_, policy_);
    policy_.update_index = updates_ - 1;
    out.published = true;
  } else {
    ++failures_;
  }
  return out;
}

}  // namespace aimpc::mpc
