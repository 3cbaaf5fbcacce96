aimpc_add_test(sim_robot_model_builder_test SOURCES robot_model_builder_test.cpp LIBS aimpc::sim)
aimpc_add_test(sim_truth_planning_agreement_test SOURCES truth_planning_agreement_test.cpp
  LIBS aimpc::sim)
aimpc_add_test(sim_planning_model_test SOURCES planning_model_test.cpp LIBS aimpc::sim)
aimpc_add_test(sim_closed_loop_test SOURCES closed_loop_test.cpp LIBS aimpc::sim aimpc::config)
aimpc_add_test(sim_door_scene_test SOURCES door_scene_test.cpp LIBS aimpc::sim)
aimpc_add_test(sim_realtime_closed_loop_test SOURCES realtime_closed_loop_test.cpp
  LIBS aimpc::sim aimpc::config PROPERTIES RUN_SERIAL TRUE)
aimpc_add_test(sim_task_reference_test SOURCES task_reference_test.cpp LIBS aimpc::sim)
