aimpc_add_test(sim_robot_model_builder_test SOURCES robot_model_builder_test.cpp LIBS aimpc::sim)
aimpc_add_test(sim_truth_planning_agreement_test SOURCES truth_planning_agreement_test.cpp
  LIBS aimpc::sim)
aimpc_add_test(sim_planning_model_test SOURCES planning_model_test.cpp LIBS aimpc::sim)
aimpc_add_test(sim_episode_test SOURCES episode_test.cpp LIBS aimpc::sim aimpc::config)
aimpc_add_test(sim_door_scene_test SOURCES door_scene_test.cpp LIBS aimpc::sim)
aimpc_add_test(sim_realtime_episode_test SOURCES realtime_episode_test.cpp
  LIBS aimpc::sim aimpc::config PROPERTIES RUN_SERIAL TRUE)
aimpc_add_test(sim_sensor_model_test SOURCES sensor_model_test.cpp LIBS aimpc::sim aimpc::control)
aimpc_add_test(sim_arm4_model_test SOURCES arm4_model_test.cpp LIBS aimpc::sim aimpc::interaction)
aimpc_add_test(sim_fault_injector_test SOURCES fault_injector_test.cpp LIBS aimpc::sim aimpc::config)
aimpc_add_test(sim_safety_episode_test SOURCES safety_episode_test.cpp LIBS aimpc::sim aimpc::config)
aimpc_add_test(sim_recorder_test SOURCES recorder_test.cpp
  LIBS aimpc::sim aimpc::config nlohmann_json::nlohmann_json)
