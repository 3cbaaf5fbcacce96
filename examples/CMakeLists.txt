# Examples built against an installed aimpc, as a user's project would:
#   cmake --install build --prefix PREFIX
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-examples
# Every examples/*.cpp becomes one executable linked to aimpc::aimpc (C++20 comes with it).
# tests/install builds and runs them against a temporary install.
cmake_minimum_required(VERSION 3.22)
project(aimpc_examples LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(aimpc REQUIRED)

file(GLOB AIMPC_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${AIMPC_EXAMPLES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE aimpc::aimpc)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
endforeach()
