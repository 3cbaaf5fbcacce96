<!-- The ballbot base without the arm: inertial and visual geoms of body "base" (origin at the
     ball centre, z up, x forward). Used by every model; the arm-less planning model
     (planning/ballbot_base.xml) has only this. Lengths [m], masses [kg], inertias [kg m^2]. -->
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
</mujoco>
