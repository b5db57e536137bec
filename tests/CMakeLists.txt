include(GoogleTest)

# Every DDS-free test executable, so that a build can make them alone: scripts/test.sh builds
# this target with sanitizers (-DMRP_SANITIZE=address,undefined) and runs `ctest -L 'unit|sim'`
# there. A test that links no DDS joins it with add_dependencies(mrp_unit_tests NAME).
add_custom_target(mrp_unit_tests)

# Unit tests of the planning core link mrp::common and GoogleTest only: that they link at all
# proves the core carries no DDS dependency.
function(mrp_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE mrp::common GTest::gtest_main mrp_warnings)
  target_compile_definitions(${name} PRIVATE MRP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
  add_dependencies(mrp_unit_tests ${name})
endfunction()

mrp_unit_test(test_reservation_table test_reservation_table.cpp)
mrp_unit_test(test_single_agent test_single_agent.cpp random_instances.cpp)
mrp_unit_test(test_prioritized test_prioritized.cpp random_instances.cpp)
mrp_unit_test(test_validator test_validator.cpp)
mrp_unit_test(test_scenario test_scenario.cpp)
mrp_unit_test(test_network_settings test_network_settings.cpp)
mrp_unit_test(test_movingai test_movingai.cpp)
mrp_unit_test(test_precedence test_precedence.cpp)
mrp_unit_test(test_plans_above test_plans_above.cpp)
mrp_unit_test(test_market test_market.cpp random_instances.cpp)
mrp_unit_test(test_market_node test_market_node.cpp random_instances.cpp)
mrp_unit_test(test_cbs test_cbs.cpp random_instances.cpp)
mrp_unit_test(test_eecbs test_eecbs.cpp random_instances.cpp)
mrp_unit_test(test_lacam test_lacam.cpp random_instances.cpp)
mrp_unit_test(test_exploration test_exploration.cpp random_instances.cpp)
mrp_unit_test(test_rpp test_rpp.cpp random_instances.cpp)
mrp_unit_test(test_team test_team.cpp)
mrp_unit_test(test_team_sim test_team_sim.cpp)
mrp_unit_test(test_central_planner test_central_planner.cpp random_instances.cpp)
mrp_unit_test(test_agent_core test_agent_core.cpp)
mrp_unit_test(test_deadlock test_deadlock.cpp)
mrp_unit_test(test_corpus test_corpus.cpp random_instances.cpp)

# The fleet's protocol in one process: agent cores over a simulated network (label sim).
add_executable(test_fleet_sim test_fleet_sim.cpp random_instances.cpp)
target_link_libraries(test_fleet_sim PRIVATE mrp::common GTest::gtest_main mrp_warnings)
gtest_discover_tests(test_fleet_sim DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim TIMEOUT 600)
add_dependencies(mrp_unit_tests test_fleet_sim)
add_executable(test_exploration_sim test_exploration_sim.cpp random_instances.cpp)
target_link_libraries(test_exploration_sim PRIVATE mrp::common GTest::gtest_main mrp_warnings)
target_compile_definitions(test_exploration_sim PRIVATE MRP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_exploration_sim DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim TIMEOUT 600)
add_dependencies(mrp_unit_tests test_exploration_sim)
mrp_unit_test(test_run_verdict test_run_verdict.cpp)
mrp_unit_test(test_run_settings test_run_settings.cpp)
mrp_unit_test(test_tick_limit test_tick_limit.cpp)
mrp_unit_test(test_start_gate test_start_gate.cpp)

# The executables as a user runs them: exit codes, one-line errors, reports.
add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE mrp::common GTest::gtest_main mrp_warnings)
target_compile_definitions(test_cli PRIVATE
  MRP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MRP_PLAN_EXE="$<TARGET_FILE:mrp-plan>"
  MRP_BENCH_EXE="$<TARGET_FILE:mrp-bench>"
  MRP_CORPUS_EXE="$<TARGET_FILE:mrp-corpus>"
  MRP_SIM_EXE="$<TARGET_FILE:mrp-sim>"
  MRP_AGENT_EXE="$<TARGET_FILE:robot_agent>"
  MRP_COORDINATOR_EXE="$<TARGET_FILE:coordinator>"
  MRP_RUN_EXE="$<TARGET_FILE:mrp-run>"
  MRP_ROGUE_EXE="$<TARGET_FILE:mrp-rogue>")
