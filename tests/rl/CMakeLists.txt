# Tests of exoguard::rl: closed-form and finite-difference checks, determinism, checkpoints. They
# link exoguard::rl alone, so they build with no Simbody on their include path.
set(_rl_deps exoguard::rl)
exoguard_add_test(rl_networks SOURCES test_networks.cpp LABELS unit DEPS ${_rl_deps})
exoguard_add_test(rl_optim SOURCES test_optim.cpp LABELS unit DEPS ${_rl_deps})
exoguard_add_test(rl_gae SOURCES test_gae.cpp LABELS unit DEPS ${_rl_deps})
exoguard_add_test(rl_config SOURCES test_config.cpp LABELS unit DEPS ${_rl_deps})
exoguard_add_test(rl_checkpoint SOURCES test_checkpoint.cpp LABELS unit DEPS ${_rl_deps})
exoguard_add_test(rl_rollout SOURCES test_rollout.cpp LABELS unit DEPS ${_rl_deps})
exoguard_add_test(rl_ppo_update SOURCES test_ppo_update.cpp LABELS unit DEPS ${_rl_deps})
exoguard_add_test(rl_bench SOURCES test_bench.cpp LABELS unit DEPS ${_rl_deps})
foreach(_t networks optim gae config checkpoint rollout ppo_update bench)
  exoguard_assert_no_simbody(test_rl_${_t})
endforeach()

# The deployed inference code builds with Eigen alone (no exoguard::rl, MPI, fmt, Simbody).
add_executable(test_rl_exported_policy_standalone
  test_exported_policy_standalone.cpp ${PROJECT_SOURCE_DIR}/rl/exported_policy.cpp)
target_include_directories(test_rl_exported_policy_standalone PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_rl_exported_policy_standalone PRIVATE Eigen3::Eigen)
exoguard_target_defaults(test_rl_exported_policy_standalone)
add_test(NAME rl_exported_policy_standalone COMMAND test_rl_exported_policy_standalone)
set_tests_properties(rl_exported_policy_standalone PROPERTIES LABELS unit TIMEOUT 60)
