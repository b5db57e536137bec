add_executable(mrp-bench mrp_bench.cpp)
target_link_libraries(mrp-bench PRIVATE mrp::common CLI11::CLI11 mrp_warnings)
