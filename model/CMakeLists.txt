# exoguard::model — the Simbody human + exoskeleton, contact, pushes, sensors, reference motion.
exoguard_library(model
  SOURCES
    model_description.cpp
    model_summary.cpp
    model_config.cpp
    human_profile.cpp
    physiological_actuation.cpp
    human_exo_system.cpp
    push.cpp
    semi_explicit_euler_stepper.cpp
    velocity_damping.cpp
    simulation.cpp
    reference_motion.cpp
    sensors.cpp
    fall_detector.cpp
    inverse_dynamics.cpp
  DEPS
    exoguard::config
    SimTKsimbody SimTKmath SimTKcommon
    Eigen3::Eigen
    tomlplusplus::tomlplusplus
    nlohmann_json::nlohmann_json
    fmt::fmt
)
