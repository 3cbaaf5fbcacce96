add_library(aimpc_solver src/rk4.cpp src/worker_pool.cpp src/slq_solver.cpp)
target_include_directories(aimpc_solver PUBLIC include)
target_link_libraries(aimpc_solver PUBLIC aimpc::ocp Threads::Threads)
add_library(aimpc::solver ALIAS aimpc_solver)
