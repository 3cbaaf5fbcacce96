add_library(aimpc_mpc src/policy.cpp src/mpc.cpp src/policy_exchange.cpp src/mpc_thread.cpp)
target_include_directories(aimpc_mpc PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(aimpc_mpc PUBLIC aimpc::solver Threads::Threads)
add_library(aimpc::mpc ALIAS aimpc_mpc)
