cmake_minimum_required(VERSION 3.22)
project(mrp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MRP_WERROR "Treat warnings as errors" OFF)

# Sanitizers for mrp's own code, e.g. -DMRP_SANITIZE=address,undefined (scripts/test-sanitizers.sh,
# run by scripts/test.sh, builds the DDS-free tests so in build-asan/). Libraries from the system
# stay uninstrumented.
set(MRP_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for mrp's targets (empty: none)")

# Warnings (and sanitizers) are attached to our own targets only, never to generated DDS code.
add_library(mrp_warnings INTERFACE)
target_compile_options(mrp_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${MRP_WERROR}>:-Werror>)
# GCC 12 at -O3 (Release) reports -Wrestrict on `"literal" + std::string` inside libstdc++
# (GCC bug 105329; Debian 12 has GCC 12.2): a false positive in grid.cpp, movingai.cpp and others.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(mrp_warnings INTERFACE -Wno-restrict)
endif()
if(MRP_SANITIZE)
  set(mrp_sanitize_flags -fsanitize=${MRP_SANITIZE} -fno-omit-frame-pointer)
  # Undefined behaviour aborts instead of printing and going on, so a test sees it as a failure.
  if(MRP_SANITIZE MATCHES "undefined")
    list(APPEND mrp_sanitize_flags -fno-sanitize-recover=undefined)
  endif()
  # GCC's instrumentation makes -Wmaybe-uninitialized report variables that are initialized
  # (std::variant temporaries in sim_network.cpp with GCC 12); the build without sanitizers
  # keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND mrp_sanitize_flags -Wno-maybe-uninitialized)
  endif()
  target_compile_options(mrp_warnings INTERFACE ${mrp_sanitize_flags})
  target_link_options(mrp_warnings INTERFACE -fsanitize=${MRP_SANITIZE})
endif()

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(middleware)
add_subdirectory(robot_agent)
add_subdirectory(coordinator)
add_subdirectory(runner)
add_subdirectory(bench)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
