aimpc_add_test(control_state_estimator_test SOURCES state_estimator_test.cpp
  LIBS aimpc::control aimpc::sim)
aimpc_add_test(control_task_reference_test SOURCES task_reference_test.cpp LIBS aimpc::control aimpc::sim)
aimpc_add_test(control_mode_machine_test SOURCES mode_machine_test.cpp LIBS aimpc::control)
aimpc_add_test(control_whole_body_controller_test SOURCES whole_body_controller_test.cpp
  LIBS aimpc::control aimpc::sim aimpc::config)
aimpc_add_test(control_door_pd_frame_test SOURCES door_pd_frame_test.cpp
  LIBS aimpc::control aimpc::sim aimpc::config)
aimpc_add_test(control_fallback_balancer_test SOURCES fallback_balancer_test.cpp
  LIBS aimpc::control aimpc::sim)
aimpc_add_test(control_safety_supervisor_test SOURCES safety_supervisor_test.cpp LIBS aimpc::control)
aimpc_add_test(control_mpc_driver_test SOURCES mpc_driver_test.cpp LIBS aimpc::control)
