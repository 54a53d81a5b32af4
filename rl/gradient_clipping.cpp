#include "rl/gradient_clipping.h"

#include <stdexcept>
#include <string>

namespace exoguard::learning {

template <class Scalar>
Scalar clipGradientNorm(Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> gradient,
                        Scalar maxNorm) {
  if (!(maxNorm > 0))
    throw std::invalid_argument("clipGradientNorm: maxNorm " + std::to_string(maxNorm) +
                                ", expected > 0");
  const Scalar norm = gradient.norm();
  if (norm > maxNorm) gradient *= maxNorm / norm;
  return norm;
}

template float clipGradientNorm<float>(Eigen::Ref<Eigen::VectorXf>, float);
template double clipGradientNorm<double>(Eigen::Ref<Eigen::VectorXd>, double);

}  // namespace exoguard::learning
