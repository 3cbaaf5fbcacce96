# A fixed-base 4-joint arm (no ball): the second shipped robot, to show how a robot is brought
# (docs/tutorial.md). Keys as in ballbot.yaml; paths are relative to this file.
name: arm4
truth_model: ../truth/arm4.xml       # pedestal + arm on the floor
planning_model: ../planning/arm4.xml # the same arm, no contacts
grasp_frame: grasp                   # site 0.12 m past the wrist, on body "gripper"
gripper_body: gripper
base_body: ""                        # fixed base: no base mismatch
wrist_servo: ""                      # every joint is actuated and planned
initial_pose:                        # [rad]: the grasp point about 1.0 m up, 0.52 m out
  shoulder_yaw: 0.0
  shoulder_pitch: 0.3
  elbow: 1.5
  wrist_pitch: -0.2
