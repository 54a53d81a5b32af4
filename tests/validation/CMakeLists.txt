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


exoguard_add_test(validation_trial_summary
  SOURCES test_trial_summary.cpp
  LABELS unit
  DEPS exoguard::validation)

exoguard_add_test(validation_gait_statistics
  SOURCES test_gait_statistics.cpp
  LABELS unit
  DEPS exoguard::validation)

exoguard_add_test(validation_paired_outcomes SOURCES test_paired_outcomes.cpp LABELS unit DEPS exoguard::validation)
exoguard_add_test(validation_bootstrap SOURCES test_bootstrap.cpp LABELS unit DEPS exoguard::validation)