add_dependencies(test_cli mrp-plan mrp-bench mrp-corpus mrp-sim robot_agent coordinator mrp-run
  mrp-rogue)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# Multi-process runs over DDS: each test uses its own domain id, so they may run in parallel.
add_executable(test_integration test_integration.cpp)
target_link_libraries(test_integration PRIVATE mrp::common GTest::gtest_main nlohmann_json::nlohmann_json mrp_warnings)
target_compile_definitions(test_integration PRIVATE
  MRP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MRP_RUN_EXE="$<TARGET_FILE:mrp-run>")
add_dependencies(test_integration mrp-run robot_agent coordinator)
gtest_discover_tests(test_integration DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 300)

# The run's network: XML profiles, Discovery Servers, namespace hosts (docs/networking.md).
add_executable(test_network test_network.cpp)
target_link_libraries(test_network PRIVATE mrp::common GTest::gtest_main nlohmann_json::nlohmann_json mrp_warnings)
target_compile_definitions(test_network PRIVATE
  MRP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MRP_RUN_EXE="$<TARGET_FILE:mrp-run>"
  MRP_ROGUE_EXE="$<TARGET_FILE:mrp-rogue>")
add_dependencies(test_network mrp-run robot_agent mrp-rogue)
gtest_discover_tests(test_network DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 300)

add_test(NAME docker_compose_config COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_compose.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docker_compose_config PROPERTIES LABELS cli)
# Test hosts' plan, rules and cleanup (runner/test_hosts.hpp).
add_executable(test_test_hosts test_test_hosts.cpp ${PROJECT_SOURCE_DIR}/runner/test_hosts.cpp)
target_link_libraries(test_test_hosts PRIVATE mrp::common CLI11::CLI11 GTest::gtest_main
                      nlohmann_json::nlohmann_json mrp_warnings)
