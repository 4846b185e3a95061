add_executable(floe floe.cc)
target_link_libraries(floe floe_simulation)
deal_ii_setup_target(floe)
set_target_properties(floe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
