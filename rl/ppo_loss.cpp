#include "rl/ppo_loss.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace exoguard::learning {

template <class Scalar>
Scalar calcClippedSurrogateLoss(const GaussianPolicy<Scalar>& policy,
                                const PpoMinibatch<Scalar>& batch, Scalar clipRatio,
                                typename Mlp<Scalar>::Vector* gradient,
                                SurrogateDiagnostics* diagnostics) {
  using Vector = typename Mlp<Scalar>::Vector;
  const Eigen::Index B = batch.observations.cols();
  if (B == 0 || batch.actions.cols() != B || batch.logProbOld.size() != B ||
      batch.advantages.size() != B)
    throw std::invalid_argument("calcClippedSurrogateLoss: empty or inconsistent minibatch");
  typename Mlp<Scalar>::Cache cache;
  const auto means = policy.calcMean(batch.observations, gradient ? &cache : nullptr);
  const Vector logProb = policy.calcLogProbs(means, batch.actions);
  const Vector ratio = (logProb - batch.logProbOld).array().exp().matrix();
  Vector weight(B);  // ∂L/∂log π_i
  double loss = 0, kl = 0;
  Eigen::Index clipped = 0;
  for (Eigen::Index i = 0; i < B; ++i) {
    const Scalar r = ratio(i), A = batch.advantages(i);
    const Scalar unclipped = r * A;
    const Scalar clippedTerm = std::clamp(r, Scalar(1) - clipRatio, Scalar(1) + clipRatio) * A;
    const bool useUnclipped = unclipped <= clippedTerm;
    loss -= double(useUnclipped ? unclipped : clippedTerm);
    weight(i) = useUnclipped ? -unclipped / Scalar(B) : Scalar(0);
    kl += double(r) - 1.0 - double(logProb(i) - batch.logProbOld(i));
    if (std::abs(r - Scalar(1)) > clipRatio) ++clipped;
  }
  if (gradient) policy.addLogProbGradient(cache, means, batch.actions, weight, *gradient);
  if (diagnostics) {
    diagnostics->approxKl = kl / double(B);
    diagnostics->clipFraction = double(clipped) / double(B);
  }
  return Scalar(loss / double(B));
}

template <class Scalar>
Scalar calcValueLoss(const ValueNetwork<Scalar>& value, const PpoMinibatch<Scalar>& batch,
                     typename Mlp<Scalar>::Vector* gradient) {
  using Vector = typename Mlp<Scalar>::Vector;
  const Eigen::Index B = batch.observations.cols();
  const bool privileged = batch.criticObservations.size() > 0;
  if (B == 0 || batch.returns.size() != B || (privileged && batch.criticObservations.cols() != B))
    throw std::invalid_argument("calcValueLoss: empty or inconsistent minibatch");
  typename Mlp<Scalar>::Cache cache;
  const Vector v = value.calcValues(privileged ? batch.criticObservations : batch.observations,
                                    gradient ? &cache : nullptr);
  const Vector error = v - batch.returns;
  if (gradient) value.addValueGradient(cache, error / Scalar(B), *gradient);
  return Scalar(0.5) * error.squaredNorm() / Scalar(B);
}

template <class Scalar>
Scalar calcEntropy(const GaussianPolicy<Scalar>& policy, typename Mlp<Scalar>::Vector* gradient) {
  if (gradient) gradient->tail(policy.getActionSize()).array() += Scalar(1);
  return policy.calcEntropy();
}

