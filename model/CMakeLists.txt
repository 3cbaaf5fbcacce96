add_library(aimpc_model
  src/robot_model.cpp
  src/robot_data.cpp
  src/passes.cpp
  src/articulated_body.cpp
  src/kinematics.cpp
  src/frame_kinematics.cpp
  src/inverse_dynamics.cpp
  src/mass_matrix.cpp
  src/inverse_dynamics_derivatives.cpp
  src/euler_zyx.cpp
  src/actuation.cpp
  src/forward_dynamics.cpp
  src/generalized_momentum.cpp
  src/environment_dynamics.cpp)
target_include_directories(aimpc_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include> PRIVATE src)
target_link_libraries(aimpc_model PUBLIC Eigen3::Eigen)
add_library(aimpc::model ALIAS aimpc_model)
# No errno from sqrt/sin/cos: lets the compiler inline them (results unchanged).
target_compile_options(aimpc_model PRIVATE -fno-math-errno)
