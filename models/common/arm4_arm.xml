<!-- The fixed-base 4-joint arm "arm4" (pedestal + arm), shared by planning/arm4.xml and
     truth/arm4.xml and included inside their <worldbody>. Every value is our own estimate
     (est.), not measured data.
     Units: lengths and positions [m], masses [kg], inertias [kg m^2] (about the body COM, in the
     body frame), angles and joint ranges [rad], armature [kg m^2] (reflected rotor inertia).

     World: z up, floor at z = 0, the robot faces +x. At zero joint angles the arm points
     straight up; positive shoulder_pitch, elbow and wrist_pitch tilt it towards +x (all three
     about the body y axis); shoulder_yaw turns it about the vertical z axis.
       pedestal (fixed to the world, no joint): column from the floor to z = 0.70
       shoulder   joint shoulder_yaw   at z = 0.70 (axis z)
       upper_arm  joint shoulder_pitch at z = 0.75 (axis y), link 0.35, 1.5 kg
       forearm    joint elbow          0.35 above the shoulder pitch axis (axis y), link 0.30, 1.0 kg
       gripper    joint wrist_pitch    0.30 above the elbow (axis y), wrist + gripper 0.6 kg,
                  site "grasp" 0.12 past the wrist along the gripper axis
     No damping, stiffness or friction on the joints (the planning dynamics has none). -->
<mujoco>
  <!-- pedestal: fixed to the world, so its mass and inertia never enter the dynamics -->
  <body name="pedestal" pos="0 0 0">
    <inertial pos="0 0 0.35" mass="15" diaginertia="0.65 0.65 0.08"/>
    <geom name="pedestal_foot" class="robot_visual" type="cylinder" fromto="0 0 0 0 0 0.03" size="0.18"/>
    <geom name="pedestal_column" class="robot_visual" type="cylinder" fromto="0 0 0.03 0 0 0.70" size="0.07"/>

    <!-- shoulder yaw housing: 1.0 kg cylinder r 0.06, h 0.05 -->
    <body name="shoulder" pos="0 0 0.70">
      <joint name="shoulder_yaw" type="hinge" axis="0 0 1" limited="true" range="-2.8 2.8"
             armature="0.01" damping="0"/>
      <inertial pos="0 0 0.025" mass="1.0" diaginertia="0.0011 0.0011 0.0018"/>
      <geom name="shoulder_geom" class="robot_visual" type="cylinder" fromto="0 0 0 0 0 0.05" size="0.06"/>

      <!-- upper arm: 1.5 kg, 0.35 long, COM at mid-length (rod r 0.04) -->
      <body name="upper_arm" pos="0 0 0.05">
        <joint name="shoulder_pitch" type="hinge" axis="0 1 0" limited="true" range="-1.6 2.0"
               armature="0.01" damping="0"/>
        <inertial pos="0 0 0.175" mass="1.5" diaginertia="0.0159 0.0159 0.0012"/>
        <geom name="upper_arm_geom" class="robot_visual" type="capsule" fromto="0 0 0 0 0 0.35" size="0.04"/>

        <!-- forearm: 1.0 kg, 0.30 long, COM at mid-length (rod r 0.035) -->
        <body name="forearm" pos="0 0 0.35">
          <joint name="elbow" type="hinge" axis="0 1 0" limited="true" range="-0.3 2.6"
                 armature="0.005" damping="0"/>
          <inertial pos="0 0 0.15" mass="1.0" diaginertia="0.0078 0.0078 0.0006"/>
          <geom name="forearm_geom" class="robot_visual" type="capsule" fromto="0 0 0 0 0 0.30" size="0.035"/>

          <!-- wrist + gripper: 0.6 kg, COM 0.06 past the wrist axis -->
          <body name="gripper" pos="0 0 0.30">
            <joint name="wrist_pitch" type="hinge" axis="0 1 0" limited="true" range="-1.8 1.8"
                   armature="0.002" damping="0"/>
            <inertial pos="0 0 0.06" mass="0.6" diaginertia="0.0012 0.0010 0.0006"/>
            <!-- wrist frame origin marker (gripper body origin, on the wrist_pitch axis) -->
            <site name="wrist" pos="0 0 0" size="0.01" group="3"/>
            <!-- palm and two fingers (visual sizes) -->
            <geom name="palm" class="robot_visual" type="box" pos="0 0 0.03" size="0.03 0.05 0.02"/>
            <geom name="finger_left" class="robot_visual" type="box" pos="0 0.04 0.09" size="0.012 0.008 0.04"/>
            <geom name="finger_right" class="robot_visual" type="box" pos="0 -0.04 0.09" size="0.012 0.008 0.04"/>
            <!-- grasp point: 0.12 past the wrist along the gripper axis -->
            <site name="grasp" pos="0 0 0.12" size="0.01" rgba="1 0 0 1"/>
          </body>
        </body>
      </body>
    </body>
  </body>
</mujoco>
