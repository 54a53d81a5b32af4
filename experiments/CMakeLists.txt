# exoguard::experiments — stability regions of walking policies and recovery devices, and the
# paper's experiments as `exoguard validate` suites; a rollout or the reference clip as a GaitTrial.
exoguard_library(experiments
  SOURCES
    stability_region.cpp
    stability_experiment.cpp
    experiment_suites.cpp
    suite_support.cpp
    rollout_gait_trial.cpp
    clip_gait_trial.cpp
    stability_suite.cpp
    timing_suite.cpp
    torques_suite.cpp
    design_suite.cpp
    older_suite.cpp
  DEPS
    exoguard::validation
    exoguard::tasks_recovery
)
