// The PPO objective and its analytic gradients [Schulman et al. 2017].
#pragma once

#include "rl/gaussian_policy.h"
#include "rl/value_network.h"

namespace exoguard::learning {

/// One minibatch of B samples, one per column.
template <class Scalar>
struct PpoMinibatch {
  typename Mlp<Scalar>::Matrix observations;  ///< õ, normalised observations (n × B)
  typename Mlp<Scalar>::Matrix actions;       ///< a, sampled actions (k × B)
  typename Mlp<Scalar>::Vector logProbOld;    ///< log π_old(a|õ) (B)
  typename Mlp<Scalar>::Vector advantages;    ///< Â (B), normalised or not (the caller decides)
  typename Mlp<Scalar>::Vector returns;       ///< R = Â_raw + V_old, value targets (B)
  /// The value network's inputs [õ; c̃] with the privileged critic inputs ((n + m) × B, rollout.h);
  /// empty: the value network sees `observations`, as the policy does.
  typename Mlp<Scalar>::Matrix criticObservations;
  /// For the mirror symmetry loss only (PpoLossWeights::mirrorLossWeight > 0), else empty:
  /// õ' (n × B), the normalised mirror image of each sample's raw observation, and P (k × k),
  /// the action mirror as a matrix (its own inverse).
  typename Mlp<Scalar>::Matrix mirroredObservations;
  typename Mlp<Scalar>::Matrix actionMirror;
};

/// Diagnostics of the policy term, for the logs.
struct SurrogateDiagnostics {
  double approxKl = 0;      ///< mean of (r − 1) − log r, an unbiased KL(π_old‖π) estimate (nats)
  double clipFraction = 0;  ///< fraction of samples with |r − 1| > ε
};

/// Clipped surrogate loss [Schulman 2017, Eq. 7], to be minimised:
///   L_clip = −(1/B) Σ_i min(r_i Â_i, clip(r_i, 1−ε, 1+ε) Â_i),  r_i = exp(log π − log π_old).
/// ∂L_clip/∂log π_i = −r_i Â_i / B where the unclipped term is the minimum, else 0.
/// @param clipRatio ε ∈ (0, 1). @param gradient if not null, ∂L_clip/∂φ is ADDED to it
/// (policy.getParameterCount()). @param diagnostics if not null, filled.
template <class Scalar>
Scalar calcClippedSurrogateLoss(const GaussianPolicy<Scalar>& policy,
                                const PpoMinibatch<Scalar>& batch, Scalar clipRatio,
                                typename Mlp<Scalar>::Vector* gradient,
                                SurrogateDiagnostics* diagnostics = nullptr);

/// Value loss L_V = (1/B) Σ_i ½ (V_ψ(õ_i) − R_i)², ∂L_V/∂V_i = (V_i − R_i)/B; V of
/// batch.criticObservations instead of õ when there are any.
/// @param gradient if not null, ∂L_V/∂ψ is ADDED to it (value.getParameterCount()).
template <class Scalar>
Scalar calcValueLoss(const ValueNetwork<Scalar>& value, const PpoMinibatch<Scalar>& batch,
                     typename Mlp<Scalar>::Vector* gradient);

/// Entropy H[π] (nats, independent of the observation for a state-independent σ);
/// ∂H/∂s_j = 1, ∂H/∂θ = 0. @param gradient if not null, ∂H/∂φ is ADDED to it.
template <class Scalar>
Scalar calcEntropy(const GaussianPolicy<Scalar>& policy, typename Mlp<Scalar>::Vector* gradient);

/// Mirror symmetry loss [Yu, Turk & Liu 2018, "Learning symmetric and low-energy locomotion",
/// ACM TOG 37(4), Eq. 4], to be minimised:
///   L_sym = (1/B) Σ_i ‖μ(õ_i) − P μ(õ'_i)‖²
/// (unweighted: calcPpoLoss applies w). Unlike mirror augmentation it adds no off-policy samples:
/// it pulls the policy's mean toward its own mirror image on the states the policy visits.
/// Gradient through both evaluations of μ: ∂L/∂μ(õ_i) = 2 d_i / B, ∂L/∂μ(õ'_i) = −2 Pᵀ d_i / B,
/// d_i = μ(õ_i) − P μ(õ'_i). @param gradient if not null, ∂L_sym/∂φ is ADDED to it.
/// @throws std::invalid_argument if batch.mirroredObservations or batch.actionMirror has the wrong shape.
template <class Scalar>
Scalar calcMirrorLoss(const GaussianPolicy<Scalar>& policy, const PpoMinibatch<Scalar>& batch,
                      typename Mlp<Scalar>::Vector* gradient);

/// Weights of the total loss L = L_clip + c_V L_V − c_H H + w L_sym [Schulman 2017, Eq. 9; Yu 2018].
struct PpoLossWeights {
  double clipRatio = 0.2;         ///< ε
  double valueLossCoef = 0.5;     ///< c_V
  double entropyCoef = 0.0;       ///< c_H
  double mirrorLossWeight = 0.0;  ///< w; 0 = no symmetry loss (and no mirrored observations needed)
};

/// Values of the terms of one evaluation of the total loss.
struct PpoLossValue {
  double total = 0, policy = 0, value = 0, entropy = 0;
  double mirror = 0;  ///< L_sym (unweighted); 0 when mirrorLossWeight is 0
  SurrogateDiagnostics diagnostics;
};

/// L and its gradient: ∂L/∂φ into `policyGradient`, ∂L/∂ψ into `valueGradient` (both ADDED to,
/// either may be null).
template <class Scalar>
PpoLossValue calcPpoLoss(const GaussianPolicy<Scalar>& policy, const ValueNetwork<Scalar>& value,
                         const PpoMinibatch<Scalar>& batch, const PpoLossWeights& weights,
                         typename Mlp<Scalar>::Vector* policyGradient,
                         typename Mlp<Scalar>::Vector* valueGradient);

}  // namespace exoguard::learning
