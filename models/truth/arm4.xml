<!-- Truth (simulation) model of the fixed-base 4-joint arm "arm4": the same arm as
     planning/arm4.xml (both include ../common/arm4_arm.xml and ../common/arm4_actuators.xml),
     plus a floor. The robot geoms (contype 2, conaffinity 0) never touch the floor.
     Units: SI (m, kg, s, rad, N, N m).
     qpos = qvel = [shoulder_yaw, shoulder_pitch, elbow, wrist_pitch]  [rad, rad/s]
     actuators (same names and order as the planning inputs): shoulder_yaw_motor,
     shoulder_pitch_motor, elbow_motor, wrist_pitch_motor  [N m], limits 40, 40, 20, 10 N m. -->
<mujoco model="arm4_truth">
  <compiler angle="radian"/>
  <!-- timestep [s]; gravity [m/s^2] -->
  <option timestep="0.001" gravity="0 0 -9.81"/>

  <include file="../common/defaults.xml"/>

  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <!-- floor at z = 0 [m]: contype/conaffinity 1 -->
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="1" condim="3"
          rgba="0.6 0.6 0.6 1"/>
    <include file="../common/arm4_arm.xml"/>
  </worldbody>

  <include file="../common/arm4_actuators.xml"/>
</mujoco>
