add_library(aimpc_sim
  src/mujoco_handle.cpp
  src/robot_model_builder.cpp
  src/planning_actuation.cpp
  src/ballbot_state.cpp
  src/sim_profile.cpp
  src/measurement_model.cpp
  src/closed_loop.cpp
  src/task_reference.cpp
  src/door_scene.cpp)
target_include_directories(aimpc_sim PUBLIC include)
target_link_libraries(aimpc_sim PUBLIC aimpc::tasks aimpc::interaction aimpc::mpc aimpc::model mujoco::mujoco fmt::fmt)
target_compile_definitions(aimpc_sim PRIVATE AIMPC_DEFAULT_MODELS_DIR="${AIMPC_MODELS_DIR}")
add_library(aimpc::sim ALIAS aimpc_sim)
