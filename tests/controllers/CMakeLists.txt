# Tests of exoguard::controllers: the one control step and the rollout built on it.
exoguard_add_test(controllers_control_step SOURCES test_control_step.cpp LABELS unit DEPS exoguard::controllers)
