# Debian's libsimbody is compiled WITHOUT NDEBUG. SimTKcommon/internal/StateImpl.h adds data members
# under #ifndef NDEBUG, so a translation unit compiled with -DNDEBUG sees a different State layout
# from the library's and corrupts the heap (segfault in realizeTopology()). This file makes that
# impossible to build by accident:
#  1. it strips -DNDEBUG from CMake's per-configuration flags (Release adds it by default), loudly;
#  2. every target force-includes cmake/simbody_abi_guard.h, which stops the compile with #error
#     if NDEBUG is still defined from anywhere (CXXFLAGS, a target definition, a header).
# Set EXOGUARD_SIMBODY_NDEBUG_ABI=ON only when linking a Simbody that was itself built with NDEBUG.

set(_exoguard_flag_vars CMAKE_CXX_FLAGS CMAKE_CXX_FLAGS_RELEASE CMAKE_CXX_FLAGS_RELWITHDEBINFO
    CMAKE_CXX_FLAGS_MINSIZEREL CMAKE_CXX_FLAGS_DEBUG)
if(NOT EXOGUARD_SIMBODY_NDEBUG_ABI)
  foreach(_var IN LISTS _exoguard_flag_vars)
    if("${${_var}}" MATCHES "(^| )[-/]D *NDEBUG")
      string(REGEX REPLACE "(^| )[-/]D *NDEBUG" "" _stripped "${${_var}}")
      if(_var STREQUAL "CMAKE_CXX_FLAGS")
        message(WARNING "ExoGuard: removed -DNDEBUG from ${_var}: Debian's Simbody is built without "
                        "NDEBUG and code compiled with it crashes (different State layout). "
                        "See README, 'Simbody and NDEBUG'.")
      else()
        message(STATUS "ExoGuard: removed -DNDEBUG from ${_var} (Simbody ABI, see README)")
      endif()
      set(${_var} "${_stripped}" CACHE STRING "" FORCE)
      set(${_var} "${_stripped}")
    endif()
  endforeach()
  set(EXOGUARD_SIMBODY_ABI_DEFINE EXOGUARD_SIMBODY_DEBUG_ABI=1)
else()
  message(STATUS "ExoGuard: linking a Simbody built with NDEBUG; NDEBUG allowed")
  set(EXOGUARD_SIMBODY_ABI_DEFINE EXOGUARD_SIMBODY_DEBUG_ABI=0)
endif()
set(EXOGUARD_ABI_GUARD_HEADER "${CMAKE_CURRENT_LIST_DIR}/simbody_abi_guard.h")
