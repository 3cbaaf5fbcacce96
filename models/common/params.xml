<!-- Physical parameters of the ballbot, read by the aimpc C++ code through
     mj_name2id(m, mjOBJ_NUMERIC, ...). Included by both top-level models. -->
<mujoco>
  <custom>
    <!-- ball radius R_b [m] -->
    <numeric name="aimpc_ball_radius" data="0.125"/>
    <!-- ball moment of inertia about any axis through its centre I_b [kg m^2] -->
    <numeric name="aimpc_ball_inertia" data="0.0166"/>
    <!-- omniwheel radius r_w [m] -->
    <numeric name="aimpc_wheel_radius" data="0.064"/>
    <!-- zenith angle a of the omniwheel contact normals n_i from the base z axis [rad] (pi/4) -->
    <numeric name="aimpc_wheel_zenith" data="0.785398163397448"/>
    <!-- azimuth angles b_i of the three omniwheels about the base z axis, from base x [rad] (0, 2pi/3, 4pi/3) -->
    <numeric name="aimpc_wheel_azimuth" data="0 2.0943951023931953 4.1887902047863905"/>
    <!-- maximum motor torque of each omniwheel [N m] -->
    <numeric name="aimpc_wheel_torque_limit" data="10"/>
  </custom>
</mujoco>
