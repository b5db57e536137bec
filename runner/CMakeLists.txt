add_executable(mrp-plan mrp_plan.cpp)
target_link_libraries(mrp-plan PRIVATE mrp::common CLI11::CLI11 mrp_warnings)

# The runner as a pipeline: resolve the run, launch, watch, judge (mrp::judgeRun), report.
add_executable(mrp-run mrp_run.cpp run_options.cpp launcher.cpp monitor.cpp watch.cpp
                       evidence.cpp report.cpp task_report.cpp team_watch.cpp test_hosts.cpp
                       kernel_faults.cpp)
target_link_libraries(mrp-run PRIVATE mrp::common mrp::middleware CLI11::CLI11 mrp_warnings)
add_dependencies(mrp-run robot_agent coordinator)

add_executable(mrp-rogue mrp_rogue.cpp)
target_link_libraries(mrp-rogue PRIVATE mrp::common mrp::middleware CLI11::CLI11 mrp_warnings)

add_executable(mrp-sim mrp_sim.cpp run_options.cpp)
target_link_libraries(mrp-sim PRIVATE mrp::common CLI11::CLI11 mrp_warnings)
