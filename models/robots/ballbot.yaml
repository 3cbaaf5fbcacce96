# The shipped robot: a ballbot (a base balancing on a ball driven by three omniwheels) with a
# 3-joint arm and a wrist roll (DESIGN.md section 4). A robot description names what the code
# needs to find in the robot's MJCF pair; paths are relative to this file.
name: ballbot
truth_model: ../truth/ballbot.xml       # the simulation model (free ball, contacts)
planning_model: ../planning/ballbot.xml # the controller's model (sim::buildRobotModel)
grasp_frame: grasp       # a site of the truth model and a frame of the planning model
gripper_body: gripper    # truth body holding the grasp site (grasps connect to it)
base_body: base          # truth body that the profile's mass/COM mismatch changes ("" = none)
wrist_servo: wrist_servo # truth position actuator held at 0 rad (planning: rigid; "" = none)
initial_pose:            # planning dof -> value at t = 0 [rad]; others 0; scenarios override
  shoulder_yaw: 0.0
  shoulder_pitch: 0.3
  elbow: 0.6
