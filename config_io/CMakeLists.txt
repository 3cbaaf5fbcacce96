# aimpc::config: strict YAML settings. Reader with key paths, 1-based line numbers, range checks
# and unknown-key detection; writer for the effective (defaults-applied) configuration.
if(NOT TARGET yaml-cpp)
  find_package(yaml-cpp REQUIRED)
endif()

add_library(aimpc_config
  src/yaml_config.cpp
  src/config_writer.cpp
  src/mpc_settings.cpp
  src/scenario.cpp
  src/fault_settings.cpp
  src/controller_settings.cpp
  src/robot_spec.cpp)
target_include_directories(aimpc_config PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(aimpc_config PUBLIC yaml-cpp aimpc::mpc aimpc::sim aimpc::interaction)
add_library(aimpc::config ALIAS aimpc_config)
