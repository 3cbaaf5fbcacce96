<!-- Truth (simulation) model of the ballbot manipulator: free ball rolling on
     the floor with contacts, base on a ball joint about the ball centre,
     3-DOF arm plus wrist roll. Units: SI (m, kg, s, rad, N, N m). -->
<mujoco model="ballbot_truth">
  <compiler angle="radian"/>
  <option timestep="0.001" cone="elliptic" gravity="0 0 -9.81"/>

  <include file="../common/params.xml"/>
  <include file="../common/defaults.xml"/>

  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <!-- floor: contype/conaffinity 1; condim 3 here, the ball (priority 1) sets condim 6 -->
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="1" condim="3"
          rgba="0.6 0.6 0.6 1"/>
    <include file="robot.xml"/>
  </worldbody>

  <!-- actuator order: wheel_0..2, shoulder_yaw_motor, shoulder_pitch_motor, elbow_motor, wrist_servo -->
  <include file="robot_actuators.xml"/>
  <include file="../common/arm_actuators.xml"/>
  <actuator>
    <!-- wrist roll position servo: target angle [rad], kp [N m/rad] -->
    <position name="wrist_servo" joint="wrist_roll" kp="20" ctrllimited="true" ctrlrange="-2.8 2.8"/>
  </actuator>
</mujoco>