gtest_discover_tests(test_test_hosts DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
add_dependencies(mrp_unit_tests test_test_hosts)

# The compose file's services run as they would in containers: each in a network namespace with
# its own address on one bridge (root; skipped otherwise).
add_test(NAME docker_compose_on_hosts
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_compose_on_hosts.py
                 --build-dir ${CMAKE_BINARY_DIR})
set_tests_properties(docker_compose_on_hosts PROPERTIES LABELS integration TIMEOUT 300
                     SKIP_RETURN_CODE 77)

add_executable(test_runner_lifecycle test_runner_lifecycle.cpp)
target_link_libraries(test_runner_lifecycle PRIVATE GTest::gtest_main mrp_warnings)
target_compile_definitions(test_runner_lifecycle PRIVATE
  MRP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MRP_RUN_EXE="$<TARGET_FILE:mrp-run>"
  MRP_ROGUE_EXE="$<TARGET_FILE:mrp-rogue>")
add_dependencies(test_runner_lifecycle mrp-run robot_agent mrp-rogue)
gtest_discover_tests(test_runner_lifecycle DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 300)

add_executable(test_sample_validation test_sample_validation.cpp)
target_link_libraries(test_sample_validation PRIVATE mrp::middleware GTest::gtest_main mrp_warnings)
gtest_discover_tests(test_sample_validation DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The market inbox filter between two participants in one process (DDS domains 95 and 96).
add_executable(test_market_inbox test_market_inbox.cpp)
target_link_libraries(test_market_inbox PRIVATE mrp::middleware GTest::gtest_main mrp_warnings)
gtest_discover_tests(test_market_inbox DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 120)

add_executable(test_fleet_topic test_fleet_topic.cpp)
target_link_libraries(test_fleet_topic PRIVATE mrp::middleware GTest::gtest_main mrp_warnings)
gtest_discover_tests(test_fleet_topic DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 120)

find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Every reference to a document in docs/ (with its section or heading), and every link and
# repository path in the docs, resolves; the self-test proves the checker finds bad ones.
add_test(NAME doc_refs COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_refs.py
                               ${PROJECT_SOURCE_DIR})
add_test(NAME doc_refs_self_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_refs.py --self-test)
set_tests_properties(doc_refs doc_refs_self_test PROPERTIES LABELS docs)

# Soak: seeded runs with loss, kills and partitions, each checked from the logs by
# tests/soak.py. Ten small runs are in the default suite; the full soak (100 runs, 5 to 30
# robots) runs with `ctest --test-dir build -C soak -L soak` (docs/reliability.md).
foreach(seed RANGE 1 10)
  add_test(NAME soak_ci_${seed}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/soak.py
                   --mrp-run $<TARGET_FILE:mrp-run> --seed ${seed} --quick --timeout 240)
  set_tests_properties(soak_ci_${seed} PROPERTIES LABELS integration TIMEOUT 300)
endforeach()
# The hard corpus with real processes (docs/corpus.md): instances that need a joint repair.
add_test(NAME corpus_processes
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_corpus_processes.py
                 --mrp-corpus $<TARGET_FILE:mrp-corpus> --mrp-run $<TARGET_FILE:mrp-run>
                 head-on-swap:3 corridor-ring:2 late-joiners:6 doors:3 released-tasks:19)
set_tests_properties(corpus_processes PROPERTIES LABELS integration TIMEOUT 900)
foreach(first RANGE 1 91 10)
  math(EXPR last "${first} + 9")
  add_test(NAME soak_${first}_${last} CONFIGURATIONS soak
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/soak.py
                   --mrp-run $<TARGET_FILE:mrp-run> --seed ${first}-${last} --timeout 400
                   --results ${CMAKE_BINARY_DIR}/soak-results.jsonl)
  set_tests_properties(soak_${first}_${last} PROPERTIES LABELS soak TIMEOUT 4000)
endforeach()

# The task market over DDS (docs/market.md): own executable, DDS domains 80-89.
add_executable(test_market_integration test_market_integration.cpp)
target_link_libraries(test_market_integration PRIVATE mrp::common GTest::gtest_main nlohmann_json::nlohmann_json mrp_warnings)
target_compile_definitions(test_market_integration PRIVATE
  MRP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MRP_RUN_EXE="$<TARGET_FILE:mrp-run>")
add_dependencies(test_market_integration mrp-run robot_agent)
gtest_discover_tests(test_market_integration DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS integration TIMEOUT 300)
# A behaviour's soak (tests/soak.py --KIND): seeds 1 to 3 in the default suite, 1 to 20 in the
# soak configuration, results in soak-KIND-results.jsonl.
function(mrp_behaviour_soak kind)
  foreach(seed RANGE 1 3)
    add_test(NAME soak_${kind}_ci_${seed}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/soak.py
                     --mrp-run $<TARGET_FILE:mrp-run> --${kind} --seed ${seed} --timeout 240)
    set_tests_properties(soak_${kind}_ci_${seed} PROPERTIES LABELS integration TIMEOUT 300)
  endforeach()
  add_test(NAME soak_${kind}_1_20 CONFIGURATIONS soak
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/soak.py
                   --mrp-run $<TARGET_FILE:mrp-run> --${kind} --seed 1-20 --timeout 400
                   --results ${CMAKE_BINARY_DIR}/soak-${kind}-results.jsonl)
  set_tests_properties(soak_${kind}_1_20 PROPERTIES LABELS soak TIMEOUT 9000)
endfunction()
# The task market under loss and kills: every task done exactly once (checked from the agents'
# task logs), 0 collisions.
mrp_behaviour_soak(market)
# Exploration under loss, a kill and partitions: every survivor's map true and complete of what
# the survivors reach, 0 collisions.
mrp_behaviour_soak(explore)

# scripts/fetch-benchmarks.sh --from DIR: copies and checks the benchmark files docs use.
add_test(NAME fetch_benchmarks_from_dir
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_fetch_benchmarks.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(fetch_benchmarks_from_dir PROPERTIES LABELS cli)
