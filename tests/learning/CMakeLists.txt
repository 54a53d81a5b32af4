# Tests of exoguard::learning. Labels: unit (closed-form and finite-difference checks,
# determinism, checkpoints) and validation (the PPO learning test on a Simbody cart-pole).
set(_learning_deps exoguard::learning)

exoguard_add_test(learning_networks SOURCES test_networks.cpp LABELS unit DEPS ${_learning_deps})
exoguard_add_test(learning_optim SOURCES test_optim.cpp LABELS unit DEPS ${_learning_deps})
exoguard_add_test(learning_gae SOURCES test_gae.cpp LABELS unit DEPS ${_learning_deps})
exoguard_add_test(learning_config SOURCES test_config.cpp LABELS unit DEPS ${_learning_deps})
exoguard_add_test(learning_checkpoint SOURCES test_checkpoint.cpp LABELS unit DEPS ${_learning_deps})
exoguard_add_test(learning_rollout SOURCES test_rollout.cpp LABELS unit DEPS ${_learning_deps})
exoguard_add_test(learning_ppo_update SOURCES test_ppo_update.cpp LABELS unit DEPS ${_learning_deps})

# A training program for the tests that run in a child process or under mpirun.
add_executable(learning_train_helper train_helper.cpp)
target_link_libraries(learning_train_helper PRIVATE exoguard::learning)
exoguard_target_defaults(learning_train_helper)

exoguard_add_test(learning_trainer SOURCES test_trainer.cpp LABELS unit DEPS ${_learning_deps})

# Kill-and-resume through child processes, with 1 rank and under mpiexec with 2.
exoguard_add_test(learning_resume SOURCES test_resume.cpp LABELS unit DEPS ${_learning_deps})
target_compile_definitions(test_learning_resume PRIVATE
  EXOGUARD_TRAIN_HELPER="$<TARGET_FILE:learning_train_helper>"
  EXOGUARD_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(test_learning_resume learning_train_helper)
add_test(NAME learning_resume_2ranks COMMAND test_learning_resume)
set_tests_properties(learning_resume_2ranks PROPERTIES LABELS unit TIMEOUT 600
  ENVIRONMENT "EXOGUARD_TEST_MPI_RANKS=2")

# The learning test: 1 rank directly, 2 ranks under mpiexec (the same binary).
exoguard_add_test(learning_cartpole SOURCES test_cartpole_learning.cpp LABELS validation
  DEPS ${_learning_deps})
add_test(NAME learning_cartpole_2ranks
  COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2
          $<TARGET_FILE:test_learning_cartpole>)
set_tests_properties(learning_cartpole_2ranks PROPERTIES LABELS validation TIMEOUT 600)

exoguard_add_test(learning_bench SOURCES test_bench.cpp LABELS unit DEPS ${_learning_deps})

# The deployed inference code builds with Eigen alone (no exoguard::learning, MPI, fmt, Simbody).
add_executable(test_learning_exported_policy_standalone
  test_exported_policy_standalone.cpp ${PROJECT_SOURCE_DIR}/learning/exported_policy.cpp)
target_include_directories(test_learning_exported_policy_standalone PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_learning_exported_policy_standalone PRIVATE Eigen3::Eigen)
exoguard_target_defaults(test_learning_exported_policy_standalone)
add_test(NAME learning_exported_policy_standalone COMMAND test_learning_exported_policy_standalone)
set_tests_properties(learning_exported_policy_standalone PROPERTIES LABELS unit TIMEOUT 60)

# The walking task (issue 5).
exoguard_add_test(learning_walk_task SOURCES test_walk_task.cpp LABELS unit DEPS exoguard::learning)
exoguard_add_test(learning_walk_curriculum SOURCES test_walk_curriculum.cpp LABELS unit DEPS exoguard::learning)

# The recovery device (issue 8): torque clamp, gate, zero policy, determinism, config.
exoguard_add_test(learning_recovery SOURCES test_recovery.cpp LABELS unit DEPS exoguard::learning)

# The fall predictor (issue 7).
exoguard_add_test(learning_fall_predictor SOURCES test_fall_predictor.cpp LABELS unit DEPS exoguard::learning exoguard::libsvm)
exoguard_add_test(learning_fall_dataset SOURCES test_fall_dataset.cpp LABELS unit DEPS exoguard::learning)

# Pushes near a stability region's boundary (issue 8's recovery task): interpolation, files, config.
exoguard_add_test(learning_push_boundary SOURCES test_push_boundary.cpp LABELS unit DEPS exoguard::learning)
exoguard_add_test(learning_paired_outcomes SOURCES test_paired_outcomes.cpp LABELS unit DEPS exoguard::learning)

# Every shipped training config (learning/configs, trained/*/train_config.toml) reads with the code.
exoguard_add_test(learning_shipped_configs SOURCES test_shipped_configs.cpp LABELS regression DEPS exoguard::learning)
