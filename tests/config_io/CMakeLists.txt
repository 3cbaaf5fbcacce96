aimpc_add_test(config_io_test SOURCES config_test.cpp LIBS aimpc::config)
aimpc_add_test(config_io_mpc_settings_test SOURCES mpc_settings_test.cpp LIBS aimpc::config)
aimpc_add_test(config_io_controller_settings_test SOURCES controller_settings_test.cpp LIBS aimpc::config)
aimpc_add_test(config_io_scenario_test SOURCES scenario_test.cpp LIBS aimpc::config)
