aimpc_add_test(solver_slq_solver_test SOURCES slq_solver_test.cpp LIBS aimpc::solver)
aimpc_add_test(solver_rk4_test SOURCES rk4_test.cpp LIBS aimpc::solver)
aimpc_add_test(solver_zoh_discretization_test SOURCES zoh_discretization_test.cpp LIBS aimpc::solver)
