// The contract of the solvers of the optimal control problem of paper eqs. 1-4 on a fixed time
// grid (DESIGN.md section 6), which the MPC drives through this one interface:
//   SLQ (slq_solver.h): single shooting, the policy rolled out sequentially (the paper's solver);
//   SQP (sqp_solver.h): multiple-shooting Gauss-Newton SQP, every interval integrated from its
//                       own node (independent: parallel), the defects closed by the QP step.
// Both share the OCP (costs, relaxed barriers, dynamics, grid), the interval model
// (interval_model.h), the Riccati recursion (riccati.h) and the warm start: when t0 moved
// forward since the last solve, the solution is first re-interpolated on the shifted grid.
// The solution is a time-varying affine policy u = u_k + K_k (x - x_k) on the nodes t_k.
// Nothing throws out of solve(); every failure is a status. A non-finite value anywhere rejects
// the iteration and leaves the last accepted solution untouched. No allocation in solve()
// after construction (per-thread workspaces are built once).
#pragma once

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "aimpc/ocp/problem.h"
#include "aimpc/solver/hold_input.h"
#include "aimpc/solver/interval_model.h"
#include "aimpc/solver/riccati.h"
#include "aimpc/solver/time_grid.h"
#include "aimpc/solver/worker_pool.h"

namespace aimpc::solver {

enum class Algorithm { kSlq, kSqp };
const char* toString(Algorithm algorithm);

struct SolverSettings {
  Algorithm algorithm = Algorithm::kSlq;
  int max_iterations = 1;                 // per solve() call
  double relative_cost_tolerance = 1e-3;  // |dJ| / |J| to stop
  double min_step = 0.1;                  // smallest line-search step alpha tried
  double step_factor = 0.5;               // alpha <- alpha * step_factor
  double armijo = 1e-4;                   // sufficient decrease factor
  double initial_regularization = 1e-6;   // mu on Q_uu [cost / input^2]
  double min_regularization = 1e-8;
  double max_regularization = 1e8;
  double regularization_factor = 10.0;
  int threads = 1;  // worker threads (1 = the caller's only)
  // Longest RK4 substep [s] of an interval: h_k is integrated with ceil(h_k /
  // max_integration_step) substeps (rk4.h); 0 = one step per interval.
  double max_integration_step = 0.0;
  Linearization linearization = Linearization::kExactRk4;  // interval_model.h
  // The substeps of interval k from the stiffness of the last iteration's interval model,
  // n_k = ceil(h_k rho_k) (rho_k: the Gelfand bound; substepsForStiffness of interval_model.h),
  // kept within [1, ceil(h_k / max_integration_step)]; the first solve after a reset uses the
  // upper limit. Both solvers hold u over an interval (SLQ's feedback
  // is evaluated at the interval's start node), so a substep integrates the open-loop f and its
  // stability is that of df/dx alone.
  bool adaptive_substeps = false;
};

enum class SolverStatus {
  kConverged,           // relative cost change below tolerance (SQP: and the defects closed)
  kIterationLimit,      // ran max_iterations, still improving
  kNoDescent,           // the line search found no acceptable step; solution unchanged
  kNonFinite,           // NaN/Inf in rollout, derivatives or Riccati pass; solution unchanged
  kRegularizationLimit  // Q_uu could not be made positive definite
};
const char* toString(SolverStatus status);
inline bool succeeded(SolverStatus s) {
  return s == SolverStatus::kConverged || s == SolverStatus::kIterationLimit ||
         s == SolverStatus::kNoDescent;
}

struct SolverTimings {  // [us], summed over the iterations of one solve()
  // SLQ: the rollout of the current policy; SQP: 0 (the nodes are the decision variables).
  double rollout = 0;
  // interval models and cost quadratization (SQP: and the defects). SLQ's first iteration: with
  // worker threads they overlap the rollout and this is the time after it; on one thread the
  // rollout is done with them, and counted here (rollout 0)
  double linearization = 0;
  // Riccati recursion. Its first pass overlaps the interval models and is counted with them for
  // the SQP, and for the SLQ on worker threads; then this is the rest (the SQP's forward pass of
  // the step, any later pass)
  double backward_pass = 0;
  double line_search = 0;  // trial rollouts (SLQ) or trial node evaluations (SQP)
};

struct SolverResult {
  SolverStatus status = SolverStatus::kIterationLimit;
  int iterations = 0;
  double cost = 0.0;
  double step = 0.0;         // last accepted alpha (0 when none)
  double defect_norm = 0.0;  // SQP: |stacked defects|_2 of the solution (SLQ: 0)
  // SLQ: the warm rollout failed with the one-linearization models' gains and was retried with
  // those of the exact RK4 Jacobians (slq_solver.h)
  bool exact_model_retry = false;
  SolverTimings timings;
};

class OcpSolver {
 public:
  virtual ~OcpSolver() = default;
  OcpSolver(const OcpSolver&) = delete;
  OcpSolver& operator=(const OcpSolver&) = delete;

