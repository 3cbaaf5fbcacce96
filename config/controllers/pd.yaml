# Impedance baseline (paper eq. 8): f_ee = K (x_d - x) + D (xdot_d - xdot), diagonal gains in the
# task frame. The same file for every task. Every key is required.
controller: pd
pd:
  # along the task frame (interaction/task_frame.h): tangential = the manipulation direction v
  # (door arc tangent, push direction, lift up), radial = horizontal across v (the door leaf),
  # vertical = the third axis. Stiff along v, compliant radially (paper V.B).
  stiffness: {tangential: 300.0, radial: 150.0, vertical: 300.0}  # [N/m]
  damping: {tangential: 40.0, radial: 20.0, vertical: 40.0}       # [N s/m]
