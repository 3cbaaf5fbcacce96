<!-- arm4 joint torque motors, shared by planning/arm4.xml and truth/arm4.xml (so both have the
     same inputs in the same order: the joint order). gear 1: ctrl = joint torque [N m];
     ctrlrange = the torque limit [N m] (est.), symmetric. -->
<mujoco>
  <actuator>
    <motor name="shoulder_yaw_motor" joint="shoulder_yaw" gear="1" ctrllimited="true" ctrlrange="-40 40"/>
    <motor name="shoulder_pitch_motor" joint="shoulder_pitch" gear="1" ctrllimited="true" ctrlrange="-40 40"/>
    <motor name="elbow_motor" joint="elbow" gear="1" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="wrist_pitch_motor" joint="wrist_pitch" gear="1" ctrllimited="true" ctrlrange="-10 10"/>
  </actuator>
</mujoco>
