<!-- Default classes shared by the truth and planning models.
     Collision bits: floor contype=1 conaffinity=1; ball contype=1 conaffinity=1;
     robot body geoms contype=2 conaffinity=0 (they never touch the floor or the
     ball, but obstacles with conaffinity=2, e.g. door frames, collide with them).
     All bodies have explicit <inertial>, so geom sizes do not change the dynamics. -->
<mujoco>
  <default>
    <!-- visual / collision geoms of the robot body (base, arm, gripper) -->
    <default class="robot_visual">
      <geom contype="2" conaffinity="0" group="1" condim="3" rgba="0.7 0.7 0.75 1"/>
    </default>
    <!-- purely visual geoms that never collide (planning model ball) -->
    <default class="no_collision">
      <geom contype="0" conaffinity="0" group="1"/>
    </default>
    <!-- arm hinge joints: rotor armature 0.005 kg m^2 (est.), no damping -->
    <default class="arm_joint">
      <joint type="hinge" limited="true" armature="0.005" damping="0"/>
    </default>
  </default>
</mujoco>
