add_library(aimpc_interaction
  src/momentum_observer.cpp
  src/impedance_pd.cpp
  src/task_frame.cpp
  src/environment_kalman_filter.cpp
  src/mrac_law.cpp
  src/augmented_jacobian_force.cpp
  src/interaction_controller.cpp)
target_include_directories(aimpc_interaction PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(aimpc_interaction PUBLIC aimpc::model)
add_library(aimpc::interaction ALIAS aimpc_interaction)
