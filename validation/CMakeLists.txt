# exoguard::validation — gait analysis against the literature and the `exoguard validate` report:
# reference data readers, gait events, metrics and statistics, thresholds, paired outcomes and the
# report. No model: it takes a GaitTrial.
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
    paired_outcomes.cpp
    bootstrap.cpp
    thresholds.cpp
    report.cpp
    gait_suites.cpp
    trial_summary.cpp
  DEPS
    exoguard::config
    Eigen3::Eigen
    fmt::fmt
    nlohmann_json::nlohmann_json
    tomlplusplus::tomlplusplus
)
if(GNUPLOT_EXECUTABLE)
  target_compile_definitions(exoguard_validation PRIVATE EXOGUARD_GNUPLOT="${GNUPLOT_EXECUTABLE}")
endif()

# Fits the foot-placement references and writes reference_data/foot_placement_moore2015.json.
add_executable(exoguard_fit_foot_placement fit_foot_placement_main.cpp)
target_link_libraries(exoguard_fit_foot_placement PRIVATE exoguard::validation)
exoguard_target_defaults(exoguard_fit_foot_placement)
