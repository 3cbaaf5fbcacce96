aimpc_add_test(config_io_test SOURCES config_test.cpp LIBS aimpc::config)
