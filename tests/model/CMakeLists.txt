exoguard_add_test(model_structure SOURCES test_model_structure.cpp LABELS unit DEPS exoguard::model)
exoguard_add_test(model_dynamics SOURCES test_dynamics.cpp LABELS unit DEPS exoguard::controllers)
exoguard_add_test(reference_motion SOURCES test_reference_motion.cpp LABELS unit DEPS exoguard::model)
exoguard_add_test(model_behaviour SOURCES test_behaviour.cpp LABELS regression DEPS exoguard::controllers)
