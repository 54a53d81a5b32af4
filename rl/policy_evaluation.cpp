#include "rl/policy_evaluation.h"

#include <stdexcept>
#include <string>

namespace exoguard::learning {

EvaluationResult evaluatePolicy(Environment& env, const PolicyFunction& policy, int episodes,
                                std::uint64_t firstSeed, int maxSteps) {
  if (episodes < 1 || maxSteps < 1)
    throw std::invalid_argument("evaluatePolicy: episodes " + std::to_string(episodes) +
                                ", maxSteps " + std::to_string(maxSteps) + "; expected both >= 1");
  EvaluationResult out;
  for (int e = 0; e < episodes; ++e) {
    Eigen::VectorXd o = env.reset(firstSeed + std::uint64_t(e));
    double total = 0;
    int steps = 0;
    while (steps < maxSteps) {
      StepResult r = env.step(policy(o));
      total += r.reward;
      ++steps;
      if (r.end != StepEnd::kContinue) break;
      o = std::move(r.observation);
    }
    out.returns.push_back(total);
    out.lengths.push_back(steps);
    out.meanReturn += total / episodes;
    out.meanLength += double(steps) / episodes;
  }
  return out;
}

}  // namespace exoguard::learning
