# DDS plumbing shared by agent, coordinator and runner: participant, topics, QoS, subscriptions.
add_library(mrp_middleware src/participant.cpp src/fault_transport.cpp src/wire.cpp
            src/market_inbox_filter.cpp)
add_library(mrp::middleware ALIAS mrp_middleware)
target_include_directories(mrp_middleware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrp_middleware PUBLIC mrp::common mrp::idl fastrtps PRIVATE mrp_warnings)
