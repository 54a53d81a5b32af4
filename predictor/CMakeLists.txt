# exoguard::predictor — the deployed fall predictor: an RBF SVM (libsvm) on the device's delayed
# sensor features, its feature scaling and its training.
exoguard_library(predictor
  SOURCES
    fall_predictor.cpp
    svm_scaling.cpp
    svm_training.cpp
  DEPS
    exoguard::model
    exoguard::libsvm
    nlohmann_json::nlohmann_json
    fmt::fmt
)
