// Clipping of a gradient by its global Euclidean norm [Pascanu et al. 2013].
#pragma once

#include <Eigen/Core>

namespace exoguard::learning {

/// If ‖g‖₂ > maxNorm, scales g by maxNorm/‖g‖₂ (direction kept). Returns ‖g‖₂ before clipping.
/// @param maxNorm > 0; @throws std::invalid_argument otherwise.
template <class Scalar>
Scalar clipGradientNorm(Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> gradient,
                        Scalar maxNorm);

extern template float clipGradientNorm<float>(Eigen::Ref<Eigen::VectorXf>, float);
extern template double clipGradientNorm<double>(Eigen::Ref<Eigen::VectorXd>, double);

}  // namespace exoguard::learning
