// Collection of one worker's experience with a frozen policy and normaliser.
#pragma once

#include "learning/environment.h"
#include "learning/gaussian_policy.h"
#include "learning/running_normalizer.h"
#include "learning/value_network.h"

#include <Eigen/Core>

#include <random>
#include <vector>

namespace exoguard::learning {

/// T consecutive steps of one worker, one column or entry per step t.
template <class Scalar>
struct RolloutBuffer {
  Eigen::MatrixXd rawObservations;              ///< o_t as the env returned it (n × T)
  typename Mlp<Scalar>::Matrix observations;    ///< õ_t, normalised (n × T)
  typename Mlp<Scalar>::Matrix actions;         ///< a_t, unclipped samples (k × T)
  std::vector<double> logProbs;                 ///< log π(a_t|õ_t) (T)
  std::vector<double> values;                   ///< V(õ_t) (T)
  std::vector<double> rewards;                  ///< r_t (T)
  std::vector<StepEnd> ends;                    ///< (T); the last is never kContinue
  std::vector<double> bootstrapValues;          ///< V(õ_{t+1}) where ends[t] == kTruncated, else 0
  std::vector<double> episodeReturns;           ///< Σ r of each episode the env ended (not cut by T)
  std::vector<double> episodeLengths;           ///< steps of those episodes
};

/// Runs `steps` steps starting from env.reset(rng()), resetting with a new rng() seed after
/// every episode end; the open episode at the end of the buffer is marked kTruncated and
/// bootstrapped. Actions: a = μ + σε with ε drawn from `rng`. The policy, value network and
/// normaliser are not modified (PPO is on-policy over one iteration).
/// @param normalizer used to map o → õ; nullptr means õ = o.
/// @throws std::runtime_error if the env returns a wrong-sized or non-finite observation or a
/// non-finite reward.
template <class Scalar>
RolloutBuffer<Scalar> collectRollout(Environment& env, const GaussianPolicy<Scalar>& policy,
                                     const ValueNetwork<Scalar>& value,
                                     const RunningNormalizer* normalizer, int steps,
                                     std::mt19937_64& rng);

extern template RolloutBuffer<float> collectRollout<float>(Environment&, const GaussianPolicy<float>&,
                                                           const ValueNetwork<float>&,
                                                           const RunningNormalizer*, int,
                                                           std::mt19937_64&);
extern template RolloutBuffer<double> collectRollout<double>(Environment&,
                                                             const GaussianPolicy<double>&,
                                                             const ValueNetwork<double>&,
                                                             const RunningNormalizer*, int,
                                                             std::mt19937_64&);

}  // namespace exoguard::learning
