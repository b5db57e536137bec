add_executable(mrp-bench mrp_bench.cpp explore_command.cpp teams_command.cpp)
target_link_libraries(mrp-bench PRIVATE mrp::common CLI11::CLI11 mrp_warnings)

# The corpus of hard instances as scenario files (docs/corpus.md).
add_executable(mrp-corpus mrp_corpus.cpp)
target_link_libraries(mrp-corpus PRIVATE mrp::common CLI11::CLI11 mrp_warnings)
