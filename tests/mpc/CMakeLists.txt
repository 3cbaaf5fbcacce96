aimpc_add_test(mpc_ballbot_closed_loop_test SOURCES ballbot_closed_loop_test.cpp
  LIBS aimpc::mpc aimpc::sim)
aimpc_add_test(mpc_test SOURCES mpc_test.cpp LIBS aimpc::mpc aimpc::sim aimpc::config)
