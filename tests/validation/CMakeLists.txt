# Tests of exoguard::validation and the shipped reference data. Data via EXOGUARD_SOURCE_DIR.
exoguard_add_test(validation_gait_events
  SOURCES test_gait_events.cpp
  LABELS unit
  DEPS exoguard::validation)

exoguard_add_test(validation_metrics
  SOURCES test_metrics.cpp
  LABELS unit
  DEPS exoguard::validation)

exoguard_add_test(validation_foot_placement
  SOURCES test_foot_placement.cpp
  LABELS unit
  DEPS exoguard::validation)

exoguard_add_test(validation_input_errors
  SOURCES test_input_errors.cpp
  LABELS unit
  DEPS exoguard::validation)

exoguard_add_test(validation_winter_suites
  SOURCES test_winter_suites.cpp
  LABELS validation
  DEPS exoguard::validation)

exoguard_add_test(validation_reference_data
  SOURCES test_reference_data.cpp
  LABELS validation
  DEPS exoguard::validation)

exoguard_add_test(validation_stability_region SOURCES test_stability_region.cpp LABELS unit DEPS exoguard::validation)
exoguard_add_test(validation_tuning_solvers SOURCES test_tuning_solvers.cpp LABELS unit DEPS exoguard::validation)
exoguard_add_test(validation_tune SOURCES test_tune.cpp LABELS unit DEPS exoguard::validation_model)
exoguard_add_test(validation_ik SOURCES test_ik.cpp LABELS unit DEPS exoguard::validation_model)
exoguard_add_test(validation_floquet SOURCES test_floquet.cpp LABELS unit DEPS exoguard::validation_model)
exoguard_add_test(validation_stability_experiment SOURCES test_stability_experiment.cpp LABELS unit DEPS exoguard::validation_experiments)

exoguard_add_test(validation_trial_summary
  SOURCES test_trial_summary.cpp
  LABELS unit
  DEPS exoguard::validation)

exoguard_add_test(validation_gait_statistics
  SOURCES test_gait_statistics.cpp
  LABELS unit
  DEPS exoguard::validation)
