<!-- Planning model of the fixed-base 4-joint arm "arm4" (used by aimpc): no contacts, no ball,
     no omniwheels, no custom numerics. The arm itself (geometry, inertia, joints, sites) is
     ../common/arm4_arm.xml, shared with truth/arm4.xml; the motors are
     ../common/arm4_actuators.xml. Units: SI (m, kg, s, rad, N, N m).
     qpos = qvel = [shoulder_yaw, shoulder_pitch, elbow, wrist_pitch]  [rad, rad/s]
     inputs = [shoulder_yaw_motor, shoulder_pitch_motor, elbow_motor, wrist_pitch_motor]  [N m],
     limits 40, 40, 20, 10 N m. -->
<mujoco model="arm4_planning">
  <compiler angle="radian"/>
  <!-- timestep [s]; gravity [m/s^2] -->
  <option timestep="0.001" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>

  <include file="../common/defaults.xml"/>

  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <include file="../common/arm4_arm.xml"/>
  </worldbody>

  <include file="../common/arm4_actuators.xml"/>
</mujoco>
