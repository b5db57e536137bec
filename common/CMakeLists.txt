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
  src/cbs_open.cpp
  src/cbs_search.cpp
  src/cbs_classify.cpp
  src/cbs_heuristic.cpp
  src/space_utilization.cpp
  src/pibt.cpp
  src/lacam.cpp
  src/central_planner.cpp
)
add_library(mrp::common ALIAS mrp_common)
target_include_directories(mrp_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrp_common
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp mrp_warnings)
