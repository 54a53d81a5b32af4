# Tests of the fall predictor: scaling, the SVM, cross-validation and lead time on labelled data.
exoguard_add_test(predictor_fall_predictor SOURCES test_fall_predictor.cpp LABELS unit
  DEPS exoguard::tasks_falls exoguard::libsvm)
