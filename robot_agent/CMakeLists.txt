add_executable(robot_agent main.cpp agent.cpp team_agent.cpp)
target_link_libraries(robot_agent PRIVATE mrp::common mrp::middleware CLI11::CLI11 nlohmann_json::nlohmann_json mrp_warnings)
