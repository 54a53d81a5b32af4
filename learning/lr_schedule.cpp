#include "learning/lr_schedule.h"

#include <algorithm>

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
  }
  return initialRate;
}

}  // namespace exoguard::learning
