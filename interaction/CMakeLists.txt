add_library(aimpc_interaction src/momentum_observer.cpp)
target_include_directories(aimpc_interaction PUBLIC include)
target_link_libraries(aimpc_interaction PUBLIC aimpc::model)
add_library(aimpc::interaction ALIAS aimpc_interaction)
