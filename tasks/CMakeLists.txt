add_library(aimpc_tasks
  src/time_optimal_profile.cpp
  src/door_ekf.cpp
  src/door_task.cpp)
target_include_directories(aimpc_tasks PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(aimpc_tasks PUBLIC Eigen3::Eigen)
add_library(aimpc::tasks ALIAS aimpc_tasks)
