add_subdirectory(support)
set(AIMPC_TEST_SUPPORT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/support)

# aimpc_add_test(NAME SOURCES... LIBS ...): one GoogleTest binary registered with CTest.
function(aimpc_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:aimpc_test_alloc>)
  target_include_directories(${name} PRIVATE ${AIMPC_TEST_SUPPORT_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(model)
add_subdirectory(config_io)
add_subdirectory(ocp)
add_subdirectory(solver)
add_subdirectory(mpc)
add_subdirectory(sim)
add_subdirectory(apps)
