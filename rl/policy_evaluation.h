// Deterministic evaluation of a policy on an environment (no exploration noise).
#pragma once

#include "rl/environment.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <vector>

namespace exoguard::learning {

/// Maps a raw observation o (env's size) to the action a to apply (env's size), e.g. the
/// exported policy's mean action, or μ(õ) of a trained GaussianPolicy with its normaliser.
using PolicyFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd& observation)>;

/// Returns and lengths of evaluation episodes.
struct EvaluationResult {
  std::vector<double> returns;  ///< undiscounted return per episode
  std::vector<int> lengths;     ///< steps per episode
  double meanReturn = 0;
  double meanLength = 0;
};

/// Runs `episodes` episodes, episode e from env.reset(firstSeed + e), each until the env ends
/// it or `maxSteps` steps have passed.
/// @throws std::invalid_argument if episodes < 1 or maxSteps < 1.
EvaluationResult evaluatePolicy(Environment& env, const PolicyFunction& policy, int episodes,
                                std::uint64_t firstSeed, int maxSteps);

}  // namespace exoguard::learning
