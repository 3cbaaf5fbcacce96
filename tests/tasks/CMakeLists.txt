aimpc_add_test(tasks_time_optimal_profile_test SOURCES time_optimal_profile_test.cpp
  LIBS aimpc::tasks)
aimpc_add_test(tasks_door_ekf_test SOURCES door_ekf_test.cpp LIBS aimpc::tasks)
aimpc_add_test(tasks_door_task_test SOURCES door_task_test.cpp LIBS aimpc::tasks)
