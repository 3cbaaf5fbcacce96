# Google Benchmark of the kernels of one MPC update (AIMPC_BUILD_BENCHMARKS, on by default; not
# run by the tests): build/bin/aimpc_kernels_benchmark. docs/results.md, "MPC update time".
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(WARNING "AIMPC_BUILD_BENCHMARKS: Google Benchmark not found (Debian: libbenchmark-dev); "
                  "aimpc_kernels_benchmark is not built")
  return()
endif()
add_executable(aimpc_kernels_benchmark kernels_benchmark.cpp)
target_link_libraries(aimpc_kernels_benchmark PRIVATE aimpc::sim aimpc::solver aimpc::ocp
  aimpc::model benchmark::benchmark)
