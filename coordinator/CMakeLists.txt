add_executable(coordinator main.cpp)
target_link_libraries(coordinator PRIVATE mrp::common mrp::idl CLI11::CLI11 mrp_warnings)
