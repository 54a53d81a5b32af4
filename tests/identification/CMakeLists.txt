# Tests of exoguard::identification: tuning against the validation measures, scaling and IK.
exoguard_add_test(identification_tune SOURCES test_tune.cpp LABELS unit DEPS exoguard::identification)
exoguard_add_test(identification_ik SOURCES test_ik.cpp LABELS unit DEPS exoguard::identification)
