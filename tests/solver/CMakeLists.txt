aimpc_add_test(solver_ocp_solver_test SOURCES ocp_solver_test.cpp LIBS aimpc::solver)
aimpc_add_test(solver_worker_pool_test SOURCES worker_pool_test.cpp LIBS aimpc::solver)
aimpc_add_test(solver_rk4_test SOURCES rk4_test.cpp LIBS aimpc::solver)
aimpc_add_test(solver_zoh_discretization_test SOURCES zoh_discretization_test.cpp LIBS aimpc::solver)
aimpc_add_test(solver_riccati_test SOURCES riccati_test.cpp LIBS aimpc::solver)
aimpc_add_test(solver_interval_model_test SOURCES interval_model_test.cpp LIBS aimpc::solver)
aimpc_add_test(solver_ballbot_interval_accuracy_test SOURCES ballbot_interval_accuracy_test.cpp
  LIBS aimpc::solver aimpc::ocp aimpc::sim)
aimpc_add_test(solver_hold_input_test SOURCES hold_input_test.cpp LIBS aimpc::solver)
