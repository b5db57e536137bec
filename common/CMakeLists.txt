# The planning core: no DDS here, so it can be tested and benchmarked in one process.
add_library(mrp_common
  src/grid.cpp
  src/path.cpp
  src/distance_table.cpp
  src/reservation_table.cpp
  src/space_time_astar.cpp
  src/sipp.cpp
  src/prioritized_planner.cpp
  src/validator.cpp
  src/movingai.cpp
  src/scenario.cpp
  src/svg_writer.cpp
  src/plan_report.cpp
  src/timed_path.cpp
  src/fleet_view.cpp
  src/trajectory_log.cpp
  src/partition.cpp
  src/task_sequence.cpp
  src/auction.cpp
  src/market_node.cpp
  src/hungarian.cpp
  src/joint_astar.cpp
  src/cbs_constraints.cpp
  src/cbs_low_level.cpp
  src/cbs_conflicts.cpp
  src/mdd.cpp
  src/weighted_vertex_cover.cpp
  src/cbs_rectangle.cpp
  src/cbs_corridor.cpp
  src/cbs.cpp
  src/agent/peer_updates.cpp
  src/agent/sample_checks.cpp
  src/agent/leases.cpp
  src/agent/peer_table.cpp
  src/agent/failure_detector.cpp
  src/agent/plan_switch.cpp
  src/agent/execution_gate.cpp
  src/agent/reservation_builder.cpp
  src/agent/coordinator_client.cpp
  src/agent/go_to_goal.cpp
  src/agent/market_behaviour.cpp
  src/agent/agent_core.cpp
  src/agent/agent_replanning.cpp
  src/sim/sim_network.cpp
  src/sim/fleet_sim.cpp
  src/logging.cpp
  src/run_settings.cpp
  src/run_verdict.cpp
  src/start_gate.cpp
)
add_library(mrp::common ALIAS mrp_common)
target_include_directories(mrp_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrp_common
  PUBLIC nlohmann_json::nlohmann_json spdlog::spdlog
  PRIVATE yaml-cpp mrp_warnings)
