# Impedance baseline (paper eq. 6): f_ee = K (x_d - x) + D (xdot_d - xdot), gains along the task
# axes (columns of the task frame: for the door radial, tangential, vertical). The same file for
# every task. Every key is required.
controller: pd
pd:
  stiffness: [150.0, 300.0, 300.0]   # [N/m]
  damping: [20.0, 40.0, 40.0]        # [N s/m]
