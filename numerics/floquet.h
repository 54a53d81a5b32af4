#pragma once
/// @file floquet.h
/// Orbital stability of a walking system (issue 10, `exoguard analyze floquet`): its periodic gait
/// as the fixed point of the stride-to-stride (Poincaré) map, found by KINSOL, and the Floquet
/// multipliers from the map's Jacobian there (validation/fixed_point.h).
///
/// A map evaluation that cannot complete a stride (the walker falls, or no section crossing comes
/// within the time allowed) throws StrideFailure; analyzePeriodicOrbit turns that into a result
/// with found = false and the reason, so that no multiplier is reported for a gait that does not
/// exist.
///
/// RimlessWheel is a Simbody system with a closed-form answer, for testing the pipeline on a
/// simulated hybrid map: a point mass m on massless spokes of length l, 2α apart, rolling down a
/// slope γ (McGeer 1990; Coleman, Chatterjee & Ruina 1997). Stance is a Simbody pendulum (Pin
/// mobilizer, gravity tilted by γ) integrated by Runge-Kutta-Merson until the stance angle reaches
/// γ + α (a Simbody event); the impact keeps angular momentum about the new contact,
/// ω⁺ = cos(2α) ω⁻. The map ω⁺_k ↦ ω⁺_{k+1} = cos 2α · sqrt(ω⁺_k² + 4 (g/l) sin α sin γ) has the
/// fixed point ω* = cos 2α · sqrt(4 (g/l) sin α sin γ / (1 − cos² 2α)) and multiplier cos² 2α.

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numerics/fixed_point.h"

namespace exoguard::validation {

/// A stride that could not be completed (fall, no crossing of the section in time).
class StrideFailure : public std::runtime_error {
 public:
  explicit StrideFailure(const std::string& what) : std::runtime_error(what) {}
};

struct OrbitAnalysis {
  bool found = false;           ///< a fixed point was found (KINSOL converged) and the map evaluated there
  std::string message;          ///< why not, or how it ended
  FixedPointResult fixed_point; ///< valid when found
  std::vector<std::string> state_names;  ///< names of the map's state components (optional)
};

/// Runs findFixedPoint on @p map; a StrideFailure (from any evaluation, the Jacobian's included)
/// ends it with found = false and the failure's text in `message`.
OrbitAnalysis analyzePeriodicOrbit(const StrideMap& map, const std::vector<double>& x0,
                                   const FixedPointOptions& options = {});

/// {"periodic_orbit_found", "message", "max_floquet_multiplier" (null when not found),
///  "multipliers": [{"re", "im", "abs"}], "fixed_point", "residual_inf", "iterations", "evaluations",
///  "orbitally_stable"}.
nlohmann::json toJson(const OrbitAnalysis& analysis);

/// The rimless wheel above.
class RimlessWheel {
 public:
  /// @throws InputError for l <= 0, α outside (0, π/4), γ outside (0, α), g <= 0.
  RimlessWheel(double leg_length = 1.0, double half_angle = 0.3, double slope = 0.08, double gravity = 9.81);
  /// One stride by Simbody: ω⁺ after an impact → ω⁺ after the next. @throws StrideFailure if the wheel
  /// rocks back (too slow to pass the vertical) or takes longer than 10 s.
  double stride(double omega_after_impact) const;
  StrideMap getMap() const;
  double getFixedPointClosedForm() const;
  double getMultiplierClosedForm() const;

 private:
  double m_l, m_alpha, m_gamma, m_g;
};

}  // namespace exoguard::validation
