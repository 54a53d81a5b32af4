#include "rl/gae.h"

#include <stdexcept>
#include <string>

namespace exoguard::learning {

GaeResult calcGae(const std::vector<double>& rewards, const std::vector<double>& values,
                  const std::vector<StepEnd>& ends, const std::vector<double>& bootstrapValues,
                  double gamma, double lambda) {
  const std::size_t T = rewards.size();
  if (values.size() != T || ends.size() != T || bootstrapValues.size() != T)
    throw std::invalid_argument("calcGae: sizes differ (rewards " + std::to_string(T) +
                                ", values " + std::to_string(values.size()) + ", ends " +
                                std::to_string(ends.size()) + ", bootstrapValues " +
                                std::to_string(bootstrapValues.size()) + ")");
  if (T > 0 && ends.back() == StepEnd::kContinue)
    throw std::invalid_argument(
        "calcGae: the last step is kContinue; mark the end of the buffer as kTruncated");
  if (!(gamma >= 0 && gamma <= 1) || !(lambda >= 0 && lambda <= 1))
    throw std::invalid_argument("calcGae: gamma " + std::to_string(gamma) + ", lambda " +
                                std::to_string(lambda) + ", expected both in [0, 1]");
  GaeResult out;
  out.advantages.assign(T, 0.0);
  out.returns.assign(T, 0.0);
  double nextAdvantage = 0;
  for (std::size_t i = T; i-- > 0;) {
    double nextValue = 0;
    switch (ends[i]) {
      case StepEnd::kContinue:
        nextValue = values[i + 1];
        break;
      case StepEnd::kTerminated:
        nextValue = 0;
        nextAdvantage = 0;
        break;
      case StepEnd::kTruncated:
        nextValue = bootstrapValues[i];
        nextAdvantage = 0;
        break;
    }
    const double delta = rewards[i] + gamma * nextValue - values[i];
    nextAdvantage = delta + gamma * lambda * nextAdvantage;
    out.advantages[i] = nextAdvantage;
    out.returns[i] = nextAdvantage + values[i];
  }
  return out;
}

}  // namespace exoguard::learning
