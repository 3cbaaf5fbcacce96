aimpc_add_test(ocp_cost_contract_test SOURCES cost_contract_test.cpp LIBS aimpc::ocp aimpc::sim)
