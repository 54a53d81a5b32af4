// Adam optimiser [Kingma & Ba 2015] on a flat parameter vector.
#pragma once

#include <Eigen/Core>

#include <cstdint>

namespace exoguard::learning {

/// Hyper-parameters of Adam (unitless).
struct AdamSettings {
  double beta1 = 0.9;     ///< first-moment decay β1 ∈ [0, 1)
  double beta2 = 0.999;   ///< second-moment decay β2 ∈ [0, 1)
  double epsilon = 1e-8;  ///< ε > 0 added to √v̂ (PyTorch placement)
};

/// One Adam step, [Kingma & Ba 2015, Algorithm 1]:
///   t ← t+1, m ← β1 m + (1−β1) g, v ← β2 v + (1−β2) g²,
///   m̂ = m/(1−β1^t), v̂ = v/(1−β2^t), θ ← θ − α m̂/(√v̂ + ε).
/// The moments are kept in Scalar; the bias corrections are computed in double.
template <class Scalar>
class Adam {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  Adam() = default;
  /// @param parameterCount size of θ; @throws std::invalid_argument on bad settings.
  Adam(Eigen::Index parameterCount, AdamSettings settings);

  /// θ ← θ − α·(Adam direction of `gradient`); both of size getParameterCount().
  /// @param learningRate α > 0 (units of θ per unit of normalised gradient).
  void step(Eigen::Ref<Vector> parameters, const Eigen::Ref<const Vector>& gradient,
            double learningRate);

  Eigen::Index getParameterCount() const { return m_m.size(); }
  const AdamSettings& getSettings() const { return m_settings; }
  const Vector& getFirstMoment() const { return m_m; }
  const Vector& getSecondMoment() const { return m_v; }
  std::int64_t getStepCount() const { return m_t; }
  /// Restores m, v and t (checkpoints). @throws std::invalid_argument on a size mismatch.
  void setState(const Vector& m, const Vector& v, std::int64_t stepCount);

 private:
  AdamSettings m_settings;
  Vector m_m, m_v;
  std::int64_t m_t = 0;
};

extern template class Adam<float>;
extern template class Adam<double>;

}  // namespace exoguard::learning
