# MRAC (paper eqs. 12-15): lambda = Y(xddot_r, xdot_r, x) pi^ + k_s sigma, pi^dot = K_pi^-1 Y^T
# sigma; the MPC tracks f_ee = lambda v. One set of gains for every task. Every key is required.
controller: mrac
mrac:
  lambda: 4.0                        # [1/s]
  k_s: 70.0                          # [N s/m]
  k_pi_inv: [30.0, 1000.0, 300.0, 300.0]  # adaptation rates for [m, b, k, f_s]
  initial_estimate: [0.0, 0.0, 0.0, 0.0]  # [kg, N s/m, N/m, N]
  max_impedance: [50.0, 500.0, 5000.0]    # upper bounds of m, b, k [kg, N s/m, N/m]
  max_static_force: 200.0            # |f_s| bound [N]
