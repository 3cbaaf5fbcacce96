# The fixed-base 4-joint arm (models/robots/arm4.yaml) moves its grasp point along a straight
# line out and back: the ballbot's reach task on another robot.
name: arm4_reach
task: reach
duration: 7.0                # [s]
robot: arm4                  # models/robots/arm4.yaml
reach:
  offset: [0.15, 0.1, 0.1]   # [m] world displacement of the grasp point at the far end
  period: 5.0                # [s] out in period / 2, back in period / 2 (quintic each way)
  start: 1.0                 # [s] when the motion starts
  position_weight: 1.0e5     # [1/m^2] end-effector position weight of the MPC cost
  orientation_weight: 5.0    # [-] (4 joints cannot hold the full orientation on the line)
loop:
  mpc_period: 0.005          # [s]
  mpc_latency: 0.0           # [s]
  log_period: 0.01           # [s]
  fall_tilt_deg: 30.0        # [deg] (no base: never a fall)
  offset_observer_gain: 5.0  # [1/s] model-offset compensation (0 = off)
  settle_time: 0.5           # [s] holding the start pose before the task clock starts
