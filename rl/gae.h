// Generalised advantage estimation with terminations kept apart from truncations.
#pragma once

#include "rl/environment.h"

#include <vector>

namespace exoguard::learning {

/// Advantages Â_t and value targets R_t = Â_t + V(s_t) of one worker's trajectory.
struct GaeResult {
  std::vector<double> advantages;  ///< Â_t (T)
  std::vector<double> returns;     ///< R_t (T), the regression targets of the value network
};

/// GAE(γ, λ) [Schulman et al. 2016, Eq. 16] over a buffer of T steps, backwards:
///   δ_t = r_t + γ V_{t+1} − V_t,   Â_t = δ_t + γλ Â_{t+1},
/// where, at the step that ends an episode, the recursion is cut (Â_{t+1} := 0) and
///   V_{t+1} := 0 if ends[t] == kTerminated, and V_{t+1} := bootstrapValues[t] (the value of the
///   final observation) if ends[t] == kTruncated (time limit or end of the buffer)
///   [Pardo et al. 2018]. Otherwise V_{t+1} = values[t+1].
/// @param rewards r_t (T); @param values V(s_t) (T); @param ends (T), ends[T−1] ≠ kContinue;
/// @param bootstrapValues (T), read only where ends[t] == kTruncated;
/// @param gamma γ ∈ [0, 1]; @param lambda λ ∈ [0, 1].
/// @throws std::invalid_argument on mismatched sizes, an open last step or γ, λ out of range.
GaeResult calcGae(const std::vector<double>& rewards, const std::vector<double>& values,
                  const std::vector<StepEnd>& ends, const std::vector<double>& bootstrapValues,
                  double gamma, double lambda);

}  // namespace exoguard::learning
