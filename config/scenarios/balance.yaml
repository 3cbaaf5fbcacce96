# Hold position for 20 s (issue 4). Every key is required unless marked optional.
name: balance
task: balance                # balance | drive | reach
duration: 20.0               # [s] simulated time
robot: ballbot               # models/robots/ballbot.yaml
initial:                     # planning dof -> value at t = 0 [rad] (over the robot's pose)
  shoulder_yaw: 0.0
  shoulder_pitch: 0.0
  elbow: 0.0
  base_pitch: 0.0
  base_roll: 0.0
loop:
  mpc_period: 0.005          # [s] between MPC updates (a multiple of the 1 ms sim step)
  mpc_latency: 0.0           # [s] delay from an MPC update to its policy taking effect (sync)
  log_period: 0.01           # [s] between log.csv rows
  fall_tilt_deg: 30.0        # [deg] a base tilt beyond this ends the run as a fall
  offset_observer_gain: 5.0  # [1/s] momentum-observer model-offset compensation (0 = off)
  settle_time: 4.0          # [s] balancing before the task clock and the metrics start
