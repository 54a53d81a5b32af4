# exoguard::identification — what OpenSim calls its tools: fitting model and controller parameters
# to the validation measures (`exoguard tune`), subject scaling and marker inverse kinematics
# (`exoguard scale`).
exoguard_library(identification
  SOURCES
    tuning.cpp
    subject_scaling.cpp
    marker_ik.cpp
  DEPS
    exoguard::validation
    exoguard::numerics
    exoguard::model
)
