#include "rl/rollout.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace exoguard::learning {
namespace {
void checkObservation(const Eigen::VectorXd& o, int expected, const char* what = "observation") {
  if (o.size() != expected)
    throw std::runtime_error(std::string("collectRollout: environment returned a") +
                             (what[0] == 'o' ? "n " : " ") + what + " of size " +
                             std::to_string(o.size()) + ", expected " + std::to_string(expected));
  if (!o.allFinite())
    throw std::runtime_error(std::string("collectRollout: environment returned a non-finite ") + what);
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
  if (n != policy.getObservationSize() || k != policy.getActionSize())
    throw std::runtime_error("collectRollout: environment sizes (" + std::to_string(n) + ", " +
                             std::to_string(k) + ") differ from the policy's (" +
                             std::to_string(policy.getObservationSize()) + ", " +
                             std::to_string(policy.getActionSize()) + ")");
  // The value network's width says whether it sees the env's privileged inputs.
  const int m = value.getObservationSize() == n ? 0 : env.getCriticObservationSize();
  if (value.getObservationSize() != n + m)
    throw std::runtime_error("collectRollout: the value network takes " +
                             std::to_string(value.getObservationSize()) +
                             " inputs, expected the observation's " + std::to_string(n) +
                             " or, with the environment's " + std::to_string(env.getCriticObservationSize()) +
                             " critic inputs, " + std::to_string(n + env.getCriticObservationSize()));
  if (normalizer && normalizer->getSize() != n + m)
    throw std::runtime_error("collectRollout: the normaliser has " + std::to_string(normalizer->getSize()) +
                             " components, expected " + std::to_string(n + m));
  if (steps < 1)
    throw std::runtime_error("collectRollout: steps = " + std::to_string(steps) +
                             ", expected >= 1");
  RolloutBuffer<Scalar> b;
  b.rawObservations.resize(n + m, steps);
  b.observations.resize(n, steps);
  if (m > 0) b.criticObservations.resize(n + m, steps);
  b.actions.resize(k, steps);
  b.logProbs.resize(steps);
  b.values.resize(steps);
  b.rewards.resize(steps);
  b.ends.resize(steps);
  b.bootstrapValues.assign(steps, 0.0);
  auto normalized = [&](const Eigen::VectorXd& o) -> Vector {
    return (normalizer ? normalizer->normalize(o) : o).template cast<Scalar>();
  };
  // [o; c]: c from the env for the state it just returned o of (nothing without a privileged critic).
  auto withCritic = [&](const Eigen::VectorXd& o) -> Eigen::VectorXd {
    if (m == 0) return o;
    const Eigen::VectorXd c = env.getCriticObservation();
    checkObservation(c, m, "critic observation");
    Eigen::VectorXd full(n + m);
    full << o, c;
    return full;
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

  // obs is [o; c] from here on (o alone without privileged inputs).
  Eigen::VectorXd obs;
  if (start == EpisodeStart::kReset || !m_open) {
    obs = env.reset(rng());
    checkObservation(obs, n);
    obs = withCritic(obs);
    m_episodeReturn = m_episodeLength = 0;
    m_noise.resize(0);
  } else {
    obs = std::move(m_observation);
  }
  m_open = false;
  for (int t = 0; t < steps; ++t) {
    const Vector fullN = normalized(obs);
    const Vector obsN = m == 0 ? fullN : Vector(fullN.head(n));
    const Vector mean = policy.calcMean(obsN);
    const Vector action = sample(mean);
    b.rawObservations.col(t) = obs;
    b.observations.col(t) = obsN;
    if (m > 0) b.criticObservations.col(t) = fullN;
    b.actions.col(t) = action;
    b.logProbs[t] = double(policy.calcLogProb(mean, action));
    b.values[t] = double(value.calcValue(fullN));

    StepResult result = env.step(action.template cast<double>());
    checkObservation(result.observation, n);
    result.observation = withCritic(result.observation);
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
      obs = withCritic(obs);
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