  // Fresh start at the next solve: x_k = x0, K_k = 0, u_k = u_ref(t_k) + du with du the input
  // correction that holds x0 still (hold_input.h). mpc::Mpc resets after a failed warm solve:
  // mid-task, e.g. leaning on a heavy door, the reference input (zero torques) lets the robot
  // drop within the first interval, and the gains of the linearization around x0 then do not
  // hold the first rollout (the heavy door with MRAC at a 2 ms MPC period failed 20 times in a
  // row from there; with du it recovers). The first solve keeps u_ref: the user's guess for the
  // start.
  void reset();
  // Up to `iterations` iterations from the measured (t0, x0).
  virtual SolverResult solve(double t0, ocp::ConstVectorRef x0, const ocp::Reference& ref,
                             int iterations) = 0;

  int intervals() const { return grid_.intervals(); }
  const TimeGrid& grid() const { return grid_; }
  const SolverSettings& settings() const { return settings_; }
  const std::vector<double>& times() const { return t_; }            // N + 1
  const std::vector<Eigen::VectorXd>& states() const { return x_; }  // N + 1
  const std::vector<Eigen::VectorXd>& inputs() const { return u_; }  // N
  const std::vector<Eigen::MatrixXd>& gains() const { return k_; }   // N, nu x nx
  const std::vector<int>& substeps() const { return substeps_; }     // N: RK4 substeps now
  bool hasSolution() const { return has_solution_; }
  // The correction du the last cold start added to its guess's inputs (0 unless it followed a
  // reset(); nu).
  const Eigen::VectorXd& coldStartHold() const { return hold_du_; }
  double regularization() const { return mu_; }

 protected:
  // The problem must outlive the solver. Throws std::invalid_argument for bad settings.
  OcpSolver(const ocp::OptimalControlProblem& problem, TimeGrid grid, SolverSettings settings);

