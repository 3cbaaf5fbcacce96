<!-- Push scene (issue 5): the truth ballbot manipulator and a cart on a rail along world x.
     The cart (2 kg, rail damping 10 N s/m, Coulomb friction 3 N: about 5 N to push it at
     0.15 m/s) is unknown to every controller. The equality "grasp" (connect, inactive when
     compiled) ties the gripper's grasp point to the cart; aimpc activates it at the start of
     the task with eq_data filled from the current poses. Units: SI. -->
<mujoco model="ballbot_push">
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
    <!-- the cart: its frame is the world's (the slide moves it along x); mass near the handle -->
    <body name="cart" pos="0 0 0">
      <joint name="cart_slide" type="slide" axis="1 0 0" damping="10" frictionloss="3"
             armature="0" limited="false"/>
      <inertial pos="0.6 0 1.0" mass="2.0" diaginertia="0.05 0.05 0.05"/>
      <geom name="cart_box" type="box" pos="0.6 0 1.0" size="0.1 0.15 0.05" contype="0"
            conaffinity="0" rgba="0.2 0.5 0.8 1"/>
    </body>
  </worldbody>

  <equality>
    <!-- anchor: the grasp point in the gripper frame; the cart-frame point is filled at run time -->
    <connect name="grasp" body1="gripper" body2="cart" anchor="0 0 0.15" active="false"/>
  </equality>

  <!-- actuator order: wheel_0..2, shoulder_yaw_motor, shoulder_pitch_motor, elbow_motor, wrist_servo -->
  <include file="robot_actuators.xml"/>
  <include file="../common/arm_actuators.xml"/>
  <actuator>
    <!-- wrist roll position servo: target angle [rad], kp [N m/rad] -->
    <position name="wrist_servo" joint="wrist_roll" kp="20" ctrllimited="true" ctrlrange="-2.8 2.8"/>
  </actuator>
</mujoco>
