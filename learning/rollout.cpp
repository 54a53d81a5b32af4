#include "learning/rollout.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace exoguard::learning {
namespace {
void checkObservation(const Eigen::VectorXd& o, int expected) {
  if (o.size() != expected)
    throw std::runtime_error("collectRollout: environment returned an observation of size " +
                             std::to_string(o.size()) + ", expected " + std::to_string(expected));
  if (!o.allFinite())
    throw std::runtime_error("collectRollout: environment returned a non-finite observation");
}
}  // namespace

template <class Scalar>
RolloutWorker<Scalar>::RolloutWorker(Environment& env, double noiseCorrelation)
    : m_env(env), m_rho(noiseCorrelation) {
  if (!(noiseCorrelation >= 0.0 && noiseCorrelation < 1.0))
    throw std::invalid_argument("RolloutWorker: noise correlation = " + std::to_string(noiseCorrelation) +
                                ", expected [0, 1)");
}

template <class Scalar>
RolloutBuffer<Scalar> RolloutWorker<Scalar>::collect(const GaussianPolicy<Scalar>& policy,
                                                     const ValueNetwork<Scalar>& value,
                                                     const RunningNormalizer* normalizer,
                                                     int steps, std::mt19937_64& rng,
                                                     EpisodeStart start) {
  using Vector = typename Mlp<Scalar>::Vector;
  Environment& env = m_env;
  const int n = env.getObservationSize(), k = env.getActionSize();
  if (n != policy.getObservationSize() || k != policy.getActionSize() ||
      n != value.getObservationSize())
    throw std::runtime_error("collectRollout: environment sizes (" + std::to_string(n) + ", " +
                             std::to_string(k) + ") differ from the policy's (" +
                             std::to_string(policy.getObservationSize()) + ", " +
                             std::to_string(policy.getActionSize()) + ")");
  if (steps < 1)
    throw std::runtime_error("collectRollout: steps = " + std::to_string(steps) +
                             ", expected >= 1");
  RolloutBuffer<Scalar> b;
  b.rawObservations.resize(n, steps);
  b.observations.resize(n, steps);
  b.actions.resize(k, steps);
  b.logProbs.resize(steps);
  b.values.resize(steps);
  b.rewards.resize(steps);
  b.ends.resize(steps);
  b.bootstrapValues.assign(steps, 0.0);
  auto normalized = [&](const Eigen::VectorXd& o) -> Vector {
    return (normalizer ? normalizer->normalize(o) : o).template cast<Scalar>();
  };

  // ε_t of the AR(1) noise (ρ > 0): fresh N(0, I) at an episode's first step, then ρ ε + √(1 − ρ²) ξ.
  std::normal_distribution<double> normal(0.0, 1.0);
  const double innovation = std::sqrt(1.0 - m_rho * m_rho);
  auto sample = [&](const Vector& mean) -> Vector {
    if (m_rho == 0.0) return policy.sampleAction(mean, rng);
    if (m_noise.size() != k) {
      m_noise.resize(k);
      for (int j = 0; j < k; ++j) m_noise(j) = normal(rng);
    } else {
      for (int j = 0; j < k; ++j) m_noise(j) = m_rho * m_noise(j) + innovation * normal(rng);
    }
    return mean + (policy.getLogStd().array().exp() * m_noise.cast<Scalar>().array()).matrix();
  };

  Eigen::VectorXd obs;
  if (start == EpisodeStart::kReset || !m_open) {
    obs = env.reset(rng());
    checkObservation(obs, n);
    m_episodeReturn = m_episodeLength = 0;
    m_noise.resize(0);
  } else {
    obs = std::move(m_observation);
  }
  m_open = false;
  for (int t = 0; t < steps; ++t) {
    const Vector obsN = normalized(obs);
    const Vector mean = policy.calcMean(obsN);
    const Vector action = sample(mean);
    b.rawObservations.col(t) = obs;
    b.observations.col(t) = obsN;
    b.actions.col(t) = action;
    b.logProbs[t] = double(policy.calcLogProb(mean, action));
    b.values[t] = double(value.calcValue(obsN));

    StepResult result = env.step(action.template cast<double>());
    checkObservation(result.observation, n);
    if (!std::isfinite(result.reward))
      throw std::runtime_error("collectRollout: environment returned a non-finite reward");
    b.rewards[t] = result.reward;
    m_episodeReturn += result.reward;
    m_episodeLength += 1;
    StepEnd end = result.end;
    if (end != StepEnd::kContinue) {
      b.episodeReturns.push_back(m_episodeReturn);
      b.episodeLengths.push_back(m_episodeLength);
    } else if (t + 1 == steps) {
      end = StepEnd::kTruncated;  // cut by the buffer, not by the env
      m_open = true;
    }
    b.ends[t] = end;
    if (end == StepEnd::kTruncated)
      b.bootstrapValues[t] = double(value.calcValue(normalized(result.observation)));
    if (result.end != StepEnd::kContinue && t + 1 < steps) {
      obs = env.reset(rng());
      checkObservation(obs, n);
      m_episodeReturn = m_episodeLength = 0;
      m_noise.resize(0);
    } else {
      obs = std::move(result.observation);
    }
  }
  if (m_open) m_observation = std::move(obs);
  return b;
}

template class RolloutWorker<float>;
template class RolloutWorker<double>;

template <class Scalar>
RolloutBuffer<Scalar> collectRollout(Environment& env, const GaussianPolicy<Scalar>& policy,
                                     const ValueNetwork<Scalar>& value,
                                     const RunningNormalizer* normalizer, int steps,
                                     std::mt19937_64& rng) {
  return RolloutWorker<Scalar>(env).collect(policy, value, normalizer, steps, rng,
                                            EpisodeStart::kReset);
}

template RolloutBuffer<float> collectRollout<float>(Environment&, const GaussianPolicy<float>&,
                                                    const ValueNetwork<float>&,
                                                    const RunningNormalizer*, int,
                                                    std::mt19937_64&);
template RolloutBuffer<double> collectRollout<double>(Environment&, const GaussianPolicy<double>&,
                                                      const ValueNetwork<double>&,
                                                      const RunningNormalizer*, int,
                                                      std::mt19937_64&);

}  // namespace exoguard::learning