  struct Worker {
    explicit Worker(const ocp::OptimalControlProblem& p);
    ocp::ProblemData data;
    IntervalWorkspace interval;
    bool ok = true;  // false once an evaluation of the current parallel phase failed
  };
  void clearWorkerFailures() {
    for (auto& w : workers_)
      w->ok = true;
  }
  bool workersOk() const {
    for (const auto& w : workers_)
      if (!w->ok) return false;
    return true;
  }
  void setTimes(double t0);
  // Re-interpolates x_, u_, k_ from the old node times onto t0 + offsets (t0 >= t_[0]).
  void shiftTo(double t0);
  // The interval models (a_, b_) and cost quadratizations (q_, qf_) at (x_, u_), in parallel;
  // x_next (N, may be null) receives F(x_k, u_k). False when a value is not finite.
  bool linearize(const ocp::Reference& ref, std::vector<Eigen::VectorXd>* x_next);
  // Interval k of linearize() at (x[k], u[k]) on worker w (a_[k], b_[k], q_[k]; stiffness_[k]
  // when adaptive); false when a value is not finite. x_mid: the substeps' midpoint states for
  // midpoint_rk4 (linearizeInterval). linearizeTerminal: qf_ at x_end.
  bool linearizeOne(Worker& w, int k, const std::vector<Eigen::VectorXd>& x,
                    const std::vector<Eigen::VectorXd>& u, const ocp::Reference& ref,
                    Eigen::VectorXd* x_next, const Eigen::VectorXd* x_mid = nullptr);
  bool linearizeTerminal(const Eigen::VectorXd& x_end, const ocp::Reference& ref);
  // linearize() with x_next and the defects c_k = x_next_k - x_{k+1}, and behind it, on the
  // calling thread, the Riccati pass with those defects at the current mu (WorkerPool::pipeline:
  // the recursion needs interval N-1 first, so the intervals are modelled N-1 down to 0 and on
  // two threads the pass runs while the other worker models the front; the same arithmetic as
  // backward()'s first pass, bit for bit). pass_done: the pass completed on models that were
  // all finite (its gains ready for usePipelinedPass); false when a Q_uu was not positive
  // definite or a value not finite: the caller's backward() then decides, from the same mu.
  bool linearizeWithBackward(const ocp::Reference& ref, std::vector<Eigen::VectorXd>& x_next,
                             std::vector<Eigen::VectorXd>& defects, bool& pass_done);
  // The pipelined pass both solvers use: produce(worker, k) models interval k (a_[k], b_[k],
  // q_[k] and, with defects, its defect), N-1 down to 0 across the workers, while the calling
  // thread steps the Riccati recursion from qf_ (which must be ready) at mu_ as each is done
  // (WorkerPool::pipeline). True when the pass went through every interval. Its l, K go to
  // l_pass_, k_pass_, and into the solution only when usePipelinedPass() takes them: an
  // iteration whose models fail leaves the last gains untouched, as without the pipeline.
  template <class Produce>
  bool backwardBehind(Produce& produce, const std::vector<Eigen::VectorXd>* defects);
  // In an iteration's first Riccati call: when the pipelined pass went through (pass_done),
  // takes it in place of backward() (its gains, its expected decrease, mu_ lowered as
  // backward() lowers it after a success) and returns true; pass_done is cleared either way (a
  // retry after no descent, with mu raised, passes again).
  bool usePipelinedPass(bool& pass_done, double& expected) {
    const bool use = pass_done;
    pass_done = false;
    if (use) {
      std::swap(l_, l_pass_);
      std::swap(k_, k_pass_);
      expected = riccati_.expected();
      mu_ = std::max(settings_.min_regularization, mu_ / settings_.regularization_factor);
    }
    return use;
  }
  // The interval model linearizeOne() builds for interval k: settings_.linearization, or the
  // exact RK4 Jacobians under exact_models_ and on midpoint_rk4 intervals found stiff (at their
  // current substeps) by the last iteration.
  Linearization intervalMethod(int k) const;
  // Riccati recursion with the Levenberg-Marquardt schedule of the settings (riccati.h).
  RiccatiOutcome backward(const std::vector<Eigen::VectorXd>* defects, double& expected);
  // Steps 3-4 of an iteration, shared by the solvers: up to 8 attempts of `riccati()` (the
  // Riccati pass and what the step needs; returns kOk or why not) then `search()` (the line
  // search; returns the accepted alpha, 0 for none), raising mu by 100 (from at least 1e-6) after
  // an attempt whose search found no step, until mu exceeds its maximum. Returns the accepted
  // alpha; 0 when none was (result.status = kNoDescent) or the Riccati pass failed (status
  // kRegularizationLimit or kNonFinite); mu is then reset. Times both into result.timings.
  template <class Riccati, class Search>
  double step(SolverResult& result, Riccati&& riccati, Search&& search);
  static double microsecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
        .count();
  }
  // The start of solve(): kInvalid for a non-finite t0 or x0 (of the wrong size); kCold without a
  // solution or when t0 went back before the last solve's (the guess x_k = x0, u_k = u_ref(t_k),
  // K_k = 0, substeps at their limit; after reset() u_k = u_ref(t_k) + du, du the input
  // correction that holds x0 still, hold_input.h); kWarm otherwise, the solution shifted to t0.
  enum class Start { kInvalid, kCold, kWarm };
  Start begin(double t0, ocp::ConstVectorRef x0, const ocp::Reference& ref);
  // Substeps (and the pool's weights) from stiffness_ (adaptive) or their upper limit (reset).
  void adaptSubsteps(bool from_stiffness);

