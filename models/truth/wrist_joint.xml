<!-- Truth model: the gripper rolls about the forearm axis. Included as the first
     child of body "gripper" in ../common/base_contents.xml (resolved relative to
     truth/ballbot.xml). Angle [rad], damping [N m s/rad], armature [kg m^2]. -->
<mujoco>
  <joint name="wrist_roll" type="hinge" axis="0 0 1" range="-2.8 2.8" limited="true" damping="0.5" armature="0.002"/>
  <!-- wrist frame origin marker (same as in planning/wrist_joint.xml), no dynamics -->
  <site name="wrist" pos="0 0 0" size="0.01" group="3"/>
</mujoco>
