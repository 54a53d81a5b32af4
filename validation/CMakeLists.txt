# exoguard::validation — gait analysis against the literature and the `exoguard validate` report.
# Depends on Eigen, fmt, nlohmann_json and tomlplusplus, and for the solver cores of `exoguard tune`
# (bounded_optimizer, fixed_point) on Ipopt, SUNDIALS KINSOL and SimTKmath's CMA-ES. Not on model/ (it takes
# a GaitTrial); only model/input_error.h, header-only, through the project root on the include path.
exoguard_library(validation
  SOURCES
    csv_table.cpp
    gait_trial.cpp
    gait_events.cpp
    gait_statistics.cpp
    winter_reference.cpp
    gait_metrics.cpp
    foot_placement.cpp
    moore2015.cpp
    thresholds.cpp
    report.cpp
    gait_suites.cpp
    trial_summary.cpp
    stability_region.cpp
    bounded_optimizer.cpp
    fixed_point.cpp
  DEPS
    Eigen3::Eigen
    fmt::fmt
    nlohmann_json::nlohmann_json
    tomlplusplus::tomlplusplus
    exoguard::ipopt
    SUNDIALS::kinsol_shared
    SUNDIALS::nvecserial_shared
    SUNDIALS::sunlinsoldense_shared
    SUNDIALS::sunmatrixdense_shared
    SimTKmath
)

if(GNUPLOT_EXECUTABLE)
  target_compile_definitions(exoguard_validation PRIVATE EXOGUARD_GNUPLOT="${GNUPLOT_EXECUTABLE}")
endif()

# Fits the foot-placement references and writes reference_data/foot_placement_moore2015.json.
add_executable(exoguard_fit_foot_placement fit_foot_placement_main.cpp)
target_link_libraries(exoguard_fit_foot_placement PRIVATE exoguard::validation)
exoguard_target_defaults(exoguard_fit_foot_placement)

# exoguard::validation_model — the parts of issue 10 that need the Simbody model: `exoguard tune`
# (tuning), subject scaling and marker inverse kinematics (`exoguard scale`), and the Simbody
# stride maps of `exoguard analyze floquet`. Kept apart so exoguard::validation stays model-free.
exoguard_library(validation_model
  SOURCES
    tuning.cpp
    subject_scaling.cpp
    marker_ik.cpp
    floquet.cpp
  DEPS
    exoguard::validation
    exoguard::model
)

# exoguard::validation_experiments — stability regions of trained walking policies and recovery devices,
# and the paper's four experiments as `exoguard validate` suites (issue 9): needs the model and learning/.
exoguard_library(validation_experiments
  SOURCES
    stability_experiment.cpp
    experiment_suites.cpp
  DEPS
    exoguard::validation
    exoguard::learning
)
