<!-- Planning model: no wrist joint, the gripper is rigid on the forearm.
     Included as the first child of body "gripper" in ../common/base_contents.xml
     (MuJoCo resolves that include relative to planning/ballbot.xml).
     MuJoCo 2.2.2 rejects an include file without any element, so this file
     only adds the "wrist" marker site (also in truth/wrist_joint.xml, so both
     models have the same sites in the same order: wrist, grasp). -->
<mujoco>
  <!-- wrist frame origin (gripper body origin), no dynamics -->
  <site name="wrist" pos="0 0 0" size="0.01" group="3"/>
</mujoco>
