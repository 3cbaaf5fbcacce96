# MPC settings (DESIGN.md section 6; `aimpc bench mpc`, `aimpc run`). Strict: every key below is
# required, unknown keys are errors.
horizon: 1.5                 # [s] prediction horizon T
grid:
  intervals: 40              # number of intervals N over the horizon (>= 2)
  first_step: 0.02           # [s] first interval; later ones grow geometrically to fill T
  max_integration_step: 0.03 # [s] longest RK4 substep of an interval (0 = one step each); the
                             # a stiff identified environment (MIAC's 60-100 N s/m on the
                             # light end effector) needs substeps: RK4 is stable for |l| h < 2.785
iterations_per_update: 1     # SLQ iterations per MPC update (the paper: 1)
solver:
  threads: 1                 # worker threads for the per-node linearization (1 = none)
  relative_cost_tolerance: 1.0e-3   # stop when |dJ| / |J| falls below this
  line_search:
    min_step: 0.1            # smallest step alpha tried, in (0, 1]
    step_factor: 0.5         # alpha <- alpha * step_factor, in (0, 1)
    armijo: 1.0e-4           # sufficient-decrease factor, in (0, 1)
  regularization:            # Levenberg-Marquardt term added to Q_uu [cost / input^2]
    initial: 1.0e-6
    min: 1.0e-8
    max: 1.0e8
    factor: 10.0             # multiply / divide on failure / success, > 1
