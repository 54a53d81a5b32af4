# The exoguard command-line program.
add_executable(exoguard
  main.cpp
  model_setup.cpp
  policy_setup.cpp
  motion_viewer.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/source_commit.cpp
  cmd_model.cpp
  cmd_simulate.cpp
  cmd_bench.cpp
  cmd_validate.cpp
  cmd_reference.cpp
  cmd_train.cpp
  cmd_recovery.cpp
  cmd_evaluate.cpp
  cmd_evaluate_task.cpp
  cmd_stability.cpp
  cmd_dataset.cpp
  cmd_predictor.cpp
  cmd_tune.cpp
  cmd_scale.cpp
  cmd_analyze.cpp
  cmd_dataset_pack.cpp
  cmd_policy.cpp
  cmd_predictor_ship.cpp
  cmd_device_ship.cpp
  artifact_dir.cpp
  fall_data_parts.cpp
  policy_score.cpp
  self_process.cpp
)
# The commit the program is built from (cli/source_commit.h), regenerated at every build.
add_custom_target(exoguard_source_commit
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/source_commit.cpp
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/source_commit.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/SourceCommit.cmake
  COMMENT "The commit exoguard is built from")
add_dependencies(exoguard exoguard_source_commit)
target_include_directories(exoguard PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(exoguard PRIVATE exoguard::experiments exoguard::identification exoguard::numerics
  exoguard::tasks_falls exoguard::tasks_recovery exoguard::tasks_walk exoguard::tasks_cartpole exoguard::predictor
  exoguard::rl exoguard::validation exoguard::controllers exoguard::model exoguard::config CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json ZLIB::ZLIB)
exoguard_target_defaults(exoguard)
