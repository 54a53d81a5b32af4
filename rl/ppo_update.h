// The optimisation phase of one PPO iteration: epochs of shuffled minibatch Adam steps.
#pragma once

#include "rl/adam.h"
#include "rl/ppo_config.h"
#include "rl/ppo_loss.h"

#include <random>

namespace exoguard::learning {

/// Means over all minibatch steps of one update (for the logs).
struct PpoUpdateStats {
  double policyLoss = 0, valueLoss = 0, entropy = 0, approxKl = 0, clipFraction = 0;
  double gradNorm = 0;  ///< ‖∂L/∂[φ, ψ]‖₂ before clipping
  int epochsDone = 0;   ///< < config.epochs when the target KL stopped the update early
  int minibatchSteps = 0;
  double learningRate = 0;  ///< α after the update (changed only by lr_schedule = "adaptive_kl")
  double maxApproxKl = 0;   ///< the largest minibatch KL measured, that of a kl_stop included
};

/// For each epoch: a permutation of the N samples from `rng` (std::shuffle), minibatches of
/// config.minibatchSize (the last one smaller when N is not a multiple), advantages standardised
/// per minibatch if config.normalizeAdvantages, L = L_clip + c_V L_V − c_H H (ppo_loss.h), the
/// gradient over [φ, ψ] clipped to config.maxGradNorm, one Adam step with `learningRate`. If
/// config.targetKl > 0 the update stops after the epoch whose mean approx KL exceeds
/// 1.5 targetKl (config.klStop == kEpoch), or before the first minibatch step, after the first
/// of the update, whose minibatch's KL exceeds it (kMinibatch; that step is not taken and the
/// unfinished epoch is not counted in epochsDone). With config.lrSchedule == kAdaptiveKl,
/// `learningRate` is only the starting α, adapted by adaptLearningRate(): with lrAdapt ==
/// kMinibatch before each minibatch step after the first, to that minibatch's approximate KL;
/// with kUpdate once at the end, to stats.maxApproxKl. stats.learningRate returns the final α.
/// `adam` covers [φ, ψ] (policy then value parameters).
/// @param data all N samples of the iteration (raw, un-normalised advantages).
template <class Scalar>
PpoUpdateStats runPpoUpdate(GaussianPolicy<Scalar>& policy, ValueNetwork<Scalar>& value,
                            Adam<Scalar>& adam, const PpoMinibatch<Scalar>& data,
                            const PpoConfig& config, double learningRate, std::mt19937_64& rng);

extern template PpoUpdateStats runPpoUpdate<float>(GaussianPolicy<float>&, ValueNetwork<float>&,
                                                   Adam<float>&, const PpoMinibatch<float>&,
                                                   const PpoConfig&, double, std::mt19937_64&);
extern template PpoUpdateStats runPpoUpdate<double>(GaussianPolicy<double>&,
                                                    ValueNetwork<double>&, Adam<double>&,
                                                    const PpoMinibatch<double>&, const PpoConfig&,
                                                    double, std::mt19937_64&);

}  // namespace exoguard::learning
