#pragma once
/// @file bounded_optimizer.h
/// Bounded minimisation for `exoguard tune` and `exoguard scale` (issue 10): min f(x) subject to
/// lower <= x <= upper, by Ipopt (interior point, gradient-based) or by CMA-ES (derivative-free,
/// SimTK::Optimizer), chosen by a word (parseOptimizerKind).
///
/// - Ipopt 3.11 through its TNLP interface, Hessian by limited-memory quasi-Newton (L-BFGS), MUMPS
///   (sequential) as the linear solver. The gradient is the caller's where one is given, otherwise
///   finite differences (calcGradientByFiniteDifferences).
/// - CMA-ES [Hansen 2006] as shipped in Simbody 3.7 (c-cmaes 3.20): seeded, so the same seed gives the
///   same numbers bit for bit; it needs >= 2 free parameters (fixed ones, lower = upper, are left
///   out of its search). Candidates outside the bounds are resampled. c-cmaes writes
///   `actparcmaes.par` into the current directory on every run (minimize() removes it again unless it
///   was there before) and, on a flat objective, appends a warning to `errcmaes.err` there.
///
/// Exceptions thrown by the objective or the gradient are not swallowed: the solve stops and the
/// exception reaches the caller of minimize().

#include <functional>
#include <string>
#include <vector>

namespace exoguard::validation {

/// A bounded problem min f(x), lower <= x <= upper (x of length n).
struct OptimizationProblem {
  int n = 0;                  ///< number of parameters, >= 1
  std::vector<double> x0;     ///< start (n), inside the bounds
  std::vector<double> lower;  ///< lower bounds (n); -infinity for none
  std::vector<double> upper;  ///< upper bounds (n); +infinity for none; lower <= upper
  /// f(x): finite where defined; a NaN or inf makes Ipopt shorten its step.
  std::function<double(const std::vector<double>& x)> objective;
  /// Optional ∇f(x) written into g (resized by the caller to n). Empty: finite differences.
  std::function<void(const std::vector<double>& x, std::vector<double>& g)> gradient;
  /// Optional names of the parameters (n or empty), used in messages.
  std::vector<std::string> names;
};

/// The algorithm, chosen on the command line by a word.
enum class OptimizerKind {
  Ipopt,  ///< "ipopt": interior point, gradients (analytic or finite differences)
  CmaEs,  ///< "cmaes": covariance matrix adaptation evolution strategy, derivative-free
};

/// "ipopt" → Ipopt, "cmaes" → CmaEs.
/// @throws exoguard::InputError naming the word received and the choices.
OptimizerKind parseOptimizerKind(const std::string& word);

/// The word of @p kind ("ipopt", "cmaes").
std::string getOptimizerKindName(OptimizerKind kind);

/// One report of progress: after each Ipopt iteration, after each CMA-ES generation.
struct OptimizationProgress {
  int iteration = 0;    ///< Ipopt iteration or CMA-ES generation (from 0 / 1)
  int evaluations = 0;  ///< objective evaluations so far (finite differences included)
  double f = 0;         ///< Ipopt: objective at the iterate; CMA-ES: best value of the generation
};

/// How to solve.
struct OptimizerOptions {
  /// Ipopt: `tol`, the scaled KKT error (default 1e-8, > 0). CMA-ES: `stopTolFun`, the range of the
  /// recent objective values below which it stops (same default, > 0).
  double tolerance = 1e-8;
  /// Ipopt iterations or CMA-ES generations (default 500, >= 1).
  int max_iterations = 500;
  /// 0 silent (default); 1..12 Ipopt's print_level (banner included); >= 1 CMA-ES diagnostics 1.
  int print_level = 0;
  /// Called after each iteration / generation if set.
  std::function<void(const OptimizationProgress&)> progress;
  /// CMA-ES random seed, 1..2e9 (default 1). Same seed → same result bit for bit.
  int seed = 1;
  /// CMA-ES population size λ; 0 (default) → 4 + floor(3 ln n) [Hansen 2006].
  int population = 0;
  /// CMA-ES initial standard deviation as a fraction of each bound range (upper − lower) where both
  /// bounds are finite, else of max(1, |x0_i|) (default 0.3, in (0, 1]).
  double initial_step_fraction = 0.3;
};

/// What came out.
struct OptimizationResult {
  std::vector<double> x;  ///< best point found (n), inside the bounds
  double f0 = 0;          ///< f(x0)
  double f = 0;           ///< f(x)
  int iterations = 0;     ///< Ipopt iterations or CMA-ES generations
  int evaluations = 0;    ///< objective evaluations (finite differences included)
  bool converged = false; ///< Ipopt: solved (or to the acceptable level); CMA-ES: stopped before max_iterations
  std::string message;    ///< how it ended, in words
};

/// Minimises @p problem with the algorithm @p kind.
/// @throws exoguard::InputError for a malformed problem or options (the field is named: "n", "x0",
///   "lower", "upper", "objective", "names", "tolerance" …), including fewer than 2 free parameters
///   for CMA-ES.
/// @throws whatever the objective or gradient throws.
OptimizationResult minimize(const OptimizationProblem& problem, OptimizerKind kind,
                            const OptimizerOptions& options = {});

/// ∇f(x) by finite differences, inside the bounds: central, step h_i = ε^(1/3) max(1, |x_i|) (error
/// O(h²) + O(ε/h), both ~ε^(2/3) |f|), where x_i ± h_i are both inside the bounds; otherwise one-sided
/// into the box with h_i = √ε max(1, |x_i|) (error ~√ε); 0 for a fixed parameter (lower = upper).
/// Costs up to 2n evaluations of the objective, counted in @p evaluations if given.
void calcGradientByFiniteDifferences(const OptimizationProblem& problem, const std::vector<double>& x,
                                     std::vector<double>& g, int* evaluations = nullptr);

}  // namespace exoguard::validation
