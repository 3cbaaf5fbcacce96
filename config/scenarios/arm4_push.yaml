# The fixed-base 4-joint arm pushes a cart on a rail (models/truth/arm4_push.xml: 2 kg, 10 N s/m
# rail damping, 3 N friction, all unknown to the controllers) 0.15 m along x on a time-optimal
# profile: the ballbot's push task on another robot.
name: arm4_push
task: push
duration: 4.0                # [s] task time
robot: arm4                  # models/robots/arm4.yaml (its initial pose holds the handle)
scene: arm4_push             # models/truth/arm4_push.xml: the cart and the "grasp" connect
interaction:
  direction: [1.0, 0.0, 0.0] # manipulation direction v (world): along the rail
  # The rail holds the handle across v: the MPC model's guide (see push.yaml).
  guide_mass: 50.0           # [kg]
  guide_stiffness: 2000.0    # [N/m]
  guide_damping: 400.0       # [N s/m]
push:
  distance: 0.15             # [m] (the arm has about 0.21 m of forward reach left)
  max_velocity: 0.1          # [m/s]
  max_acceleration: 0.3      # [m/s^2]
  position_weight: 1.0e5     # [1/m^2]
  orientation_weight: 5.0    # [-]
loop:
  mpc_period: 0.005          # [s]
  mpc_latency: 0.0           # [s]
  log_period: 0.01           # [s]
  fall_tilt_deg: 30.0        # [deg] (no base: never a fall)
  offset_observer_gain: 5.0  # [1/s] frozen when the push starts
  settle_time: 0.5           # [s] holding the handle pose before the grasp
