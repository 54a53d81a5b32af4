cmake_minimum_required(VERSION 3.18)
project(ExoGuard VERSION 0.1.0 LANGUAGES CXX)

# ExoGuard: a Simbody reproduction of Kumar, Ha, Sawicki & Liu (ICRA 2020).
# Folders are libraries and depend one way (each on those above it):
#   config <- model <- controllers <- tasks/{walk,recovery,falls} <- experiments <- cli
#   config <- rl <- tasks;  model <- predictor <- tasks/{recovery,falls}
#   config <- validation <- identification, experiments;  config <- numerics <- identification
#   python (the exoguard module) sits beside cli, on tasks and model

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

# Fuzzing (tests/fuzz/README.md): clang with libFuzzer, ASan and UBSan; builds only the libraries
# the fuzzed parsers live in and their targets (tools/run_fuzzers.sh).
option(EXOGUARD_FUZZ "Build the libFuzzer targets under tests/fuzz (clang) instead of the project" OFF)
# The sanitizer build (tools/run_sanitized_tests.sh): the same instrumentation for the whole project,
# its C++ tests and the fuzz targets in one tree, so that one compile serves both the unit tests
# under ASan + UBSan and the fuzzers. The Python module is left out: an instrumented extension needs
# the sanitizer runtime preloaded into the interpreter.
option(EXOGUARD_SANITIZE "Build the project, its tests and the fuzz targets with ASan + UBSan (clang)" OFF)
if(EXOGUARD_FUZZ OR EXOGUARD_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "EXOGUARD_FUZZ and EXOGUARD_SANITIZE need clang (cmake -DCMAKE_CXX_COMPILER=clang++): libFuzzer is clang's")
  endif()
  # fuzzer-no-link adds libFuzzer's coverage hooks; outside a fuzz target the sanitizer runtime
  # answers them with no-ops, so the tests link without libFuzzer. Line tables are all the
  # sanitizers' stack traces need, and compile faster than -g.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()
if(EXOGUARD_FUZZ AND NOT EXOGUARD_SANITIZE)
  add_subdirectory(config)
  add_subdirectory(model)
  add_subdirectory(controllers)
  add_subdirectory(rl)
  add_subdirectory(predictor)
  add_subdirectory(tasks)
  add_subdirectory(validation)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

# The Python module (python/): built when pybind11 is installed (Debian's pybind11-dev). Its
# extension links the static libraries, so they are compiled position-independent.
set(PYBIND11_FINDPYTHON ON)
if(NOT DEFINED Python_EXECUTABLE)
  # Debian's interpreter, for which tools/install_deps.sh installs NumPy and pytest: a python3
  # earlier on PATH (pyenv, a virtualenv) may have neither. -DPython_EXECUTABLE=... picks another.
  find_program(EXOGUARD_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(EXOGUARD_SYSTEM_PYTHON)
    set(Python_EXECUTABLE ${EXOGUARD_SYSTEM_PYTHON})
  endif()
endif()
find_package(pybind11 CONFIG QUIET)
option(EXOGUARD_BUILD_PYTHON "Build the exoguard Python module under build/python/" ${pybind11_FOUND})
if(EXOGUARD_SANITIZE)
  set(EXOGUARD_BUILD_PYTHON OFF CACHE BOOL "" FORCE)
endif()
if(EXOGUARD_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "EXOGUARD_BUILD_PYTHON is ON but pybind11 was not found: apt-get install pybind11-dev python3-dev")
  endif()
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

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
if(EXOGUARD_BUILD_PYTHON)
  add_subdirectory(python)
endif()
# Optional peer benchmark (DART 6.12 + MuJoCo 2.2); adds nothing when they are missing, and its
# target is outside `all` (build it with --target exoguard_peer_bench).
add_subdirectory(bench)

if(EXOGUARD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(EXOGUARD_SANITIZE)
    add_subdirectory(tests/fuzz)
  endif()
endif()
