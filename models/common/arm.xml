<!-- The 3-joint arm (+ wrist) mounted on the base top, a child tree of body "base".
     The gripper's first child is an include of wrist_joint.xml, resolved relative to the
     TOP-LEVEL file's directory (truth: wrist_roll hinge; planning: none). -->
<mujoco>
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
