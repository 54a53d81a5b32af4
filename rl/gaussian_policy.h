// Diagonal Gaussian policy π(a|o) = N(μ_θ(o), diag σ²) with a state-independent log-std.
#pragma once

#include "rl/mlp.h"

#include <Eigen/Core>

#include <random>
#include <vector>

namespace exoguard::learning {

/// Stochastic policy for continuous actions [Schulman 2017, PPO, Sec. 6.1]:
///   μ = MLP_θ(o) (tanh hidden layers, linear output), log σ = s (a free vector, one per action),
///   log π(a|o) = −½ Σ_j ((a_j − μ_j)/σ_j)² − Σ_j log σ_j − (k/2) log 2π,
///   H[π] = Σ_j (log σ_j + ½ log(2πe)).
/// Parameters φ = [θ (MLP), s (k)] in that order (getParameters()). Observations are the
/// normalised ones (RunningNormalizer). Actions are not squashed: the environment clips.
template <class Scalar>
class GaussianPolicy {
 public:
  using Matrix = typename Mlp<Scalar>::Matrix;
  using Vector = typename Mlp<Scalar>::Vector;

  GaussianPolicy() = default;
  /// @param observationSize n_0; @param hiddenSizes tanh widths (e.g. {128, 128});
  /// @param actionSize k; @param initialLogStd s at initialisation (log of σ in action units).
  GaussianPolicy(int observationSize, const std::vector<int>& hiddenSizes, int actionSize,
                 Scalar initialLogStd);

  /// Draws θ (output gain 0.01) and sets s = initialLogStd.
  void initialize(std::mt19937_64& rng);

  int getObservationSize() const { return m_mean.getInputSize(); }
  int getActionSize() const { return m_mean.getOutputSize(); }
  const Mlp<Scalar>& getMeanNetwork() const { return m_mean; }
  const Vector& getLogStd() const { return m_logStd; }
  Eigen::Index getParameterCount() const { return m_mean.getParameterCount() + m_logStd.size(); }
  /// φ = [θ, s] (getParameterCount()).
  Vector getParameters() const;
  /// @throws std::invalid_argument on a size mismatch.
  void setParameters(const Eigen::Ref<const Vector>& phi);

  /// μ(o) for one observation (n_0) → (k).
  Vector calcMean(const Vector& observation) const { return m_mean.calcForward(observation); }
  /// μ for a batch (n_0 × N) → (k × N); `cache` for addLogProbGradient().
  Matrix calcMean(const Matrix& observations, typename Mlp<Scalar>::Cache* cache) const {
    return m_mean.calcForward(observations, cache);
  }
  /// a = μ + σ ⊙ ε, ε ~ N(0, I), drawn from `rng` (k draws, in index order).
  Vector sampleAction(const Vector& mean, std::mt19937_64& rng) const;
  /// log π(a|o) given μ(o); (k) and (k) → scalar.
  Scalar calcLogProb(const Vector& mean, const Vector& action) const;
  /// Batch version: (k × N), (k × N) → (N).
  Vector calcLogProbs(const Matrix& means, const Matrix& actions) const;
  /// H[π] (nats); independent of o.
  Scalar calcEntropy() const;

  /// Backpropagates per-sample weights w_i = ∂L/∂ log π(a_i|o_i) (N) into ∂L/∂φ (added to
  /// `gradient`, getParameterCount()), using ∂log π/∂μ = (a−μ)/σ², ∂log π/∂s = ((a−μ)/σ)² − 1.
  void addLogProbGradient(const typename Mlp<Scalar>::Cache& cache, const Matrix& means,
                          const Matrix& actions, const Vector& dLoss_dLogProb,
                          Eigen::Ref<Vector> gradient) const;

 private:
  Mlp<Scalar> m_mean;
  Vector m_logStd;
  Scalar m_initialLogStd = 0;
};

extern template class GaussianPolicy<float>;
extern template class GaussianPolicy<double>;

}  // namespace exoguard::learning
