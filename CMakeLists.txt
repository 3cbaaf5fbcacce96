cmake_minimum_required(VERSION 3.22)
project(aimpc VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(AIMPC_BUILD_TESTS "Build the unit tests" ON)
option(AIMPC_WERROR "Treat warnings as errors" OFF)
option(AIMPC_BUILD_BENCHMARKS "Build the Google Benchmark of the MPC kernels (benchmarks/)" ON)
# -march=native: the SIMD width and FMA of the CPU that builds (the MPC update about 15 % faster
# with AVX2 and FMA than with the baseline x86-64 SSE2). AVX-512 stays off (-mno-avx512f): g++
# 12's AVX-512 intrinsics raise false -Wmaybe-uninitialized warnings in Eigen, and on 16 x 16
# matrices it is not faster. Public: the headers hold fixed-size Eigen members whose alignment
# depends on it, so every consumer (tests, the app, find_package users) compiles with the same
# flags. Turn off for a binary that must run on other CPUs.
option(AIMPC_NATIVE_ARCH "Compile for the building machine's CPU (-march=native)" ON)
# Shared by default: the data (models, config, scripts) is found at run time next to the library
# file (sim::findDataDirectory, dladdr); a static build falls back to the executable's folder.
option(BUILD_SHARED_LIBS "Build the aimpc libraries as shared libraries" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# Install layout. The data folder is fixed (sim::findDataDirectory looks for share/aimpc next to
# the library's and the executable's folder); the build tree has the same layout.
set(AIMPC_INSTALL_DATADIR share/aimpc)
set(AIMPC_INSTALL_INCLUDEDIR include)  # = the $<INSTALL_INTERFACE:include> of every module
set(AIMPC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/aimpc)
# RPATH: the build tree uses absolute build/lib paths (CMake's default); an install uses only
# $ORIGIN-relative ones, so it stays relocatable and holds no build path.
file(RELATIVE_PATH AIMPC_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${AIMPC_BIN_TO_LIB}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH OFF)

add_compile_options(-Wall -Wextra)
if(AIMPC_WERROR)
  add_compile_options(-Werror)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(AIMPC_NATIVE_ARCH)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-march=native -mno-avx512f" AIMPC_HAS_MARCH_NATIVE)
  if(NOT AIMPC_HAS_MARCH_NATIVE)
    message(WARNING "AIMPC_NATIVE_ARCH: the compiler does not take -march=native; building for "
                    "its default CPU")
    set(AIMPC_NATIVE_ARCH OFF)
  elseif(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # g++ 12 takes Eigen's 256-bit loads of 2- and 3-vectors (guarded by size checks it does not
    # follow) for out-of-bounds reads: false -Warray-bounds warnings under AVX
    add_compile_options(-Wno-array-bounds)
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # private to sim and apps (summary.json, bench JSON)
find_package(Threads REQUIRED)

# Source folders of the shipped data. Only tests may compile them in (tests/apps); the libraries
# and the app find the data at run time (sim::findDataDirectory).
set(AIMPC_MODELS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/models)
set(AIMPC_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/config)

# The build tree gets the install's data layout: build/share/aimpc/{models,config} link to the
# source folders, build/share/aimpc/scripts/*.py to the plot scripts (copies where symbolic
# links fail), so that build/bin/aimpc and the tests find them as an installed binary does.
set(AIMPC_BUILD_DATADIR ${CMAKE_BINARY_DIR}/${AIMPC_INSTALL_DATADIR})
file(MAKE_DIRECTORY ${AIMPC_BUILD_DATADIR}/scripts)
set(AIMPC_PLOT_SCRIPTS scripts/plot_paper.py scripts/plot_ablation.py scripts/plot_run.py
  scripts/report.py scripts/aimpc_log.py)
foreach(link models config ${AIMPC_PLOT_SCRIPTS})
  set(target ${CMAKE_CURRENT_SOURCE_DIR}/${link})
  if(IS_SYMLINK ${AIMPC_BUILD_DATADIR}/${link} OR NOT EXISTS ${AIMPC_BUILD_DATADIR}/${link})
    file(CREATE_LINK ${target} ${AIMPC_BUILD_DATADIR}/${link} SYMBOLIC COPY_ON_ERROR)
  endif()
endforeach()

if(AIMPC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

add_subdirectory(model)
add_subdirectory(ocp)
add_subdirectory(solver)
add_subdirectory(mpc)
add_subdirectory(interaction)
add_subdirectory(tasks)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(viz)
add_subdirectory(config_io)
add_subdirectory(apps)
if(AIMPC_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# ---- Install and the exported package (find_package(aimpc)) ------------------------------------
# Every library module: its target aimpc_<name> (build-tree alias aimpc::<name>), exported as
# aimpc::<name>, headers from <module folder>/include. A new module: add its name here.
set(AIMPC_MODULES model ocp solver mpc interaction tasks control sim viz config)

# aimpc::aimpc: everything (an INTERFACE target over every module).
add_library(aimpc_all INTERFACE)
list(TRANSFORM AIMPC_MODULES PREPEND aimpc:: OUTPUT_VARIABLE _aimpc_aliases)
target_link_libraries(aimpc_all INTERFACE ${_aimpc_aliases})
set_target_properties(aimpc_all PROPERTIES EXPORT_NAME aimpc)
target_compile_features(aimpc_all INTERFACE cxx_std_20)
add_library(aimpc::aimpc ALIAS aimpc_all)

set(_aimpc_targets)
foreach(module ${AIMPC_MODULES})
  set(t aimpc_${module})
  if(NOT TARGET ${t})
    message(FATAL_ERROR "AIMPC_MODULES lists '${module}' but there is no target ${t}")
  endif()
  set_target_properties(${t} PROPERTIES
    EXPORT_NAME ${module}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    INSTALL_RPATH "$ORIGIN")
  # The public headers need C++20; consumers get it from the targets.
  target_compile_features(${t} INTERFACE cxx_std_20)
  if(AIMPC_NATIVE_ARCH)
    target_compile_options(${t} PUBLIC -march=native -mno-avx512f)
  endif()
  # Every Eigen heap block starts on a 64-byte cache line (Eigen's default: the SIMD width), so
  # that per-interval matrices written by different worker threads never share a line (false
  # sharing; solver/ocp_solver.h). Static alignment is unchanged. Public: Eigen's ABI.
  target_compile_definitions(${t} PUBLIC EIGEN_MAX_ALIGN_BYTES=64)
  get_target_property(module_dir ${t} SOURCE_DIR)
  install(DIRECTORY ${module_dir}/include/ DESTINATION ${AIMPC_INSTALL_INCLUDEDIR})
  list(APPEND _aimpc_targets ${t})
endforeach()

install(TARGETS ${_aimpc_targets} aimpc_all EXPORT aimpcTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS aimpc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY models/ DESTINATION ${AIMPC_INSTALL_DATADIR}/models)
install(DIRECTORY config/ DESTINATION ${AIMPC_INSTALL_DATADIR}/config)
install(PROGRAMS ${AIMPC_PLOT_SCRIPTS} DESTINATION ${AIMPC_INSTALL_DATADIR}/scripts)

install(EXPORT aimpcTargets NAMESPACE aimpc:: DESTINATION ${AIMPC_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/aimpcConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/aimpcConfig.cmake
  INSTALL_DESTINATION ${AIMPC_INSTALL_CMAKEDIR}
  PATH_VARS AIMPC_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/aimpcConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/aimpcConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/aimpcConfigVersion.cmake
        DESTINATION ${AIMPC_INSTALL_CMAKEDIR})
