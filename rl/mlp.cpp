#include "rl/mlp.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace exoguard::learning {
namespace {
// Eigen 3.4 vectorises tanh for float only; for double, std::tanh per entry cost as much as the
// layer's matrix product here. 1 − 2/(exp(2z) + 1) vectorises (exp does) and is within 4e-16
// (absolute) of std::tanh; it saturates correctly (exp overflow → 1, underflow → −1).
template <class Derived>
auto tanhOf(const Eigen::ArrayBase<Derived>& z) {
  using Scalar = typename Derived::Scalar;
  if constexpr (std::is_same_v<Scalar, double>)
    return (Scalar(1) - Scalar(2) / ((Scalar(2) * z).exp() + Scalar(1))).eval();
  else
    return z.tanh().eval();
}
}  // namespace

template <class Scalar>
Mlp<Scalar>::Mlp(std::vector<int> layerSizes) : m_sizes(std::move(layerSizes)) {
  if (m_sizes.size() < 2)
    throw std::invalid_argument("Mlp: layerSizes needs at least {inputs, outputs}, got " +
                                std::to_string(m_sizes.size()) + " entries");
  Eigen::Index offset = 0;
  for (std::size_t l = 0; l < m_sizes.size(); ++l) {
    if (m_sizes[l] < 1)
      throw std::invalid_argument("Mlp: layer size " + std::to_string(l) + " is " +
                                  std::to_string(m_sizes[l]) + ", expected >= 1");
    if (l == 0) continue;
    m_offsets.push_back(offset);
    offset += Eigen::Index(m_sizes[l]) * m_sizes[l - 1] + m_sizes[l];
  }
  m_theta = Vector::Zero(offset);
}

template <class Scalar>
void Mlp<Scalar>::initialize(std::mt19937_64& rng, Scalar outputGain) {
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int l = 0; l < getLayerCount(); ++l) {
    const int nIn = m_sizes[l], nOut = m_sizes[l + 1];
    const double gain = (l + 1 == getLayerCount()) ? double(outputGain) : 1.0;
    const double stddev = gain / std::sqrt(double(nIn));
    Scalar* w = m_theta.data() + m_offsets[l];
    for (Eigen::Index i = 0; i < Eigen::Index(nIn) * nOut; ++i) w[i] = Scalar(stddev * normal(rng));
    for (int i = 0; i < nOut; ++i) w[Eigen::Index(nIn) * nOut + i] = Scalar(0);
  }
}

template <class Scalar>
void Mlp<Scalar>::setParameters(const Eigen::Ref<const Vector>& theta) {
  if (theta.size() != m_theta.size())
    throw std::invalid_argument("Mlp::setParameters: got " + std::to_string(theta.size()) +
                                " parameters, expected " + std::to_string(m_theta.size()));
  m_theta = theta;
}

template <class Scalar>
Eigen::Map<const typename Mlp<Scalar>::Matrix> Mlp<Scalar>::getWeights(int layer) const {
  return {m_theta.data() + m_offsets[layer], m_sizes[layer + 1], m_sizes[layer]};
}

template <class Scalar>
Eigen::Map<const typename Mlp<Scalar>::Vector> Mlp<Scalar>::getBias(int layer) const {
  return {m_theta.data() + m_offsets[layer] + Eigen::Index(m_sizes[layer + 1]) * m_sizes[layer],
          m_sizes[layer + 1]};
}

template <class Scalar>
typename Mlp<Scalar>::Matrix Mlp<Scalar>::calcForward(const Matrix& input, Cache* cache) const {
  if (input.rows() != getInputSize())
    throw std::invalid_argument("Mlp::calcForward: input has " + std::to_string(input.rows()) +
                                " rows, expected " + std::to_string(getInputSize()));
  if (cache) cache->hidden.assign(1, input);
  Matrix h = input;
  for (int l = 0; l < getLayerCount(); ++l) {
    Matrix z = getWeights(l) * h;
    z.colwise() += getBias(l);
    if (l + 1 == getLayerCount()) return z;
    h = tanhOf(z.array()).matrix();
    if (cache) cache->hidden.push_back(h);
  }
  return h;  // not reached: getLayerCount() >= 1
}

template <class Scalar>
typename Mlp<Scalar>::Vector Mlp<Scalar>::calcForward(const Vector& input) const {
  if (input.size() != getInputSize())
    throw std::invalid_argument("Mlp::calcForward: input has " + std::to_string(input.size()) +
                                " entries, expected " + std::to_string(getInputSize()));
  Vector h = input;
  for (int l = 0; l < getLayerCount(); ++l) {
    Vector z = getWeights(l) * h + getBias(l);
    if (l + 1 == getLayerCount()) return z;
    h = tanhOf(z.array()).matrix();
  }
  return h;
}

template <class Scalar>
void Mlp<Scalar>::calcBackward(const Cache& cache, const Matrix& dLoss_dOutput,
                               Eigen::Ref<Vector> gradient, Matrix* dLoss_dInput) const {
  if (gradient.size() != getParameterCount() ||
      int(cache.hidden.size()) != getLayerCount() || dLoss_dOutput.rows() != getOutputSize() ||
      dLoss_dOutput.cols() != cache.hidden.front().cols())
    throw std::invalid_argument("Mlp::calcBackward: shapes do not match the cached forward pass");
  Matrix g = dLoss_dOutput;  // ∂L/∂z_l
  for (int l = getLayerCount() - 1; l >= 0; --l) {
    const Matrix& hIn = cache.hidden[l];
    const int nIn = m_sizes[l], nOut = m_sizes[l + 1];
    Eigen::Map<Matrix> gW(gradient.data() + m_offsets[l], nOut, nIn);
    Eigen::Map<Vector> gb(gradient.data() + m_offsets[l] + Eigen::Index(nOut) * nIn, nOut);
    gW.noalias() += g * hIn.transpose();
    gb += g.rowwise().sum();
    if (l == 0 && !dLoss_dInput) break;
    Matrix gIn = getWeights(l).transpose() * g;
    if (l == 0) {
      *dLoss_dInput = std::move(gIn);
      break;
    }
    // tanh' = 1 − h²
    g = (gIn.array() * (Scalar(1) - hIn.array().square())).matrix();
  }
}

template class Mlp<float>;
template class Mlp<double>;

}  // namespace exoguard::learning
