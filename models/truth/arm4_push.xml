<!-- Push scene for the fixed-base 4-joint arm "arm4": the truth arm (as truth/arm4.xml) and a
     cart on a rail along world x in front of it, unknown to every controller.
     Units: SI (lengths [m], masses [kg], angles [rad], forces [N], damping [N s/m]).

     Initial pose (keyframe "push_start", also the pose the handle was placed for):
       shoulder_yaw 0, shoulder_pitch 0.3, elbow 1.5, wrist_pitch -0.2 [rad], cart_slide 0 [m].
     The grasp site is then at world (0.515535193960, 0, 1.012703200110), the forearm points
     forward and slightly down (1.8 rad from vertical), the gripper nearly horizontal (1.6 rad),
     and the wrist is 0.48 m from the shoulder pitch axis (reach 0.65 m): room to push and to
     pull along x. The handle (site "cart_handle") is exactly there at cart_slide = 0.

     Cart (body "cart", joint "cart_slide"): its frame is the world's; the slide moves it along
     world x. 2.0 kg, rail damping 10 N s/m, Coulomb friction (frictionloss) 3 N, no armature,
     no limits: a steady push at v takes 3 + 10 v N (about 4.5 N at 0.15 m/s); a constant force
     F > 3 N gives the steady speed (F - 3) / 10 m/s (time constant 2.0 / 10 = 0.2 s). The cart
     never collides with anything (contype/conaffinity 0).

     The equality "grasp" (connect, inactive when compiled) ties the gripper's grasp point
     (anchor = site "grasp" in the gripper frame) to the cart; aimpc activates it at the start
     of the task with eq_data filled from the current poses (the compiled cart-frame point is
     that of the zero pose, arm straight up). -->
<mujoco model="arm4_push">
  <compiler angle="radian"/>
  <!-- timestep [s]; gravity [m/s^2] -->
  <option timestep="0.001" gravity="0 0 -9.81"/>

  <include file="../common/defaults.xml"/>

  <default>
    <!-- cart, handle, rail: visual only -->
    <default class="cart_visual">
      <geom contype="0" conaffinity="0" group="2" rgba="0.2 0.5 0.8 1"/>
    </default>
  </default>

  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <!-- floor at z = 0 [m]: contype/conaffinity 1 -->
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="1" condim="3"
          rgba="0.6 0.6 0.6 1"/>
    <include file="../common/arm4_arm.xml"/>

    <!-- rail (visual): 2 m along x (x 0.2..2.2), 0.09 below the handle, under the cart box -->
    <geom name="cart_rail" class="cart_visual" type="box" pos="1.2 0 0.922703200110"
          size="1.0 0.02 0.01" rgba="0.4 0.4 0.4 1"/>

    <!-- the cart: its frame is the world's (the slide moves it along x) -->
    <body name="cart" pos="0 0 0">
      <joint name="cart_slide" type="slide" axis="1 0 0" damping="10" frictionloss="3"
             armature="0" limited="false"/>
      <!-- 2.0 kg at the box centre, 0.15 in front of the handle -->
      <inertial pos="0.665535193960 0 1.012703200110" mass="2.0" diaginertia="0.05 0.05 0.05"/>
      <geom name="cart_box" class="cart_visual" type="box" pos="0.665535193960 0 1.012703200110"
            size="0.1 0.15 0.07"/>
      <!-- handle: a vertical bar through the grasp point (between the fingers), on two
           standoffs from the box's back face (0.05 behind it) -->
      <site name="cart_handle" pos="0.515535193960 0 1.012703200110" size="0.015" rgba="0 1 0 1"/>
      <geom name="cart_handle_bar" class="cart_visual" type="capsule" size="0.012"
            fromto="0.515535193960 0 0.952703200110 0.515535193960 0 1.072703200110"/>
      <geom name="cart_handle_standoff_bottom" class="cart_visual" type="capsule" size="0.01"
            fromto="0.515535193960 0 0.962703200110 0.565535193960 0 0.962703200110"/>
      <geom name="cart_handle_standoff_top" class="cart_visual" type="capsule" size="0.01"
            fromto="0.515535193960 0 1.062703200110 0.565535193960 0 1.062703200110"/>
    </body>
  </worldbody>

  <equality>
    <!-- anchor [m]: the grasp point in the gripper frame; the cart-frame point is filled at run time -->
    <connect name="grasp" body1="gripper" body2="cart" anchor="0 0 0.12" active="false"/>
  </equality>

  <!-- actuator order = planning input order: shoulder_yaw_motor, shoulder_pitch_motor,
       elbow_motor, wrist_pitch_motor -->
  <include file="../common/arm4_actuators.xml"/>

  <keyframe>
    <!-- qpos = [shoulder_yaw, shoulder_pitch, elbow, wrist_pitch, cart_slide] [rad, m] -->
    <key name="push_start" qpos="0 0.3 1.5 -0.2 0"/>
  </keyframe>
</mujoco>
