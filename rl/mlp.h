// Multilayer perceptron with tanh hidden layers and a linear output, on Eigen.
#pragma once

#include <Eigen/Core>

#include <random>
#include <vector>

namespace exoguard::learning {

/// A fully connected network y = W_L h_{L-1} + b_L, h_l = tanh(W_l h_{l-1} + b_l), h_0 = x.
///
/// All parameters live in one flat vector θ (getParameters()), layer by layer: W_l (n_l × n_{l-1},
/// column-major) then b_l (n_l). Optimisers, gradient clipping, MPI broadcast and checkpoints all
/// work on that vector. Batches are matrices with one sample per column (n_0 × N in, n_L × N out).
/// Scalar is float or double (explicitly instantiated for both). tanh is Eigen's vectorised one
/// for float and 1 − 2/(exp(2z)+1) for double (vectorised; within 4e-16 of std::tanh).
template <class Scalar>
class Mlp {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  /// Activations kept by calcForward() for calcBackward(): h_0 … h_{L-1} (n_l × N each).
  struct Cache {
    std::vector<Matrix> hidden;
  };

  Mlp() = default;
  /// @param layerSizes {n_0 (inputs), n_1 … n_{L-1} (hidden widths), n_L (outputs)}; ≥ 2 entries,
  ///        each ≥ 1. Parameters are zero until initialize() or setParameters().
  /// @throws std::invalid_argument on a bad size list.
  explicit Mlp(std::vector<int> layerSizes);

  /// W_l ~ N(0, 1/n_{l-1}) (LeCun-normal, suited to tanh), output layer scaled by `outputGain`
  /// (0.01 for a policy mean so that initial actions are near 0 [Andrychowicz 2021], 1 for a
  /// value function); biases 0.
  void initialize(std::mt19937_64& rng, Scalar outputGain);

  int getInputSize() const { return m_sizes.front(); }
  int getOutputSize() const { return m_sizes.back(); }
  int getLayerCount() const { return static_cast<int>(m_sizes.size()) - 1; }
  const std::vector<int>& getLayerSizes() const { return m_sizes; }
  Eigen::Index getParameterCount() const { return m_theta.size(); }
  const Vector& getParameters() const { return m_theta; }
  Vector& updParameters() { return m_theta; }
  /// @throws std::invalid_argument if the size differs from getParameterCount().
  void setParameters(const Eigen::Ref<const Vector>& theta);

  /// Views of W_l (n_l × n_{l-1}) and b_l (n_l), l = 0 … getLayerCount()-1.
  Eigen::Map<const Matrix> getWeights(int layer) const;
  Eigen::Map<const Vector> getBias(int layer) const;

  /// Y = f(X) for a batch X (n_0 × N); fills `cache` when it is not null.
  Matrix calcForward(const Matrix& input, Cache* cache = nullptr) const;
  /// y = f(x) for one sample x (n_0).
  Vector calcForward(const Vector& input) const;

  /// Reverse-mode pass. Given G = ∂L/∂Y (n_L × N) for the batch of the last calcForward(cache),
  /// adds ∂L/∂θ to `gradient` (getParameterCount()) and, if `dLoss_dInput` is not null, stores
  /// ∂L/∂X (n_0 × N) there.
  void calcBackward(const Cache& cache, const Matrix& dLoss_dOutput, Eigen::Ref<Vector> gradient,
                    Matrix* dLoss_dInput = nullptr) const;

 private:
  std::vector<int> m_sizes;
  std::vector<Eigen::Index> m_offsets;  // start of W_l in θ, one per layer
  Vector m_theta;
};

extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace exoguard::learning
