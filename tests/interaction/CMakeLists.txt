aimpc_add_test(interaction_momentum_observer_test SOURCES momentum_observer_test.cpp
  LIBS aimpc::interaction aimpc::solver aimpc::sim)
