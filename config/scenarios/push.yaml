# Push a cart on a rail 0.5 m along a time-optimal profile (issue 5). The cart's mass, rail
# damping and Coulomb friction (models/truth/push.xml) are unknown to every controller.
name: push
task: push
scene: push                  # models/truth/push.xml: the cart and the "grasp" connect
duration: 7.0                # [s] task time
robot: ballbot               # models/robots/ballbot.yaml
initial:                     # planning dof -> value at t = 0 [rad] (over the robot's pose)
  shoulder_yaw: 0.0
  shoulder_pitch: 0.3
  elbow: 0.6
  base_pitch: 0.0
  base_roll: 0.0
interaction:
  direction: [1.0, 0.0, 0.0] # manipulation direction v (world): along the rail
  # The rail holds the handle across v. The MPC model knows this structure (not the cart's
  # values) as a heavy, stiff, damped point across v; without it the MPC leans on the handle
  # and falls (issue 5 notes). Slow mode sqrt(k/m) = 6.3 rad/s, fine for the 139 ms intervals.
  guide_mass: 50.0           # [kg]
  guide_stiffness: 2000.0    # [N/m]
  guide_damping: 400.0       # [N s/m]
push:
  distance: 0.5              # [m]
  max_velocity: 0.15         # [m/s]
  max_acceleration: 0.3      # [m/s^2]
  position_weight: 1.0e5     # [1/m^2] end-effector position weight of the MPC cost
  orientation_weight: 50.0   # [-]
loop:
  mpc_period: 0.005          # [s]
  mpc_latency: 0.0           # [s]
  log_period: 0.01           # [s]
  fall_tilt_deg: 30.0        # [deg]
  offset_observer_gain: 5.0  # [1/s] model-offset compensation, frozen when the push starts
  settle_time: 2.0           # [s] balancing (not yet grasping) before the push starts
