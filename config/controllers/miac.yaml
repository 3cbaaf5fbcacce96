# MIAC (paper eqs. 9-11): the impedance PD plus a Kalman filter identifying pi = [m, b, k, f_s]
# along the manipulation direction from the measured interaction force; the estimates feed the
# MPC model (eq. 7). The filter's sample time is the control period. Every key is required.
controller: miac
pd:
  # along the task frame (interaction/task_frame.h): tangential = the manipulation direction v
  # (door arc tangent, push direction, lift up), radial = horizontal across v (the door leaf),
  # vertical = the third axis. Stiff along v, compliant radially (paper V.B).
  stiffness: {tangential: 300.0, radial: 150.0, vertical: 300.0}  # [N/m]
  damping: {tangential: 40.0, radial: 20.0, vertical: 40.0}       # [N s/m]
filter:
  initial_estimate: [0.0, 0.0, 0.0, 0.0]        # [kg, N s/m, N/m, N]
  initial_covariance: [10.0, 100.0, 1.0e4, 100.0]  # variances, same units squared
  process_noise: [1.0e-7, 1.0e-5, 1.0e-4, 1.0e-4]  # random walk per sample
  measurement_noise: 10.0            # [N^2] variance of the force measurement (hardware-like torques)
  gate_threshold: 10.83              # normalized innovation squared (chi2, 1 dof, 99.9 %)
  measurement_bandwidth: 50.0        # [1/s] low-pass on x1, x2 matching the force observer's K_O
