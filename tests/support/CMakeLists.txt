# Test helpers: allocation counting (global operator new) and shared fixtures.
add_library(aimpc_test_alloc OBJECT allocation_counter.cpp)
target_include_directories(aimpc_test_alloc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
