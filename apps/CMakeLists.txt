add_executable(aimpc src/main.cpp src/bench_dynamics.cpp src/bench_mpc.cpp src/bench_paper.cpp
  src/run_command.cpp)
target_link_libraries(aimpc PRIVATE aimpc::config aimpc::mpc aimpc::sim aimpc::model CLI11::CLI11 fmt::fmt)
