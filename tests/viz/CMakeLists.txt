aimpc_add_test(viz_run_video_test SOURCES run_video_test.cpp LIBS aimpc::viz aimpc::config)
