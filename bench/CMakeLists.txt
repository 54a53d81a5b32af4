# bench/: the optional peer benchmark (issue 6). ExoGuard (Simbody) against DART 6.12 and
# MuJoCo 2.2 on the same human; needs Debian's libdart-dev and libmujoco-dev. When either is
# missing this folder adds nothing: the main build never fails because of it. The target is not
# part of `all` (compiling against DART's headers takes minutes): build it by name,
#   cmake --build build --target exoguard_peer_bench
option(EXOGUARD_PEER_BENCH "Add the exoguard_peer_bench target when DART and MuJoCo are installed" ON)
if(NOT EXOGUARD_PEER_BENCH)
  return()
endif()
find_package(DART 6.12 CONFIG QUIET)
# Debian's mujocoConfig.cmake names /usr/include/libqhull_r/ (from libqhull-dev, which the
# headers do not need) as an include directory, and CMake refuses an imported target with a
# missing path: find the header and library directly instead.
find_path(EXOGUARD_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(EXOGUARD_MUJOCO_LIBRARY mujoco)
set(_exoguard_mujoco_version "")
if(EXOGUARD_MUJOCO_INCLUDE_DIR)
  file(STRINGS "${EXOGUARD_MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h" _mj_line REGEX "#define mjVERSION_HEADER")
  string(REGEX MATCH "[0-9]+" _exoguard_mujoco_version "${_mj_line}")
endif()
if(NOT DART_FOUND OR NOT TARGET dart OR NOT EXOGUARD_MUJOCO_INCLUDE_DIR OR NOT EXOGUARD_MUJOCO_LIBRARY
   OR NOT _exoguard_mujoco_version MATCHES "^22[0-9]$")
  if(DART_FOUND)
    set(_dart_state "${DART_VERSION}")
  else()
    set(_dart_state "not found")
  endif()
  message(STATUS "ExoGuard: peer benchmark (bench/) skipped: needs DART 6.12 and MuJoCo 2.2 "
                 "(apt-get install libdart-dev libmujoco-dev); DART: ${_dart_state}, MuJoCo header "
                 "version: '${_exoguard_mujoco_version}'")
  return()
endif()
if(NOT TARGET exoguard_mujoco)
  add_library(exoguard_mujoco INTERFACE)
  target_include_directories(exoguard_mujoco INTERFACE ${EXOGUARD_MUJOCO_INCLUDE_DIR})
  target_link_libraries(exoguard_mujoco INTERFACE ${EXOGUARD_MUJOCO_LIBRARY})
endif()
message(STATUS "ExoGuard: peer benchmark exoguard_peer_bench (DART ${DART_VERSION}, MuJoCo ${_exoguard_mujoco_version})")

add_executable(exoguard_peer_bench EXCLUDE_FROM_ALL
  peer_bench_main.cpp
  common.cpp
  simbody_engine.cpp
  dart_engine.cpp
  mujoco_engine.cpp
  integrator_study.cpp
)
target_include_directories(exoguard_peer_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(exoguard_peer_bench PRIVATE exoguard::controllers exoguard::model dart exoguard_mujoco
  CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
# The Simbody ABI guard and warnings, as every ExoGuard target (no NDEBUG anywhere in these TUs).
exoguard_target_defaults(exoguard_peer_bench)
