// The learning-curve figure of a run (gnuplot, PNG and SVG).
#pragma once

#include <filesystem>
#include <string>

namespace exoguard::learning {

/// Plots mean_return and mean_episode_length against samples from a TrainingLog CSV into
/// "<stem>.png" (pngcairo, 1000 × 600 px) and "<stem>.svg", through a gnuplot script written to
/// "<stem>.gp". Returns an empty string on success, else why not (gnuplot missing or failing),
/// so that a training run can go on without its figure.
std::string writeLearningCurveFigure(const std::filesystem::path& csvPath,
                                     const std::filesystem::path& outputStem,
                                     const std::string& title);

}  // namespace exoguard::learning