  const ocp::OptimalControlProblem& problem_;
  TimeGrid grid_;
  SolverSettings settings_;
  int nx_, nu_, n_;
  WorkerPool pool_;
  std::vector<std::unique_ptr<Worker>> workers_;
  // work of each interval for the pool: its interval model, and its RK4 integration (substeps)
  std::vector<double> weights_, substep_weights_;
  bool has_solution_ = false;
  double mu_;
  std::vector<double> t_, offsets_;
  std::vector<int> substeps_, max_substeps_;
  // [1/s] per interval, from linearize() when adaptive, and always with kMidpointRk4 (whose
  // intervals found stiff at the last iteration take the exact Jacobians at the next)
  std::vector<double> stiffness_;
  // linearizeOne() takes the exact RK4 Jacobians whatever settings_.linearization says
  bool exact_models_ = false;
  std::vector<Eigen::VectorXd> x_, u_, l_, l_pass_;  // l_pass_, k_pass_: backwardBehind()'s
  std::vector<Eigen::MatrixXd> k_, k_pass_, a_, b_;
  std::vector<ocp::QuadraticApproximation> q_;
  ocp::QuadraticApproximation qf_;
  RiccatiRecursion riccati_;
  HoldInputWorkspace hold_;  // the cold guess's hold input (hold_input.h)
  Eigen::VectorXd hold_du_;
  bool hold_after_reset_ = false;  // the next cold guess adds the hold input
};

template <class Produce>
bool OcpSolver::backwardBehind(Produce& produce, const std::vector<Eigen::VectorXd>* defects) {
  bool passing = true;
  riccati_.start(qf_);
  auto consume = [&](int k) {
    bool non_finite = false;
    passing = riccati_.step(a_[k], b_[k], q_[k], defects ? &(*defects)[k] : nullptr, mu_,
                            l_pass_[k], k_pass_[k], non_finite);
    return passing;
  };
  return pool_.pipeline(n_, produce, consume) == n_ && passing;
}

template <class Riccati, class Search>
double OcpSolver::step(SolverResult& result, Riccati&& riccati, Search&& search) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    auto start = std::chrono::steady_clock::now();
    const RiccatiOutcome back = riccati();
    result.timings.backward_pass += microsecondsSince(start);
    if (back != RiccatiOutcome::kOk) {
      result.status = back == RiccatiOutcome::kRegularizationLimit
                          ? SolverStatus::kRegularizationLimit
                          : SolverStatus::kNonFinite;
      mu_ = settings_.initial_regularization;
      return 0.0;
    }
    start = std::chrono::steady_clock::now();
    const double accepted = search();
    result.timings.line_search += microsecondsSince(start);
    if (accepted > 0.0) return accepted;
    mu_ = std::max(mu_, 1e-6) * 100.0;
    if (mu_ > settings_.max_regularization) break;
  }
  result.status = SolverStatus::kNoDescent;
  result.step = 0.0;
  mu_ = settings_.initial_regularization;
  return 0.0;
}

// The solver that settings.algorithm names.
std::unique_ptr<OcpSolver> makeOcpSolver(const ocp::OptimalControlProblem& problem, TimeGrid grid,
                                         const SolverSettings& settings);

}  // namespace aimpc::solver
