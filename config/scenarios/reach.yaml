# The gripper follows a 0.3 m straight line out and back in front of the robot while balancing
# (issue 4).
name: reach
task: reach
duration: 8.0                # [s]
robot: ballbot               # models/robots/ballbot.yaml
initial:                     # planning dof -> value at t = 0 [rad] (over the robot's pose)
  shoulder_yaw: 0.0
  shoulder_pitch: 0.3
  elbow: 0.6
  base_pitch: 0.0
  base_roll: 0.0
reach:
  offset: [0.3, 0.0, 0.0]    # [m] world displacement of the grasp point at the far end
  period: 6.0                # [s] out in period / 2, back in period / 2 (quintic each way)
  start: 1.0                 # [s] when the motion starts
  position_weight: 1.0e5     # [1/m^2] end-effector position weight of the MPC cost
  orientation_weight: 50.0   # [-] end-effector orientation weight
loop:
  mpc_period: 0.005          # [s]
  mpc_latency: 0.0           # [s]
  log_period: 0.01           # [s]
  fall_tilt_deg: 30.0        # [deg]
  offset_observer_gain: 5.0  # [1/s] model-offset compensation (0 = off)
  settle_time: 2.0          # [s] balancing before the task clock and the metrics start
