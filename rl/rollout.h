// Collection of one worker's experience with a frozen policy and normaliser.
#pragma once

#include "rl/environment.h"
#include "rl/gaussian_policy.h"
#include "rl/running_normalizer.h"
#include "rl/value_network.h"

#include <Eigen/Core>

#include <random>
#include <vector>

namespace exoguard::learning {

/// T consecutive steps of one worker, one column or entry per step t.
template <class Scalar>
struct RolloutBuffer {
  /// o_t as the env returned it (n × T); with a critic of privileged inputs (m of them), [o_t; c_t]
  /// ((n + m) × T): the normaliser's statistics cover both.
  Eigen::MatrixXd rawObservations;
  typename Mlp<Scalar>::Matrix observations;    ///< õ_t, normalised: the policy's input (n × T)
  /// The value network's input [õ_t; c̃_t], normalised ((n + m) × T); empty without privileged inputs.
  typename Mlp<Scalar>::Matrix criticObservations;
  typename Mlp<Scalar>::Matrix actions;         ///< a_t, unclipped samples (k × T)
  std::vector<double> logProbs;                 ///< log π(a_t|õ_t) (T)
  std::vector<double> values;                   ///< V(õ_t), or V([õ_t; c̃_t]) (T)
  std::vector<double> rewards;                  ///< r_t (T)
  std::vector<StepEnd> ends;                    ///< (T); the last is never kContinue
  std::vector<double> bootstrapValues;          ///< V(õ_{t+1}) where ends[t] == kTruncated, else 0
  std::vector<double> episodeReturns;           ///< Σ r of each episode the env ended in this buffer
                                                ///< (including steps of earlier buffers)
  std::vector<double> episodeLengths;           ///< steps of those episodes
};

/// Whether a collection starts new episodes or continues the open ones.
enum class EpisodeStart {
  kReset,     ///< every worker starts from env.reset(rng())
  kContinue,  ///< continue the episode left open by the previous collection (reset if none)
};

/// One worker's env and its open episode across collections. Each collection runs `steps` env
/// steps with a frozen policy, value network and normaliser (PPO is on-policy per iteration):
/// a = μ + σε with ε drawn from `rng`; after every episode end the env is reset with a new
/// rng() seed; the episode still open at the end of the buffer is marked kTruncated for GAE and
/// bootstrapped with V(õ_T), and the next kContinue collection carries on from o_T.
///
/// With a noise correlation ρ > 0 the ε of one episode are a stationary AR(1) process,
/// ε_0 ~ N(0, I), ε_t = ρ ε_{t−1} + √(1 − ρ²) ξ_t with ξ_t ~ N(0, I): each ε_t is still N(0, I), so
/// the stored log π(a_t|õ_t) is that of the policy's Gaussian, but the noise persists for about
/// 1/(1 − ρ) steps. Why: where an action matters only when it is held (a torque over a few hundred
/// ms), independent noise averages out (σ/√n over n steps) and PPO never meets a held one. Treating the
/// correlated samples with the per-step Gaussian likelihood is the approximation of colored-noise PPO
/// (Hollenstein, Martius & Piater, AAAI 2024). ε carries over into a kContinue collection.
///
/// Asymmetric critic: when the value network's input is n + m wide, m = env.getCriticObservationSize()
/// > 0, it is fed [o; c] with c = env.getCriticObservation() of the same state, through one
/// normaliser of n + m components; the policy sees the first n of them. The normaliser is
/// per-component, so the policy's inputs are exactly those of a normaliser of o alone.
template <class Scalar>
class RolloutWorker {
 public:
  /// @param noiseCorrelation ρ in [0, 1); 0 = independent draws (policy.sampleAction, bit for bit).
  /// @throws std::invalid_argument outside [0, 1).
  explicit RolloutWorker(Environment& env, double noiseCorrelation = 0.0);

  /// @param normalizer used to map o → õ (n, or n + m with privileged critic inputs); nullptr means õ = o.
  /// @throws std::runtime_error if the env returns a wrong-sized or non-finite observation, critic
  /// observation or reward, or its sizes differ from the networks' or the normaliser's.
  RolloutBuffer<Scalar> collect(const GaussianPolicy<Scalar>& policy,
                                const ValueNetwork<Scalar>& value,
                                const RunningNormalizer* normalizer, int steps,
                                std::mt19937_64& rng, EpisodeStart start);

  /// True when the last collection ended inside an episode.
  bool hasOpenEpisode() const { return m_open; }

 private:
  Environment& m_env;
  double m_rho = 0;            ///< noise correlation ρ
  Eigen::VectorXd m_noise;     ///< ε of the open episode (ρ > 0); empty = draw a fresh one
  Eigen::VectorXd m_observation;  ///< o_T (or [o_T; c_T]) of the open episode
  bool m_open = false;
  double m_episodeReturn = 0, m_episodeLength = 0;
};

extern template class RolloutWorker<float>;
extern template class RolloutWorker<double>;

/// One collection from fresh episodes: RolloutWorker(env).collect(…, EpisodeStart::kReset).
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
