<!-- Contents of body "base" (everything except its joints), shared by the truth
     and planning models. Base frame: origin at the BALL CENTRE, z up, x forward.
     Lengths [m], masses [kg], inertias [kg m^2], angles [rad].
     At zero joint angles the arm points straight up; positive shoulder_pitch and
     elbow tilt it towards +x. The gripper's first child is an include of
     wrist_joint.xml, which MuJoCo resolves relative to the TOP-LEVEL file's
     directory: truth/wrist_joint.xml adds the wrist_roll hinge,
     planning/wrist_joint.xml adds nothing (gripper rigid on the forearm). -->
<mujoco>
  <!-- base (body, drive, battery) without ball: 18.66 kg, CoM 0.1956 m above ball centre -->
  <inertial pos="0 0 0.1956" mass="18.66" diaginertia="1.80 1.80 0.167"/>
  <!-- body shell: cylinder radius 0.15, from 0.15 to 0.45 above the ball centre (est.) -->
  <geom name="base_body" class="robot_visual" type="cylinder" fromto="0 0 0.15 0 0 0.45" size="0.15"/>
  <!-- omniwheels (visual): radius 0.064, centre at (R_b + r_w) n_i, axle along n_i x d_i -->
  <geom name="wheel_0_geom" class="robot_visual" type="cylinder" size="0.064"
        fromto="0.1478 0.0000 0.1195 0.1195 0.0000 0.1478" rgba="0.2 0.2 0.2 1"/>
  <geom name="wheel_1_geom" class="robot_visual" type="cylinder" size="0.064"
        fromto="-0.0739 0.1280 0.1195 -0.0598 0.1035 0.1478" rgba="0.2 0.2 0.2 1"/>
  <geom name="wheel_2_geom" class="robot_visual" type="cylinder" size="0.064"
        fromto="-0.0739 -0.1280 0.1195 -0.0598 -0.1035 0.1478" rgba="0.2 0.2 0.2 1"/>

  <!-- arm -->
  <body name="shoulder" pos="0 0 0.45">
    <joint name="shoulder_yaw" class="arm_joint" axis="0 0 1" range="-2.6 2.6"/>
    <inertial pos="0 0 0.03" mass="1.2" diaginertia="0.0020 0.0020 0.0015"/>
    <geom name="shoulder_geom" class="robot_visual" type="cylinder" fromto="0 0 0 0 0 0.05" size="0.06"/>

    <body name="upper_arm" pos="0 0 0.05">
      <joint name="shoulder_pitch" class="arm_joint" axis="0 1 0" range="-1.2 2.0"/>
      <inertial pos="0 0 0.15" mass="1.0" diaginertia="0.0078 0.0078 0.0006"/>
      <!-- link length 0.30 along z -->
      <geom name="upper_arm_geom" class="robot_visual" type="capsule" fromto="0 0 0 0 0 0.30" size="0.04"/>

      <body name="forearm" pos="0 0 0.30">
        <joint name="elbow" class="arm_joint" axis="0 1 0" range="-0.3 2.5"/>
        <inertial pos="0 0 0.125" mass="0.6" diaginertia="0.0033 0.0033 0.0003"/>
        <!-- link length 0.25 along z -->
        <geom name="forearm_geom" class="robot_visual" type="capsule" fromto="0 0 0 0 0 0.25" size="0.035"/>

        <body name="gripper" pos="0 0 0.25">
          <include file="wrist_joint.xml"/>
          <inertial pos="0 0 0.08" mass="0.9" diaginertia="0.0025 0.0020 0.0012"/>
          <!-- palm and two fingers (visual sizes est.) -->
          <geom name="palm" class="robot_visual" type="box" pos="0 0 0.04" size="0.03 0.05 0.02"/>
          <geom name="finger_left" class="robot_visual" type="box" pos="0 0.04 0.115" size="0.015 0.008 0.055"/>
          <geom name="finger_right" class="robot_visual" type="box" pos="0 -0.04 0.115" size="0.015 0.008 0.055"/>
          <!-- grasp point: 0.15 m from the wrist along the forearm axis -->
          <site name="grasp" pos="0 0 0.15" size="0.01" rgba="1 0 0 1"/>
        </body>
      </body>
    </body>
  </body>
</mujoco>
