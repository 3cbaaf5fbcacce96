add_library(aimpc_solver src/rk4.cpp src/worker_pool.cpp src/time_grid.cpp src/interval_model.cpp
  src/riccati.cpp src/ocp_solver.cpp src/slq_solver.cpp src/sqp_solver.cpp
  src/zoh_discretization.cpp src/hold_input.cpp)
target_include_directories(aimpc_solver PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(aimpc_solver PUBLIC aimpc::ocp Threads::Threads)
add_library(aimpc::solver ALIAS aimpc_solver)
