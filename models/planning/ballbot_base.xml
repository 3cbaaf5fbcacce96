<!-- Planning model of the arm-less ballbot (the base of the manipulator, public ETH ballbot
     values): 10 states, 3 wheel torques; `aimpc bench mpc --problem ballbot-base`.
     Otherwise as planning/ballbot.xml: no contacts, the ball is two slide joints (ball
     spin inertia folded into the slide armature), base orientation = ZYX Euler angles
     about the ball centre. Units: SI. qpos = [ball_x, ball_y, base_yaw, base_pitch, base_roll] -->
<mujoco model="ballbot_base_planning">
  <compiler angle="radian"/>
  <option timestep="0.001" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>

  <include file="../common/params.xml"/>
  <include file="../common/defaults.xml"/>

  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <body name="ball" pos="0 0 0.125">
      <!-- ball centre translation [m]; armature = I_b / R_b^2 = 0.0166 / 0.015625 [kg] -->
      <joint name="ball_x" type="slide" axis="1 0 0" limited="false" armature="1.0624" damping="0"/>
      <joint name="ball_y" type="slide" axis="0 1 0" limited="false" armature="1.0624" damping="0"/>
      <inertial pos="0 0 0" mass="2.65" diaginertia="0.0166 0.0166 0.0166"/>
      <geom name="ball_geom" class="no_collision" type="sphere" size="0.125" rgba="0.8 0.3 0.1 1"/>
      <!-- base frame origin = ball centre; ZYX Euler angles [rad] -->
      <body name="base" pos="0 0 0">
        <joint name="base_yaw" type="hinge" pos="0 0 0" axis="0 0 1" limited="false" armature="0" damping="0"/>
        <joint name="base_pitch" type="hinge" pos="0 0 0" axis="0 1 0" limited="false" armature="0" damping="0"/>
        <joint name="base_roll" type="hinge" pos="0 0 0" axis="1 0 0" limited="false" armature="0" damping="0"/>
        <include file="../common/base_body.xml"/>
      </body>
    </body>
  </worldbody>

  <!-- actuator order: wheel_0..2 -->
  <actuator>
    <!-- placeholders (gear 0): the omniwheel map is configuration-dependent and is
         applied by aimpc through qfrc_applied; ctrl = wheel torque [N m] -->
    <motor name="wheel_0" joint="base_yaw" gear="0 0 0 0 0 0" ctrllimited="true" ctrlrange="-10 10"/>
    <motor name="wheel_1" joint="base_yaw" gear="0 0 0 0 0 0" ctrllimited="true" ctrlrange="-10 10"/>
    <motor name="wheel_2" joint="base_yaw" gear="0 0 0 0 0 0" ctrllimited="true" ctrlrange="-10 10"/>
  </actuator>
</mujoco>
