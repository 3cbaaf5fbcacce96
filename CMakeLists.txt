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

add_compile_options(-Wall -Wextra)
if(AIMPC_WERROR)
  add_compile_options(-Werror)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

# Absolute path of the shipped MJCF models, compiled into the app and the tests so that
# they run from any working directory.
set(AIMPC_MODELS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/models)
set(AIMPC_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/config)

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
add_subdirectory(sim)
add_subdirectory(config_io)
add_subdirectory(apps)
