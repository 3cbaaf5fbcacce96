aimpc_add_test(sim_robot_model_builder_test SOURCES robot_model_builder_test.cpp LIBS aimpc::sim)
