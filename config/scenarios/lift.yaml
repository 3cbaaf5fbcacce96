# Lift an unknown payload (paper IV.C): the gripper grasps a 2 kg payload (in the truth model
# only: no controller is told its mass) when the task starts, holds it, then raises it 0.3 m on
# a time-optimal rest-to-rest profile and holds it there.
name: lift
task: lift
duration: 8.0                # [s] task time
robot: ballbot               # models/robots/ballbot.yaml
initial:                     # planning dof -> value at t = 0 [rad] (over the robot's pose)
  shoulder_yaw: 0.0
  shoulder_pitch: 0.7
  elbow: 0.8                   # [rad] grasp point about 0.9 m high, lifted to 1.2 m
  base_pitch: 0.0
  base_roll: 0.0
interaction:
  direction: [0.0, 0.0, 1.0] # v: up
  payload_mass: 2.0          # [kg] truth only, grasped at task start
lift:
  height: 0.3                # [m]
  start: 1.0                 # [s] task time when the rise starts
  max_velocity: 0.1          # [m/s]
  max_acceleration: 0.2      # [m/s^2]
  position_weight: 1.0e5     # [1/m^2]
  orientation_weight: 50.0   # [-]
loop:
  mpc_period: 0.005          # [s]
  mpc_latency: 0.0           # [s]
  log_period: 0.01           # [s]
  fall_tilt_deg: 30.0        # [deg]
  offset_observer_gain: 5.0  # [1/s] frozen when the task starts
  settle_time: 2.0           # [s]
