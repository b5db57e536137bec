add_executable(mrp-plan mrp_plan.cpp)
target_link_libraries(mrp-plan PRIVATE mrp::common CLI11::CLI11 mrp_warnings)
