# Tests of exoguard::experiments: the region search and the stability experiment on walkers.
exoguard_add_test(experiments_stability_region SOURCES test_stability_region.cpp LABELS unit DEPS exoguard::experiments)
exoguard_add_test(experiments_stability_experiment SOURCES test_stability_experiment.cpp LABELS unit DEPS exoguard::experiments)
