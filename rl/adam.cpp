#include "rl/adam.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace exoguard::learning {

template <class Scalar>
Adam<Scalar>::Adam(Eigen::Index parameterCount, AdamSettings settings)
    : m_settings(settings), m_m(Vector::Zero(parameterCount)), m_v(Vector::Zero(parameterCount)) {
  if (!(settings.beta1 >= 0 && settings.beta1 < 1) || !(settings.beta2 >= 0 && settings.beta2 < 1) ||
      !(settings.epsilon > 0))
    throw std::invalid_argument("Adam: beta1 " + std::to_string(settings.beta1) + ", beta2 " +
                                std::to_string(settings.beta2) + ", epsilon " +
                                std::to_string(settings.epsilon) +
                                ": expected beta1, beta2 in [0, 1) and epsilon > 0");
}

template <class Scalar>
void Adam<Scalar>::step(Eigen::Ref<Vector> parameters, const Eigen::Ref<const Vector>& gradient,
                        double learningRate) {
  if (parameters.size() != m_m.size() || gradient.size() != m_m.size())
    throw std::invalid_argument("Adam::step: parameters " + std::to_string(parameters.size()) +
                                ", gradient " + std::to_string(gradient.size()) + ", expected " +
                                std::to_string(m_m.size()));
  ++m_t;
  const Scalar b1 = Scalar(m_settings.beta1), b2 = Scalar(m_settings.beta2);
  m_m = b1 * m_m + (Scalar(1) - b1) * gradient;
  m_v = b2 * m_v + (Scalar(1) - b2) * gradient.cwiseAbs2();
  const double c1 = 1.0 - std::pow(m_settings.beta1, double(m_t));
  const double c2 = 1.0 - std::pow(m_settings.beta2, double(m_t));
  const Scalar stepScale = Scalar(learningRate / c1);
  const Scalar invSqrtC2 = Scalar(1.0 / std::sqrt(c2));
  const Scalar eps = Scalar(m_settings.epsilon);
  parameters.array() -= stepScale * m_m.array() / (m_v.array().sqrt() * invSqrtC2 + eps);
}

template <class Scalar>
void Adam<Scalar>::setState(const Vector& m, const Vector& v, std::int64_t stepCount) {
  if (m.size() != m_m.size() || v.size() != m_v.size() || stepCount < 0)
    throw std::invalid_argument("Adam::setState: sizes " + std::to_string(m.size()) + "/" +
                                std::to_string(v.size()) + " (expected " +
                                std::to_string(m_m.size()) + "), step count " +
                                std::to_string(stepCount));
  m_m = m;
  m_v = v;
  m_t = stepCount;
}

template class Adam<float>;
template class Adam<double>;

}  // namespace exoguard::learning
