#include "rl/gaussian_policy.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace exoguard::learning {
namespace {
std::vector<int> concatSizes(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> sizes{in};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(out);
  return sizes;
}
constexpr double kLog2Pi = 1.8378770664093454836;  // log(2π)
}  // namespace

template <class Scalar>
GaussianPolicy<Scalar>::GaussianPolicy(int observationSize, const std::vector<int>& hiddenSizes,
                                       int actionSize, Scalar initialLogStd)
    : m_mean(concatSizes(observationSize, hiddenSizes, actionSize)),
      m_logStd(Vector::Constant(actionSize, initialLogStd)),
      m_initialLogStd(initialLogStd) {}

template <class Scalar>
void GaussianPolicy<Scalar>::initialize(std::mt19937_64& rng) {
  m_mean.initialize(rng, Scalar(0.01));
  m_logStd.setConstant(m_initialLogStd);
}

template <class Scalar>
typename GaussianPolicy<Scalar>::Vector GaussianPolicy<Scalar>::getParameters() const {
  Vector phi(getParameterCount());
  phi << m_mean.getParameters(), m_logStd;
  return phi;
}

template <class Scalar>
void GaussianPolicy<Scalar>::setParameters(const Eigen::Ref<const Vector>& phi) {
  if (phi.size() != getParameterCount())
    throw std::invalid_argument("GaussianPolicy::setParameters: got " +
                                std::to_string(phi.size()) + " parameters, expected " +
                                std::to_string(getParameterCount()));
  m_mean.setParameters(phi.head(m_mean.getParameterCount()));
  m_logStd = phi.tail(m_logStd.size());
}

template <class Scalar>
typename GaussianPolicy<Scalar>::Vector GaussianPolicy<Scalar>::sampleAction(
    const Vector& mean, std::mt19937_64& rng) const {
  std::normal_distribution<double> normal(0.0, 1.0);
  Vector a(mean.size());
  for (Eigen::Index j = 0; j < mean.size(); ++j)
    a(j) = mean(j) + std::exp(m_logStd(j)) * Scalar(normal(rng));
  return a;
}

template <class Scalar>
Scalar GaussianPolicy<Scalar>::calcLogProb(const Vector& mean, const Vector& action) const {
  const auto z = ((action - mean).array() * (-m_logStd.array()).exp());
  return Scalar(-0.5) * z.square().sum() - m_logStd.sum() -
         Scalar(0.5 * kLog2Pi) * Scalar(mean.size());
}

template <class Scalar>
typename GaussianPolicy<Scalar>::Vector GaussianPolicy<Scalar>::calcLogProbs(
    const Matrix& means, const Matrix& actions) const {
  const Vector invStd = (-m_logStd.array()).exp();
  const Matrix z = (actions - means).array().colwise() * invStd.array();
  const Scalar constant = -m_logStd.sum() - Scalar(0.5 * kLog2Pi) * Scalar(means.rows());
  return (Scalar(-0.5) * z.array().square().colwise().sum()).transpose() + constant;
}

template <class Scalar>
Scalar GaussianPolicy<Scalar>::calcEntropy() const {
  return m_logStd.sum() + Scalar(0.5 * (kLog2Pi + 1.0)) * Scalar(m_logStd.size());
}

template <class Scalar>
void GaussianPolicy<Scalar>::addLogProbGradient(const typename Mlp<Scalar>::Cache& cache,
                                                const Matrix& means, const Matrix& actions,
                                                const Vector& dLoss_dLogProb,
                                                Eigen::Ref<Vector> gradient) const {
  const Vector invVar = (Scalar(-2) * m_logStd.array()).exp();
  const Matrix diff = actions - means;
  // ∂L/∂μ = w ⊙ (a − μ)/σ²
  const Matrix dMean = (diff.array().colwise() * invVar.array()).rowwise() *
                       dLoss_dLogProb.transpose().array();
  m_mean.calcBackward(cache, dMean, gradient.head(m_mean.getParameterCount()));
  // ∂L/∂s_j = Σ_i w_i ((a−μ)²/σ² − 1)
  const Matrix zsq = diff.array().square().colwise() * invVar.array();
  gradient.tail(m_logStd.size()) +=
      (zsq.array() - Scalar(1)).matrix() * dLoss_dLogProb;
}

template class GaussianPolicy<float>;
template class GaussianPolicy<double>;

}  // namespace exoguard::learning
