foreach(t robot_model inverse_dynamics_derivatives forward_dynamics actuation frame_kinematics
          generalized_momentum allocation environment_dynamics all_finite)
  aimpc_add_test(model_${t}_test SOURCES ${t}_test.cpp LIBS aimpc::model)
endforeach()
