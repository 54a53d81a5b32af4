# exoguard_library(NAME SOURCES ... DEPS ...): one library per folder, alias exoguard::NAME.
function(exoguard_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(exoguard_${name} STATIC ${ARG_SOURCES})
  add_library(exoguard::${name} ALIAS exoguard_${name})
  target_include_directories(exoguard_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(exoguard_${name} PUBLIC ${ARG_DEPS})
  exoguard_target_defaults(exoguard_${name})
endfunction()

# Options every ExoGuard target gets: the Simbody ABI guard and warnings.
function(exoguard_target_defaults target)
  target_compile_definitions(${target} PUBLIC ${EXOGUARD_SIMBODY_ABI_DEFINE}
    EXOGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${target} PRIVATE -include ${EXOGUARD_ABI_GUARD_HEADER}
    -Wall -Wextra -Wno-deprecated-declarations)
endfunction()
