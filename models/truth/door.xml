<!-- Door scene (issue 6): the truth ballbot manipulator and a hinged door in a frame, unknown to
     every controller. Units: SI (lengths [m], masses [kg], angles [rad]).

     World: the robot faces +x, its ball starts at the origin; with the arm at shoulder_yaw 0,
     shoulder_pitch 0.3, elbow 0.6 and the base upright its grasp site is at (0.402, 0, 1.160),
     where the handle (site "door_handle") is.

     Leaf frame (body "door_leaf", joint "door_hinge" about its z axis): origin on the hinge
     axis at floor level, at world (0.402, 0.75, 0); at angle 0 (closed) its axes are the
     world's: x points away from the robot (the side the door opens toward), +y from the free
     edge toward the hinge (the robot's left), z up. The hinge axis lies in the handle's plane
     x = 0, so handle(theta) = hinge + r [sin theta, -cos theta] with r = 0.75 exactly, and the
     door opens (theta > 0) away from the robot, toward +x. A stop at theta = 0 keeps the door
     from swinging toward the robot.
       leaf slab: 0.04 thick (x 0.05..0.09, 5 cm behind the handle), 0.85 wide (y -0.85..0,
         the handle 0.10 m from the free edge), 2.0 high (z 0.01..2.01), 10 kg uniform;
       box "door_box" (0.2 m cube, uniform) behind the leaf at (0.19, -0.55, 0.9): 1.5 kg here
         (light door), 4.2 kg for the heavy door (sim::heavyDoorParameters()).
     Hinge (light door): damping 18 N m s/rad, Coulomb friction (frictionloss) 5 N m, no spring:
     opening at 0.25 rad/s takes 12.7 N tangential force at the handle (13.6 N peak over the
     nominal 70 deg profile, 0.25 rad/s, 0.25 rad/s^2). The heavy door (4.2 kg box, damping
     30 N m s/rad, frictionloss 9.5 N m) is an override, not a file: 22.7 N (23.8 N peak).

     Frame (world geoms "door_frame_*", contype 0 / conaffinity 2: they collide with the robot's
     body and arm geoms, contype 2, but not with the floor, the ball or the leaf), depth
     x 0.44..0.54 around the closed leaf: latch post y -0.21..-0.11, hinge post y 0.76..0.86,
     lintel z 2.02..2.30 between them, walls beyond the posts (y -1.5..-0.21 and 0.86..2.0)
     up to z 2.30. Clear opening y -0.11..0.76 below z 2.02. The leaf, the handle and the box
     never collide with anything (contype/conaffinity 0): only frame contacts count.

     The equality "grasp" (connect, inactive when compiled) ties the gripper's grasp point to
     the leaf; aimpc activates it at the start of the task with eq_data filled from the current
     poses (see push.xml). -->
<mujoco model="ballbot_door">
  <compiler angle="radian"/>
  <option timestep="0.001" cone="elliptic" gravity="0 0 -9.81"/>

  <include file="../common/params.xml"/>
  <include file="../common/defaults.xml"/>

  <default>
    <!-- door frame: collides with robot geoms (contype 2) only -->
    <default class="door_frame">
      <geom type="box" contype="0" conaffinity="2" condim="3" group="2" rgba="0.85 0.82 0.75 1"/>
    </default>
    <!-- leaf, handle, box: visual only -->
    <default class="door_visual">
      <geom contype="0" conaffinity="0" group="2" rgba="0.55 0.35 0.2 1"/>
    </default>
  </default>

  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <!-- floor: contype/conaffinity 1; condim 3 here, the ball (priority 1) sets condim 6 -->
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="1" condim="3"
          rgba="0.6 0.6 0.6 1"/>
    <include file="robot.xml"/>

    <!-- frame: box geoms, pos = centre, size = half extents -->
    <geom name="door_frame_post_right" class="door_frame" pos="0.49 -0.16 1.15"
          size="0.05 0.05 1.15" rgba="0.45 0.45 0.5 1"/>
    <geom name="door_frame_post_left" class="door_frame" pos="0.49 0.81 1.15" size="0.05 0.05 1.15"
          rgba="0.45 0.45 0.5 1"/>
    <geom name="door_frame_lintel" class="door_frame" pos="0.49 0.325 2.16" size="0.05 0.435 0.14"
          rgba="0.45 0.45 0.5 1"/>
    <geom name="door_frame_wall_right" class="door_frame" pos="0.49 -0.855 1.15"
          size="0.05 0.645 1.15"/>
    <geom name="door_frame_wall_left" class="door_frame" pos="0.49 1.43 1.15"
          size="0.05 0.57 1.15"/>

    <!-- the leaf on its hinge (see the leaf frame above) -->
    <body name="door_leaf" pos="0.402 0.75 0">
      <joint name="door_hinge" type="hinge" pos="0 0 0" axis="0 0 1" limited="true"
             range="0 2.0" damping="18" frictionloss="5" stiffness="0" armature="0"/>
      <!-- uniform 10 kg slab 0.04 x 0.85 x 2.0: I = m/12 (b^2 + c^2) about its centre -->
      <inertial pos="0.07 -0.425 1.01" mass="10"
                diaginertia="3.93541666666667 3.33466666666667 0.603416666666667"/>
      <geom name="door_leaf_geom" class="door_visual" type="box" pos="0.07 -0.425 1.01"
            size="0.02 0.425 1.0"/>
      <!-- handle: a vertical bar at the grasp point on two standoffs from the leaf face -->
      <site name="door_handle" pos="0 -0.75 1.16" size="0.015" rgba="0 1 0 1"/>
      <geom name="door_handle_bar" class="door_visual" type="cylinder"
            fromto="0 -0.75 1.09 0 -0.75 1.23" size="0.012" rgba="0.75 0.75 0.7 1"/>
      <geom name="door_handle_standoff_bottom" class="door_visual" type="capsule"
            fromto="0 -0.75 1.10 0.05 -0.75 1.10" size="0.008" rgba="0.75 0.75 0.7 1"/>
      <geom name="door_handle_standoff_top" class="door_visual" type="capsule"
            fromto="0 -0.75 1.22 0.05 -0.75 1.22" size="0.008" rgba="0.75 0.75 0.7 1"/>
      <!-- hinge knuckles on the axis, with straps to the leaf face (visual) -->
      <geom name="door_hinge_knuckle_bottom" class="door_visual" type="cylinder"
            fromto="0 0 0.25 0 0 0.37" size="0.012" rgba="0.3 0.3 0.3 1"/>
      <geom name="door_hinge_knuckle_top" class="door_visual" type="cylinder"
            fromto="0 0 1.65 0 0 1.77" size="0.012" rgba="0.3 0.3 0.3 1"/>
      <geom name="door_hinge_strap_bottom" class="door_visual" type="box" pos="0.025 -0.03 0.31"
            size="0.025 0.03 0.05" rgba="0.3 0.3 0.3 1"/>
      <geom name="door_hinge_strap_top" class="door_visual" type="box" pos="0.025 -0.03 1.71"
            size="0.025 0.03 0.05" rgba="0.3 0.3 0.3 1"/>
      <!-- extra box fixed behind the leaf; uniform 0.2 m cube: I = m s^2 / 6 -->
      <body name="door_box" pos="0.19 -0.55 0.9">
        <inertial pos="0 0 0" mass="1.5" diaginertia="0.01 0.01 0.01"/>
        <geom name="door_box_geom" class="door_visual" type="box" size="0.1 0.1 0.1"
              rgba="0.2 0.5 0.8 1"/>
      </body>
    </body>
  </worldbody>

  <equality>
    <!-- anchor: the grasp point in the gripper frame; the leaf-frame point is filled at run time -->
    <connect name="grasp" body1="gripper" body2="door_leaf" anchor="0 0 0.15" active="false"/>
  </equality>

  <!-- actuator order: wheel_0..2, shoulder_yaw_motor, shoulder_pitch_motor, elbow_motor, wrist_servo -->
  <include file="robot_actuators.xml"/>
  <include file="../common/arm_actuators.xml"/>
  <actuator>
    <!-- wrist roll position servo: target angle [rad], kp [N m/rad] -->
    <position name="wrist_servo" joint="wrist_roll" kp="20" ctrllimited="true" ctrlrange="-2.8 2.8"/>
  </actuator>
</mujoco>
