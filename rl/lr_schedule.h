// Learning-rate schedules of the PPO optimiser.
#pragma once

#include <cstdint>

namespace exoguard::learning {

/// Shape of α over training.
enum class LrSchedule : std::uint8_t {
  kConstant = 0,  ///< α = α₀
  kLinear = 1,    ///< α = α₀ (1 − (1 − f) p), p = samples done / sample budget ∈ [0, 1]
  kAdaptiveKl = 2,  ///< α starts at α₀ and follows the measured KL (adaptLearningRate())
};

/// Bounds and target of the KL-adaptive rate.
struct AdaptiveLrLimits {
  double desiredKl = 0.01;  ///< KL(π_old‖π) aimed at [nats]
  double minRate = 1e-5, maxRate = 1e-2;
};

/// How often the KL-adaptive rate adapts.
enum class LrAdapt : std::uint8_t {
  kMinibatch = 0,  ///< rsl_rl's: after every minibatch step but an update's first, on its KL
  kUpdate = 1,     ///< once per update, on the largest minibatch KL the update measured
};

/// α for the update that follows `samplesDone` collected samples out of `totalSamples`.
/// @param initialRate α₀ > 0; @param finalFraction f ∈ [0, 1] (α at the end, as a fraction of
/// α₀). Clamped at the end of the budget.
double calcLearningRate(LrSchedule schedule, double initialRate, double finalFraction,
                        std::int64_t samplesDone, std::int64_t totalSamples);

/// The KL-adaptive rate of rsl_rl (Rudin et al. 2022, "Learning to walk in minutes using massively
/// parallel deep RL"): after a minibatch whose approximate KL from the rollout policy is above
/// 2 desiredKl, α ÷ 1.5; below desiredKl / 2, α × 1.5; clamped to [minRate, maxRate]. A constant α
/// lets the step size in policy space drift with the network's sensitivity; this keeps it near
/// the target. @param approxKl ≥ 0 (a negative or non-finite value leaves α unchanged).
double adaptLearningRate(double rate, double approxKl, const AdaptiveLrLimits& limits);

}  // namespace exoguard::learning
