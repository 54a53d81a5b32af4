// State-value network V_ψ(o) for PPO's critic.
#pragma once

#include "rl/mlp.h"

#include <vector>

namespace exoguard::learning {

/// State-value function V_ψ(o): an MLP with one linear output.
template <class Scalar>
class ValueNetwork {
 public:
  using Matrix = typename Mlp<Scalar>::Matrix;
  using Vector = typename Mlp<Scalar>::Vector;

  ValueNetwork() = default;
  ValueNetwork(int observationSize, const std::vector<int>& hiddenSizes);
  /// Draws ψ (output gain 1).
  void initialize(std::mt19937_64& rng) { m_net.initialize(rng, Scalar(1)); }

  int getObservationSize() const { return m_net.getInputSize(); }
  const Mlp<Scalar>& getNetwork() const { return m_net; }
  Eigen::Index getParameterCount() const { return m_net.getParameterCount(); }
  const Vector& getParameters() const { return m_net.getParameters(); }
  void setParameters(const Eigen::Ref<const Vector>& psi) { m_net.setParameters(psi); }

  /// V(o) for one observation (n_0).
  Scalar calcValue(const Vector& observation) const { return m_net.calcForward(observation)(0); }
  /// V for a batch (n_0 × N) → (N).
  Vector calcValues(const Matrix& observations, typename Mlp<Scalar>::Cache* cache) const {
    return m_net.calcForward(observations, cache).row(0).transpose();
  }
  /// Adds ∂L/∂ψ given ∂L/∂V_i (N) to `gradient`.
  void addValueGradient(const typename Mlp<Scalar>::Cache& cache, const Vector& dLoss_dValue,
                        Eigen::Ref<Vector> gradient) const {
    m_net.calcBackward(cache, dLoss_dValue.transpose(), gradient);
  }

 private:
  Mlp<Scalar> m_net;
};

extern template class ValueNetwork<float>;
extern template class ValueNetwork<double>;

}  // namespace exoguard::learning
