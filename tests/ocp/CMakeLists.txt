aimpc_add_test(ocp_cost_contract_test SOURCES cost_contract_test.cpp LIBS aimpc::ocp aimpc::sim)
aimpc_add_test(ocp_robot_environment_dynamics_test SOURCES robot_environment_dynamics_test.cpp LIBS aimpc::ocp aimpc::sim)
