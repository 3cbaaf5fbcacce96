add_library(aimpc_sim
  src/mujoco_handle.cpp
  src/robot_model_builder.cpp
  src/planning_actuation.cpp
  src/ballbot_state.cpp
  src/sim_profile.cpp
  src/world.cpp
  src/episode_metrics.cpp
  src/recorder.cpp
  src/episode.cpp
  src/door_scene.cpp
  src/sensor_model.cpp
  src/fault_injector.cpp)
target_include_directories(aimpc_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(aimpc_sim PUBLIC aimpc::control aimpc::tasks aimpc::interaction aimpc::mpc aimpc::model mujoco::mujoco fmt::fmt)
# nlohmann_json (header-only) only in recorder.cpp: kept out of the exported interface.
target_link_libraries(aimpc_sim PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
add_library(aimpc::sim ALIAS aimpc_sim)
