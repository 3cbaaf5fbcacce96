<!-- Contents of body "base" (everything except its joints), shared by the truth
     and planning models. Base frame: origin at the BALL CENTRE, z up, x forward.
     Lengths [m], masses [kg], inertias [kg m^2], angles [rad].
     At zero joint angles the arm points straight up; positive shoulder_pitch and
     elbow tilt it towards +x. The gripper's first child is an include of
     wrist_joint.xml, which MuJoCo resolves relative to the TOP-LEVEL file's
     directory: truth/wrist_joint.xml adds the wrist_roll hinge,
     planning/wrist_joint.xml adds nothing (gripper rigid on the forearm). -->
<mujoco>
  <include file="../common/base_body.xml"/>
  <include file="../common/arm.xml"/>
</mujoco>
