# Tests of exoguard::numerics: the bounded optimizers, the fixed point and Floquet multipliers.
exoguard_add_test(numerics_tuning_solvers SOURCES test_tuning_solvers.cpp LABELS unit DEPS exoguard::numerics)
exoguard_add_test(numerics_floquet SOURCES test_floquet.cpp LABELS unit DEPS exoguard::numerics exoguard::model)
exoguard_add_test(numerics_poincare_fit SOURCES test_poincare_fit.cpp LABELS unit DEPS exoguard::numerics)
