# control/: the robot-side runtime (issue 10). No MuJoCo, GUI or file-format code.
add_library(aimpc_control
  src/task_settings.cpp
  src/mode_machine.cpp
  src/task_reference.cpp
  src/mpc_driver.cpp
  src/state_estimator.cpp
  src/fallback_balancer.cpp
  src/safety_supervisor.cpp
  src/whole_body_controller.cpp)
target_include_directories(aimpc_control PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(aimpc_control PUBLIC aimpc::tasks aimpc::interaction aimpc::mpc aimpc::ocp aimpc::model PRIVATE fmt::fmt)
add_library(aimpc::control ALIAS aimpc_control)
