add_library(aimpc_ocp
  src/robot_dynamics.cpp
  src/reference.cpp
  src/cost.cpp
  src/quadratic_cost.cpp
  src/end_effector_pose_cost.cpp
  src/relaxed_barrier.cpp
  src/box_soft_constraint.cpp
  src/problem.cpp
  src/robot_problem.cpp
  src/robot_environment_dynamics.cpp)
target_include_directories(aimpc_ocp PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(aimpc_ocp PUBLIC aimpc::model)
add_library(aimpc::ocp ALIAS aimpc_ocp)
