// Learning-rate schedules of the PPO optimiser.
#pragma once

#include <cstdint>

namespace exoguard::learning {

/// Shape of α over training.
enum class LrSchedule : std::uint8_t {
  kConstant = 0,  ///< α = α₀
  kLinear = 1,    ///< α = α₀ (1 − (1 − f) p), p = samples done / sample budget ∈ [0, 1]
};

/// α for the update that follows `samplesDone` collected samples out of `totalSamples`.
/// @param initialRate α₀ > 0; @param finalFraction f ∈ [0, 1] (α at the end, as a fraction of
/// α₀). Clamped at the end of the budget.
double calcLearningRate(LrSchedule schedule, double initialRate, double finalFraction,
                        std::int64_t samplesDone, std::int64_t totalSamples);

}  // namespace exoguard::learning
