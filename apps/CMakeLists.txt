# The bench targets as a small library of their own, so that tests check them on known inputs.
add_library(aimpc_paper_targets STATIC src/paper_targets.cpp)
target_include_directories(aimpc_paper_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(aimpc_paper_targets PUBLIC fmt::fmt PRIVATE aimpc::sim)
set_target_properties(aimpc_paper_targets PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Checked, atomic output folders and the stop signals, also a library of their own for the tests.
add_library(aimpc_app_output STATIC src/output.cpp src/stop_signal.cpp)
target_include_directories(aimpc_app_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(aimpc_app_output PRIVATE fmt::fmt)
set_target_properties(aimpc_app_output PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(aimpc src/main.cpp src/bench_dynamics.cpp src/bench_mpc.cpp src/bench_paper.cpp
  src/bench_faults.cpp src/run_command.cpp src/view_command.cpp src/plot_command.cpp
  src/python_script.cpp)
target_link_libraries(aimpc PRIVATE aimpc_paper_targets aimpc_app_output aimpc::config aimpc::mpc
  aimpc::sim aimpc::viz aimpc::model CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(aimpc PRIVATE AIMPC_VERSION="${PROJECT_VERSION}")
