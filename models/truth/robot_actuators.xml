<!-- Truth model: omniwheel motors (actuators 0..2 of the model).
     Each wheel motor acts on the base_ball joint; the first 3 gear values are the
     torque axis in the base frame per unit wheel torque [N m / N m]:
       gear_i = -(R_b / r_w) (n_i x d_i),
       n_i = [sin a cos b_i, sin a sin b_i, cos a]  (wheel contact normal),
       d_i = [-sin b_i, cos b_i, 0]                 (wheel drive direction),
     with R_b = 0.125, r_w = 0.064, a = pi/4, b_i = 0, 2pi/3, 4pi/3 (params.xml),
     evaluated to 12 significant digits. The ball joint applies the equal and
     opposite torque to the ball. Control = wheel torque [N m], limited to +-10. -->
<mujoco>
  <actuator>
    <motor name="wheel_0" joint="base_ball" ctrllimited="true" ctrlrange="-10 10"
           gear="1.38106793200 0 -1.38106793200 0 0 0"/>
    <motor name="wheel_1" joint="base_ball" ctrllimited="true" ctrlrange="-10 10"
           gear="-0.690533966002 1.19603991347 -1.38106793200 0 0 0"/>
    <motor name="wheel_2" joint="base_ball" ctrllimited="true" ctrlrange="-10 10"
           gear="-0.690533966002 -1.19603991347 -1.38106793200 0 0 0"/>
  </actuator>
</mujoco>
