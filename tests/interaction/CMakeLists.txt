aimpc_add_test(interaction_momentum_observer_test SOURCES momentum_observer_test.cpp
  LIBS aimpc::interaction aimpc::solver aimpc::sim)
aimpc_add_test(interaction_impedance_pd_test SOURCES impedance_pd_test.cpp
  LIBS aimpc::interaction)
aimpc_add_test(interaction_environment_kalman_filter_test
  SOURCES environment_kalman_filter_test.cpp LIBS aimpc::interaction)
aimpc_add_test(interaction_mrac_law_test SOURCES mrac_law_test.cpp LIBS aimpc::interaction)
aimpc_add_test(interaction_augmented_jacobian_force_test SOURCES augmented_jacobian_force_test.cpp
  LIBS aimpc::interaction aimpc::sim)
aimpc_add_test(interaction_controller_test SOURCES interaction_controller_test.cpp LIBS aimpc::interaction)
aimpc_add_test(interaction_task_frame_test SOURCES task_frame_test.cpp LIBS aimpc::interaction)
