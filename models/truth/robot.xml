<!-- Truth model robot: free ball + base on a ball joint about the ball centre. -->
<mujoco>
  <body name="ball" pos="0 0 0.125">
    <freejoint name="ball_free"/>
    <!-- ball: 2.65 kg, I_b = 0.0166 kg m^2, R_b = 0.125 m -->
    <inertial pos="0 0 0" mass="2.65" diaginertia="0.0166 0.0166 0.0166"/>
    <geom name="ball_geom" type="sphere" size="0.125" contype="1" conaffinity="1"
          condim="6" friction="1 0.1 0.0001" solref="0.002 1" priority="1" rgba="0.8 0.3 0.1 1"/>
    <!-- base frame origin = ball centre -->
    <body name="base" pos="0 0 0">
      <joint name="base_ball" type="ball" damping="0"/>
      <include file="../common/base_contents.xml"/>
    </body>
  </body>
</mujoco>
