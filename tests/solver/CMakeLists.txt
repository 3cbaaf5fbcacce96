aimpc_add_test(solver_slq_solver_test SOURCES slq_solver_test.cpp LIBS aimpc::solver)