template <class Scalar>
Scalar calcMirrorLoss(const GaussianPolicy<Scalar>& policy, const PpoMinibatch<Scalar>& batch,
                      typename Mlp<Scalar>::Vector* gradient) {
  using Matrix = typename Mlp<Scalar>::Matrix;
  const Eigen::Index B = batch.observations.cols(), k = policy.getActionSize();
  if (B == 0 || batch.mirroredObservations.cols() != B ||
      batch.mirroredObservations.rows() != batch.observations.rows() || batch.actionMirror.rows() != k ||
      batch.actionMirror.cols() != k)
    throw std::invalid_argument("calcMirrorLoss: expected mirroredObservations of the observations' shape and a k x k "
                                "actionMirror");
  typename Mlp<Scalar>::Cache cache, cacheMirrored;
  const Matrix mean = policy.calcMean(batch.observations, gradient ? &cache : nullptr);
  const Matrix meanMirrored = policy.calcMean(batch.mirroredObservations, gradient ? &cacheMirrored : nullptr);
  const Matrix d = mean - batch.actionMirror * meanMirrored;
  if (gradient) {
    const Eigen::Index nTheta = policy.getMeanNetwork().getParameterCount();
    const Matrix g = (Scalar(2) / Scalar(B)) * d;
    policy.getMeanNetwork().calcBackward(cache, g, gradient->head(nTheta));
    policy.getMeanNetwork().calcBackward(cacheMirrored, -(batch.actionMirror.transpose() * g), gradient->head(nTheta));
  }
  return Scalar(d.squaredNorm() / double(B));
}

template <class Scalar>
PpoLossValue calcPpoLoss(const GaussianPolicy<Scalar>& policy, const ValueNetwork<Scalar>& value,
                         const PpoMinibatch<Scalar>& batch, const PpoLossWeights& weights,
                         typename Mlp<Scalar>::Vector* policyGradient,
                         typename Mlp<Scalar>::Vector* valueGradient) {
  using Vector = typename Mlp<Scalar>::Vector;
  PpoLossValue out;
  out.policy = calcClippedSurrogateLoss(policy, batch, Scalar(weights.clipRatio), policyGradient,
                                        &out.diagnostics);
  Vector valueGrad;
  if (valueGradient) valueGrad = Vector::Zero(value.getParameterCount());
  out.value = calcValueLoss(value, batch, valueGradient ? &valueGrad : nullptr);
  if (valueGradient) *valueGradient += Scalar(weights.valueLossCoef) * valueGrad;
  Vector entropyGrad;
  if (policyGradient) entropyGrad = Vector::Zero(policy.getParameterCount());
  out.entropy = calcEntropy(policy, policyGradient ? &entropyGrad : nullptr);
  if (policyGradient && weights.entropyCoef != 0)
    policyGradient->tail(policy.getActionSize()) -=
        Scalar(weights.entropyCoef) * entropyGrad.tail(policy.getActionSize());
  if (weights.mirrorLossWeight > 0) {
    Vector mirrorGrad;
    if (policyGradient) mirrorGrad = Vector::Zero(policy.getParameterCount());
    out.mirror = calcMirrorLoss(policy, batch, policyGradient ? &mirrorGrad : nullptr);
    if (policyGradient) *policyGradient += Scalar(weights.mirrorLossWeight) * mirrorGrad;
  }
  out.total = out.policy + weights.valueLossCoef * out.value - weights.entropyCoef * out.entropy +
              weights.mirrorLossWeight * out.mirror;
  return out;
}

#define EXOGUARD_INSTANTIATE(S)                                                               \
  template S calcClippedSurrogateLoss<S>(const GaussianPolicy<S>&, const PpoMinibatch<S>&, S, \
                                         Mlp<S>::Vector*, SurrogateDiagnostics*);             \
  template S calcValueLoss<S>(const ValueNetwork<S>&, const PpoMinibatch<S>&, Mlp<S>::Vector*); \
  template S calcEntropy<S>(const GaussianPolicy<S>&, Mlp<S>::Vector*);                       \
  template S calcMirrorLoss<S>(const GaussianPolicy<S>&, const PpoMinibatch<S>&, Mlp<S>::Vector*); \
  template PpoLossValue calcPpoLoss<S>(const GaussianPolicy<S>&, const ValueNetwork<S>&,      \
                                       const PpoMinibatch<S>&, const PpoLossWeights&,         \
                                       Mlp<S>::Vector*, Mlp<S>::Vector*);
EXOGUARD_INSTANTIATE(float)
EXOGUARD_INSTANTIATE(double)
#undef EXOGUARD_INSTANTIATE

}  // namespace exoguard::learning
