# Tests of tasks/: PPO on the Simbody cart-pole (trainer, kill-and-resume, the learning test), the
# walking and recovery tasks, the fall data. Labels: unit; validation for the learning test;
# integration for the runs under mpiexec with 2 ranks.

# A training program for the tests that run in a child process or under mpirun.
add_executable(tasks_train_helper train_helper.cpp)
target_link_libraries(tasks_train_helper PRIVATE exoguard::tasks_cartpole)
exoguard_target_defaults(tasks_train_helper)

exoguard_add_test(tasks_trainer SOURCES test_trainer.cpp LABELS unit DEPS exoguard::tasks_cartpole)

# Kill-and-resume through child processes, with 1 rank and under mpiexec with 2.
exoguard_add_test(tasks_resume SOURCES test_resume.cpp LABELS unit DEPS exoguard::tasks_cartpole)
target_compile_definitions(test_tasks_resume PRIVATE
  EXOGUARD_TRAIN_HELPER="$<TARGET_FILE:tasks_train_helper>"
  EXOGUARD_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(test_tasks_resume tasks_train_helper)
add_test(NAME tasks_resume_2ranks COMMAND test_tasks_resume)
set_tests_properties(tasks_resume_2ranks PROPERTIES LABELS integration TIMEOUT 600
  ENVIRONMENT "EXOGUARD_TEST_MPI_RANKS=2")

# The learning test: 1 rank directly, 2 ranks under mpiexec (the same binary).
exoguard_add_test(tasks_cartpole_learning SOURCES test_cartpole_learning.cpp LABELS validation
  DEPS exoguard::tasks_cartpole)
add_test(NAME tasks_cartpole_learning_2ranks
  COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2
          $<TARGET_FILE:test_tasks_cartpole_learning>)
set_tests_properties(tasks_cartpole_learning_2ranks PROPERTIES LABELS integration TIMEOUT 600)

# The walking task.
exoguard_add_test(tasks_walk_task SOURCES test_walk_task.cpp LABELS unit DEPS exoguard::tasks_walk)
exoguard_add_test(tasks_walk_curriculum SOURCES test_walk_curriculum.cpp LABELS unit DEPS exoguard::tasks_walk)
exoguard_add_test(tasks_walk_schedule SOURCES test_walk_schedule.cpp LABELS unit DEPS exoguard::tasks_walk)

# The recovery device: torque clamp, gate, zero policy, determinism, config.
exoguard_add_test(tasks_recovery SOURCES test_recovery.cpp LABELS unit
  DEPS exoguard::tasks_recovery exoguard::tasks_falls)
# Pushes near a stability region's boundary: interpolation, files, config.
exoguard_add_test(tasks_push_boundary SOURCES test_push_boundary.cpp LABELS unit DEPS exoguard::tasks_recovery)

# The fall data.
exoguard_add_test(tasks_fall_dataset SOURCES test_fall_dataset.cpp LABELS unit DEPS exoguard::tasks_falls)

# Every shipped training config (configs/, trained/*/train_config.toml) reads with the code.
exoguard_add_test(tasks_shipped_configs SOURCES test_shipped_configs.cpp LABELS regression
  DEPS exoguard::tasks_recovery)
