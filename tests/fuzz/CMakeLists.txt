# libFuzzer targets, one per parser (tests/fuzz/README.md). Built only with -DEXOGUARD_FUZZ=ON and
# clang (tools/run_fuzzers.sh), where every library is compiled with ASan + UBSan. Each ctest entry
# runs its target for EXOGUARD_FUZZ_SECONDS on a working copy of its seed corpus.
set(EXOGUARD_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs under ctest")
set(_fuzz_targets
  exported_policy=exoguard::rl
  checkpoint=exoguard::rl
  csv_table=exoguard::validation
  thresholds=exoguard::validation
  ppo_config=exoguard::rl
  push_spec=exoguard::model
  human_description=exoguard::model
  model_config=exoguard::model
  walk_task_config=exoguard::tasks_walk
  device_config=exoguard::tasks_recovery
  fall_dataset=exoguard::tasks_falls
  svm_model=exoguard::predictor
)
foreach(entry ${_fuzz_targets})
  string(REPLACE "=" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 lib)
  add_executable(fuzz_${name} fuzz_${name}.cpp fuzz_main.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${lib})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  exoguard_target_defaults(fuzz_${name})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name})
  add_test(NAME fuzz_${name}
    COMMAND sh -c "mkdir -p \"$1\" && exec \"$0\" -max_total_time=${EXOGUARD_FUZZ_SECONDS} -print_final_stats=1 -rss_limit_mb=2048 -timeout=10 \"$1\" \"$2\""
            $<TARGET_FILE:fuzz_${name}> ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 7200)
endforeach()
target_compile_definitions(fuzz_svm_model PRIVATE EXOGUARD_FUZZ_PREDICTOR_DIR="${PROJECT_SOURCE_DIR}/tests/data/tiny_predictor")
