# Open the light door of models/truth/door.xml to 70 deg (paper IV.B): the gripper grasps the
# handle when the task starts; the door EKF estimates hinge, radius and angle from the gripper;
# the door-angle reference is the time-optimal profile re-planned every tick. Light door: 1.5 kg
# box, hinge damping 18 N m s/rad, friction 5 N m (about 12.7 N at the handle at 0.25 rad/s).
name: door_light
task: door
scene: door                  # models/truth/door.xml
duration: 9.0                # [s] task time (the profile takes 5.9 s)
robot: ballbot               # models/robots/ballbot.yaml
initial:                     # planning dof -> value at t = 0 [rad] (over the robot's pose)
  shoulder_yaw: 0.0
  shoulder_pitch: 0.3
  elbow: 0.6
  base_pitch: 0.0
  base_roll: 0.0
interaction:
  direction: [1.0, 0.0, 0.0] # unused by the door (v is the estimated arc's tangent)
  # The hinge holds the handle across v: the MPC model's guide (see push.yaml).
  guide_mass: 50.0           # [kg]
  guide_stiffness: 2000.0    # [N/m]
  guide_damping: 400.0       # [N s/m]
door:
  target_deg: 70.0           # [deg]
  max_rate: 0.25             # [rad/s]
  max_acceleration: 0.25     # [rad/s^2]
  nominal_radius: 0.75       # [m] the EKF's prior radius
  ball_arc: true             # the ball follows the handle's arc (clears the frame)
  ball_weight: 1000.0        # [1/m^2] MPC weight of the ball position (default 100)
  # handle_height: 0.96      # [m] the handle's height as the task is told it; set = an
                             # approach first (the grasp point moves there, gripper open)
  # approach_time: 2.0       # [s] its duration (default 2.0), added before the door plan
  # scene:                   # the truth door (the robot is not told): optional overrides
  #   handle_height: 0.96    # [m] in 0.3..2.0, on the leaf (door.xml: 1.16, the gripper's)
  #   hinge_side: left       # left | right
  #   yaw_deg: 0.0           # [deg] in -60..60, about the handle
  position_weight: 1.0e5     # [1/m^2]
  orientation_weight: 50.0   # [-]
loop:
  mpc_period: 0.005          # [s]
  mpc_latency: 0.0           # [s]
  log_period: 0.01           # [s]
  fall_tilt_deg: 30.0        # [deg]
  offset_observer_gain: 5.0  # [1/s] frozen when the task starts
  settle_time: 2.0           # [s]
