add_executable(robot_agent main.cpp)
target_link_libraries(robot_agent PRIVATE mrp::common mrp::idl CLI11::CLI11 mrp_warnings)
