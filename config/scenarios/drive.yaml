# Move the base 1 m and stop (issue 4).
name: drive
task: drive
duration: 8.0                # [s]
robot: ballbot               # models/robots/ballbot.yaml
initial:                     # planning dof -> value at t = 0 [rad] (over the robot's pose)
  shoulder_yaw: 0.0
  shoulder_pitch: 0.3
  elbow: 0.6
  base_pitch: 0.0
  base_roll: 0.0
drive:
  goal: [1.0, 0.0]           # [m] world x, y of the ball centre (starts at the origin)
  move_time: 4.0             # [s] rest-to-rest quintic from the start to the goal
loop:
  mpc_period: 0.005          # [s]
  mpc_latency: 0.0           # [s]
  log_period: 0.01           # [s]
  fall_tilt_deg: 30.0        # [deg]
  offset_observer_gain: 5.0  # [1/s] model-offset compensation (0 = off)
  settle_time: 2.0          # [s] balancing before the task clock and the metrics start
