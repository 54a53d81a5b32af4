# Tests of exoguard::learning. Labels: unit (closed-form and finite-difference checks,
# determinism, checkpoints) and validation (the PPO learning test on a Simbody cart-pole).
set(_learning_deps exoguard::learning)

exoguard_add_test(learning_networks SOURCES test_networks.cpp LABELS unit DEPS ${_learning_deps})
exoguard_add_test(learning_optim SOURCES test_optim.cpp LABELS unit DEPS ${_learning_deps})
exoguard_add_test(learning_gae SOURCES test_gae.cpp LABELS unit DEPS ${_learning_deps})
exoguard_add_test(learning_config SOURCES test_config.cpp LABELS unit DEPS ${_learning_deps})
exoguard_add_test(learning_checkpoint SOURCES test_checkpoint.cpp LABELS unit DEPS ${_learning_deps})
