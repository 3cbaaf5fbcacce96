# MPC settings (DESIGN.md section 6; `aimpc bench mpc`, `aimpc run`). Strict: every key below is
# required, unknown keys are errors. The ranges keep one MPC update bounded: the RK4 substeps of
# an update (over the intervals h_k the sum of ceil(h_k / max_integration_step), at least 1
# each, times iterations_per_update) must not exceed 10000, 150 times this file's 68 (about
# 0.5 s of one core).
horizon: 1.5                 # [s] prediction horizon T, in [0.01, 10]
grid:
  intervals: 40              # number of intervals N over the horizon, in [2, 1000]
  first_step: 0.02           # [s] first interval, in [1e-4, 1] and <= T / N; later ones grow
                             # geometrically to fill T
  max_integration_step: 0.03 # [s] longest RK4 substep of an interval: 0 (one step each) or in
                             # [1e-4, 1]; a stiff identified environment (MIAC's 60-100 N s/m on
                             # the light end effector) needs substeps: RK4 is stable for
                             # |l| h < 2.785
  adaptive_substeps: true    # the substeps of each interval from the stiffness of its last
                             # interval model (the fastest mode |l| <= |A^k|^(1/k) of df/dx,
                             # k = 2, 4, 8: ceil(h |l|), |l| h <= 1 per substep: RK4 within 2 %
                             # of e^(l h) on that mode), at most those of
                             # max_integration_step (the limit after a reset); optional key,
                             # default false (docs/results.md: MPC update time)
iterations_per_update: 1     # solver iterations per MPC update, in [1, 1000] (the paper: 1)
solver:
  algorithm: slq             # slq (the paper's single-shooting SLQ: a sequential rollout of the
                             # policy) or sqp (multiple-shooting Gauss-Newton SQP: every interval
                             # from its own node, in parallel; solver/sqp_solver.h); optional key,
                             # default slq
  threads: 1                 # worker threads for the interval models (and the SQP's line-search
                             # evaluations), in [1, 64] (1 = none)
  linearization: midpoint_rk4 # LQ model of an interval (solver/interval_model.h): midpoint_rk4
                             # (one dynamics derivative per RK4 substep, at the substep's midpoint
                             # on the RK4 trajectory, and the Jacobians of RK4 on that linear
                             # system: exact for linear dynamics, O(h^3) otherwise; where that
                             # Jacobian is stiff for its substep, rho h_substep > 3, the exact
                             # ones), exact_rk4 (the
                             # Jacobians of the composite RK4 step, 4 dynamics derivatives per
                             # substep), node_exponential (on the substepped tail intervals one
                             # linearization at the interval's start, e^{A h}; the one-substep
                             # front stays exact) or node_rk4 (as midpoint_rk4 but at the start
                             # node: O(h^2)); the end state is composite RK4 of the nonlinear
                             # dynamics with all four; optional key, default exact_rk4
                             # (docs/results.md: MPC update time)
  relative_cost_tolerance: 1.0e-3   # [-] stop when |dJ| / |J| falls below this, in (0, 1]
  line_search:               # alpha = 1, step_factor, step_factor^2, ... >= min_step: at most
                             # 30 rollouts
    min_step: 0.1            # [-] smallest step alpha tried, in [1e-6, 1]
    step_factor: 0.5         # [-] alpha <- alpha * step_factor, in [0.01, 0.99]
    armijo: 1.0e-4           # [-] sufficient-decrease factor, in (0, 1)
  regularization:            # Levenberg-Marquardt term added to Q_uu [cost / input^2]
    initial: 1.0e-6          # in [0, max]
    min: 1.0e-8              # in [0, max]
    max: 1.0e8               # in (0, 1e12]
    factor: 10.0             # [-] multiply / divide on failure / success, in [1.5, 1000] (the
                             # failures before max is reached stay few)
