#pragma once
/// @file fixed_point.h
/// Orbital stability of a periodic gait (issue 10): the periodic gait is a fixed point x* = P(x*) of
/// the stride-to-stride (Poincaré) map P, and its Floquet multipliers are the eigenvalues of the map's
/// Jacobian DP(x*); the gait is orbitally stable if every multiplier lies inside the unit circle
/// [Hurmuzlu & Moskowitz 1986; Strogatz 2015, §8.7].
///
/// F(x) = P(x) − x = 0 is solved by KINSOL (SUNDIALS 6.4): Newton with a line search, dense direct
/// linear solver, difference-quotient Jacobian. Newton does not need the fixed point to be stable,
/// so unstable gaits are found too. DP(x*) is then formed by central differences and its eigenvalues
/// computed by Eigen::EigenSolver.
///
/// Exceptions thrown by the map are not swallowed: the solve stops and the exception reaches the
/// caller of findFixedPoint().

#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace exoguard::validation {

/// x ↦ P(x); must write n values into y (y is sized n on entry). Deterministic, and smooth near x*.
using StrideMap = std::function<void(const std::vector<double>& x, std::vector<double>& y)>;

/// How to solve.
struct FixedPointOptions {
  /// Stop when max_i |P(x)_i − x_i| <= residual_tolerance (units of x; default 1e-10, > 0). A map
  /// computed by a simulation of accuracy δ cannot get below ~δ: set it a little above.
  double residual_tolerance = 1e-10;
  /// Stop when the Newton step is below this, scaled (default 1e-13, > 0); the result is then
  /// converged only if the residual tolerance also holds.
  double step_tolerance = 1e-13;
  int max_iterations = 200;  ///< Newton iterations (default 200, >= 1)
  /// Newton iterations between Jacobian updates: 1 (default) full Newton; larger saves map
  /// evaluations (n per update) at the price of linear convergence.
  int jacobian_update_interval = 1;
  /// Relative step of the central differences for DP(x*): h_i = step · max(1, |x_i|). Default
  /// ε^(1/3) ≈ 6e-6 for a map exact to rounding; a map with noise δ needs ~ (δ)^(1/3).
  double jacobian_relative_step = 6.0554544523933395e-06;
  bool verbose = false;  ///< print KINSOL's messages to stderr (default: collect them in the message)
};

/// What came out.
struct FixedPointResult {
  std::vector<double> x;  ///< the fixed point x* (n)
  /// Eigenvalues of DP(x*) (n), largest magnitude first (ties: larger real part, then larger
  /// imaginary part first).
  std::vector<std::complex<double>> multipliers;
  double max_multiplier_magnitude = 0;  ///< max |λ|; < 1: orbitally stable
  std::vector<double> jacobian;         ///< DP(x*) (n × n, row-major: ∂P_i/∂x_j at i·n + j)
  double residual_inf = 0;              ///< max_i |P(x*)_i − x*_i|
  int iterations = 0;                   ///< Newton iterations
  int evaluations = 0;                  ///< evaluations of the map (Jacobians included)
  bool converged = false;               ///< KINSOL succeeded and residual_inf <= residual_tolerance
  std::string message;                  ///< how it ended, in words (KINSOL's flag and messages)
};

/// Finds x* = P(x*) from @p x0 and the Floquet multipliers there (computed even if not converged,
/// at the last iterate, so that a caller can report them with the flag).
/// @throws exoguard::InputError for an empty or non-finite x0, bad options, or a map that writes
///   the wrong number of values.
/// @throws whatever the map throws.
FixedPointResult findFixedPoint(const StrideMap& map, const std::vector<double>& x0,
                                const FixedPointOptions& options = {});

/// The eigenvalues of the n × n row-major matrix @p a, sorted as FixedPointResult::multipliers.
std::vector<std::complex<double>> calcSortedEigenvalues(const std::vector<double>& a, int n);

}  // namespace exoguard::validation
