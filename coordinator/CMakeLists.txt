add_executable(coordinator main.cpp)
target_link_libraries(coordinator PRIVATE mrp::common mrp::middleware CLI11::CLI11 mrp_warnings)
