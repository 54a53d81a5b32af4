#include "rl/lr_schedule.h"

#include <algorithm>
#include <cmath>

namespace exoguard::learning {

double calcLearningRate(LrSchedule schedule, double initialRate, double finalFraction,
                        std::int64_t samplesDone, std::int64_t totalSamples) {
  switch (schedule) {
    case LrSchedule::kConstant:
      return initialRate;
    case LrSchedule::kLinear: {
      const double p = totalSamples > 0
                           ? std::clamp(double(samplesDone) / double(totalSamples), 0.0, 1.0)
                           : 1.0;
      return initialRate * (1.0 - (1.0 - finalFraction) * p);
    }
    case LrSchedule::kAdaptiveKl:
      return initialRate;  // the trainer carries the adapted rate from update to update
  }
  return initialRate;
}

double adaptLearningRate(double rate, double approxKl, const AdaptiveLrLimits& limits) {
  if (std::isfinite(approxKl) && approxKl >= 0) {
    if (approxKl > 2.0 * limits.desiredKl)
      rate /= 1.5;
    else if (approxKl < 0.5 * limits.desiredKl)
      rate *= 1.5;
  }
  return std::clamp(rate, limits.minRate, limits.maxRate);
}

}  // namespace exoguard::learning
