cmake_minimum_required(VERSION 3.18)
project(ExoGuard VERSION 0.1.0 LANGUAGES CXX)

# ExoGuard: a Simbody reproduction of Kumar, Ha, Sawicki & Liu (ICRA 2020).
# Folders are libraries and depend one way (each on those above it):
#   config <- model <- controllers <- tasks/{walk,recovery,falls} <- experiments <- cli
#   config <- rl <- tasks;  model <- predictor <- tasks/{recovery,falls}
#   config <- validation <- identification, experiments;  config <- numerics <- identification

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EXOGUARD_BUILD_TESTS "Build the Boost.Test suite under tests/" ON)
option(EXOGUARD_SIMBODY_NDEBUG_ABI
  "The Simbody we link was built WITH NDEBUG (a Release build from source); allows -DNDEBUG" OFF)

include(cmake/SimbodyAbiGuard.cmake)
include(cmake/Dependencies.cmake)
include(cmake/ExoGuardHelpers.cmake)

add_subdirectory(config)
add_subdirectory(model)
add_subdirectory(controllers)
add_subdirectory(rl)
add_subdirectory(predictor)
add_subdirectory(tasks)
add_subdirectory(validation)
add_subdirectory(numerics)
add_subdirectory(identification)
add_subdirectory(experiments)
add_subdirectory(cli)
# Optional peer benchmark (DART 6.12 + MuJoCo 2.2); adds nothing when they are missing, and its
# target is outside `all` (build it with --target exoguard_peer_bench).
add_subdirectory(bench)

if(EXOGUARD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
