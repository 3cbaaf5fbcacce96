<!-- Arm joint torque motors [N m], shared by both models (after wheel_0..2). -->
<mujoco>
  <actuator>
    <motor name="shoulder_yaw_motor" joint="shoulder_yaw" gear="1" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="shoulder_pitch_motor" joint="shoulder_pitch" gear="1" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="elbow_motor" joint="elbow" gear="1" ctrllimited="true" ctrlrange="-15 15"/>
  </actuator>
</mujoco>
