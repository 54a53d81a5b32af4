#include "numerics/bounded_optimizer.h"

#include <fmt/format.h>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <SimTKmath.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>

#include "config/input_error.h"

namespace exoguard::validation {

namespace {

std::string parameterLabel(const OptimizationProblem& p, int i) {
  if (static_cast<int>(p.names.size()) == p.n && !p.names[i].empty())
    return fmt::format("[{}] '{}'", i, p.names[i]);
  return fmt::format("[{}]", i);
}

void checkProblem(const OptimizationProblem& p) {
  if (p.n < 1) throw InputError(fmt::format("optimisation problem: n = {}: expected >= 1", p.n));
  const auto checkSize = [&](const char* field, std::size_t size) {
    if (static_cast<int>(size) != p.n)
      throw InputError(fmt::format("optimisation problem: {} has {} values: expected n = {}", field, size, p.n));
  };
  checkSize("x0", p.x0.size());
  checkSize("lower", p.lower.size());
  checkSize("upper", p.upper.size());
  if (!p.names.empty()) checkSize("names", p.names.size());
  if (!p.objective) throw InputError("optimisation problem: objective is empty: expected a function");
  for (int i = 0; i < p.n; ++i) {
    const std::string what = parameterLabel(p, i);
    if (std::isnan(p.lower[i]) || std::isnan(p.upper[i]) || p.lower[i] == std::numeric_limits<double>::infinity() ||
        p.upper[i] == -std::numeric_limits<double>::infinity())
      throw InputError(fmt::format("optimisation problem: parameter {}: bounds lower = {}, upper = {}: expected "
                                   "numbers (lower may be -inf, upper +inf)", what, p.lower[i], p.upper[i]));
    if (p.lower[i] > p.upper[i])
      throw InputError(fmt::format("optimisation problem: parameter {}: lower = {} > upper = {}: expected lower <= upper",
                                   what, p.lower[i], p.upper[i]));
    if (!std::isfinite(p.x0[i]) || p.x0[i] < p.lower[i] || p.x0[i] > p.upper[i])
      throw InputError(fmt::format("optimisation problem: parameter {}: x0 = {}: expected a number in [lower, upper] = "
                                   "[{}, {}]", what, p.x0[i], p.lower[i], p.upper[i]));
  }
}

void checkOptions(const OptimizerOptions& o, OptimizerKind kind) {
  if (!(o.tolerance > 0 && std::isfinite(o.tolerance)))
    throw InputError(fmt::format("optimiser options: tolerance = {}: expected a finite value > 0", o.tolerance));
  if (o.max_iterations < 1)
    throw InputError(fmt::format("optimiser options: max_iterations = {}: expected >= 1", o.max_iterations));
  if (o.print_level < 0 || o.print_level > 12)
    throw InputError(fmt::format("optimiser options: print_level = {}: expected 0..12", o.print_level));
  if (kind == OptimizerKind::CmaEs) {
    if (o.seed < 1 || o.seed > 2000000000)
      throw InputError(fmt::format("optimiser options: seed = {}: expected 1..2000000000", o.seed));
    if (o.population < 0 || o.population == 1)
      throw InputError(fmt::format("optimiser options: population = {}: expected 0 (default) or >= 2", o.population));
    if (!(o.initial_step_fraction > 0 && o.initial_step_fraction <= 1))
      throw InputError(fmt::format("optimiser options: initial_step_fraction = {}: expected a value in (0, 1]",
                                   o.initial_step_fraction));
  }
}

/// Evaluates the objective and counts.
double evaluate(const OptimizationProblem& p, const std::vector<double>& x, int& evaluations) {
  ++evaluations;
  return p.objective(x);
}

// ---------------------------------------------------------------------------------------------
// Ipopt
// ---------------------------------------------------------------------------------------------

/// The problem as an Ipopt TNLP with no constraints (m = 0). An exception from the caller's
/// functions is stored, the solve is stopped (intermediate_callback returns false) and minimize()
/// rethrows it: Ipopt would otherwise catch it and report only "NonIpopt_Exception_Thrown".
class BoundedTnlp : public Ipopt::TNLP {
 public:
  BoundedTnlp(const OptimizationProblem& p, const OptimizerOptions& o) : m_p(p), m_o(o), m_x(p.n), m_g(p.n) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = m_p.n;
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index, Ipopt::Number*,
                       Ipopt::Number*) override {
    // Ipopt reads |bound| >= 1e19 as none.
    for (int i = 0; i < n; ++i) {
      x_l[i] = std::max(m_p.lower[i], -1e19);
      x_u[i] = std::min(m_p.upper[i], 1e19);
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool, Ipopt::Number*) override {
    if (init_x) std::copy(m_p.x0.begin(), m_p.x0.begin() + n, x);
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    return guarded([&] {
      m_x.assign(x, x + n);
      f = evaluate(m_p, m_x, m_evaluations);
    });
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    return guarded([&] {
      m_x.assign(x, x + n);
      if (m_p.gradient) {
        m_g.assign(n, 0.0);
        m_p.gradient(m_x, m_g);
        if (static_cast<int>(m_g.size()) != n)
          throw InputError(fmt::format("optimisation problem: gradient wrote {} values: expected n = {}", m_g.size(), n));
      } else {
        calcGradientByFiniteDifferences(m_p, m_x, m_g, &m_evaluations);
      }
      std::copy(m_g.begin(), m_g.end(), grad);
    });
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Number*) override { return true; }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index*, Ipopt::Index*,
                  Ipopt::Number*) override {
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number obj_value, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    m_iterations = iter;
    if (m_error) return false;
    if (m_o.progress) {
      const bool ok = guarded([&] { m_o.progress({iter, m_evaluations, obj_value}); });
      if (!ok) return false;
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number obj_value, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    m_status = status;
    m_solution.assign(x, x + n);
    m_f = obj_value;
    m_finalized = true;
  }

  const std::exception_ptr& getError() const { return m_error; }
  int getEvaluations() const { return m_evaluations; }
  int getIterations() const { return m_iterations; }
  bool isFinalized() const { return m_finalized; }
  const std::vector<double>& getSolution() const { return m_solution; }
  double getF() const { return m_f; }
  void addEvaluations(int k) { m_evaluations += k; }

 private:
  template <class F>
  bool guarded(F&& f) {
    if (m_error) return false;
    try {
      f();
      return true;
    } catch (...) {
      m_error = std::current_exception();
      return false;
    }
  }

  const OptimizationProblem& m_p;
  const OptimizerOptions& m_o;
  std::vector<double> m_x, m_g, m_solution;
  std::exception_ptr m_error;
  int m_evaluations = 0;
  int m_iterations = 0;
  bool m_finalized = false;
  double m_f = 0;
  Ipopt::SolverReturn m_status = Ipopt::UNASSIGNED;
};

std::string describeIpoptStatus(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "ipopt: solved to tolerance";
    case Ipopt::Solved_To_Acceptable_Level: return "ipopt: solved to the acceptable level only";
    case Ipopt::Infeasible_Problem_Detected: return "ipopt: infeasible problem";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "ipopt: search direction became too small";
    case Ipopt::Diverging_Iterates: return "ipopt: diverging iterates";
    case Ipopt::User_Requested_Stop: return "ipopt: stopped by the caller";
    case Ipopt::Feasible_Point_Found: return "ipopt: feasible point found";
    case Ipopt::Maximum_Iterations_Exceeded: return "ipopt: maximum number of iterations exceeded";
    case Ipopt::Restoration_Failed: return "ipopt: restoration phase failed";
    case Ipopt::Error_In_Step_Computation: return "ipopt: error in step computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "ipopt: maximum CPU time exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "ipopt: not enough degrees of freedom";
    case Ipopt::Invalid_Problem_Definition: return "ipopt: invalid problem definition";
    case Ipopt::Invalid_Option: return "ipopt: invalid option";
    case Ipopt::Invalid_Number_Detected: return "ipopt: invalid number (NaN or inf) detected";
    default: return fmt::format("ipopt: failed with status {}", static_cast<int>(s));
  }
}

OptimizationResult minimizeIpopt(const OptimizationProblem& p, const OptimizerOptions& o) {
  OptimizationResult r;
  Ipopt::SmartPtr<BoundedTnlp> tnlp = new BoundedTnlp(p, o);
  int f0Evaluations = 0;
  r.f0 = evaluate(p, p.x0, f0Evaluations);
  tnlp->addEvaluations(f0Evaluations);

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& opt = *app->Options();
  opt.SetIntegerValue("print_level", o.print_level);
  opt.SetStringValue("sb", o.print_level > 0 ? "no" : "yes");  // the banner
  opt.SetNumericValue("tol", o.tolerance);
  opt.SetIntegerValue("max_iter", o.max_iterations);
  opt.SetStringValue("hessian_approximation", "limited-memory");
  // An empty options file name: no ipopt.opt from the working directory changes the result.
  Ipopt::ApplicationReturnStatus status = app->Initialize("");
  if (status != Ipopt::Solve_Succeeded)
    throw std::runtime_error(describeIpoptStatus(status) + " (while initialising)");
  status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  if (tnlp->getError()) std::rethrow_exception(tnlp->getError());

  r.evaluations = tnlp->getEvaluations();
  r.iterations = tnlp->getIterations();
  r.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  r.message = describeIpoptStatus(status);
  if (tnlp->isFinalized()) {
    r.x = tnlp->getSolution();
    // honor_original_bounds (Ipopt's default) already projects; clamp against rounding.
    for (int i = 0; i < p.n; ++i) r.x[i] = std::clamp(r.x[i], p.lower[i], p.upper[i]);
    int k = 0;
    r.f = evaluate(p, r.x, k);
    r.evaluations += k;
  } else {
    r.x = p.x0;
    r.f = r.f0;
    r.converged = false;
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// CMA-ES
// ---------------------------------------------------------------------------------------------

/// The indices of the parameters that are not fixed (lower < upper).
std::vector<int> findFreeParameters(const OptimizationProblem& p) {
  std::vector<int> free;
  for (int i = 0; i < p.n; ++i)
    if (p.lower[i] < p.upper[i]) free.push_back(i);
  return free;
}

/// The problem as a SimTK::OptimizerSystem over the free parameters only: c-cmaes resamples a
/// candidate until it is inside the bounds, which never happens for lower = upper. Counts
/// evaluations and tracks each generation's best value for the progress callback (a generation is
/// `population` consecutive evaluations in c-cmaes).
class CmaesSystem : public SimTK::OptimizerSystem {
 public:
  CmaesSystem(const OptimizationProblem& p, const OptimizerOptions& o, std::vector<int> free, int population)
      : SimTK::OptimizerSystem(static_cast<int>(free.size())), m_p(p), m_o(o), m_free(std::move(free)),
        m_population(population), m_x(p.x0) {
    const int m = static_cast<int>(m_free.size());
    SimTK::Vector lo(m), hi(m);
    for (int k = 0; k < m; ++k) {
      lo[k] = p.lower[m_free[k]];
      hi[k] = p.upper[m_free[k]];
    }
    setParameterLimits(lo, hi);
  }
  int objectiveFunc(const SimTK::Vector& z, bool, SimTK::Real& f) const override {
    for (std::size_t k = 0; k < m_free.size(); ++k) m_x[m_free[k]] = z[static_cast<int>(k)];
    // An exception leaves c-cmaes's buffers unfreed (it has no unwinding); acceptable on an error path.
    f = evaluate(m_p, m_x, m_evaluations);
    m_generationBest = (m_evaluations - 1) % m_population == 0 ? f : std::min(m_generationBest, f);
    if (m_evaluations % m_population == 0) {
      ++m_generations;
      if (m_o.progress) m_o.progress({m_generations, m_evaluations, m_generationBest});
    }
    return 0;
  }
  int getEvaluations() const { return m_evaluations; }
  int getGenerations() const { return m_generations; }

 private:
  const OptimizationProblem& m_p;
  const OptimizerOptions& m_o;
  std::vector<int> m_free;
  int m_population;
  mutable std::vector<double> m_x;
  mutable int m_evaluations = 0;
  mutable int m_generations = 0;
  mutable double m_generationBest = 0;
};

OptimizationResult minimizeCmaes(const OptimizationProblem& p, const OptimizerOptions& o) {
  const std::vector<int> free = findFreeParameters(p);
  const int m = static_cast<int>(free.size());
  if (m < 2)
    throw InputError(fmt::format("optimisation problem: {} free parameters (lower < upper): the cmaes optimiser "
                                 "needs n >= 2 (hint: use ipopt for a one-parameter fit)", m));
  OptimizationResult r;
  int f0Evaluations = 0;
  r.f0 = evaluate(p, p.x0, f0Evaluations);
  const int population =
      o.population > 0 ? o.population : 4 + static_cast<int>(std::floor(3.0 * std::log(static_cast<double>(m))));
  CmaesSystem sys(p, o, free, population);

  SimTK::Vector stepsize(m), z(m);
  for (int k = 0; k < m; ++k) {
    const int i = free[k];
    const double range = p.upper[i] - p.lower[i];
    stepsize[k] = o.initial_step_fraction * (std::isfinite(range) ? range : std::max(1.0, std::abs(p.x0[i])));
    z[k] = p.x0[i];
  }
  SimTK::Optimizer optimizer(sys, SimTK::CMAES);
  optimizer.setDiagnosticsLevel(o.print_level > 0 ? 1 : 0);
  optimizer.setConvergenceTolerance(o.tolerance);
  optimizer.setMaxIterations(o.max_iterations);
  optimizer.setAdvancedIntOption("seed", o.seed);
  optimizer.setAdvancedIntOption("popsize", population);
  optimizer.setAdvancedVectorOption("init_stepsize", stepsize);
  // So that only max_iterations (generations) or a tolerance ends the run, never c-cmaes's own
  // default evaluation budget 900 (n + 3)^2.
  optimizer.setAdvancedIntOption(
      "stopMaxFunEvals", static_cast<int>(std::min<long long>(2000000000LL, 2LL * population * (o.max_iterations + 1))));
  // Repeatable runs also need the eigendecomposition on a fixed schedule, not a time budget
  // (Simbody's Optimizer.h).
  optimizer.setAdvancedRealOption("maxTimeFractionForEigendecomposition", 1.0);

  // c-cmaes 3.20 in Simbody 3.7 always writes its settings to ./actparcmaes.par (its test of the
  // parameter-file name reads a null name as a real one); remove the file if this run made it.
  const std::filesystem::path parFile = "actparcmaes.par";
  std::error_code ec;
  const bool parFileExisted = std::filesystem::exists(parFile, ec);
  struct RemoveParFile {
    const std::filesystem::path& file;
    bool keep;
    ~RemoveParFile() {
      std::error_code e;
      if (!keep) std::filesystem::remove(file, e);
    }
  } removeParFile{parFile, parFileExisted};
  r.f = optimizer.optimize(z);
  r.x = p.x0;
  for (int k = 0; k < m; ++k) r.x[free[k]] = z[k];
  r.evaluations = f0Evaluations + sys.getEvaluations();
  r.iterations = sys.getGenerations();
  r.converged = r.iterations < o.max_iterations;
  r.message = r.converged ? "cmaes: stopped by a tolerance criterion (function-value range or step size)"
                          : "cmaes: maximum number of generations reached";
  if (r.f0 < r.f) {  // c-cmaes never evaluates x0 itself: keep the start if nothing beat it
    r.x = p.x0;
    r.f = r.f0;
  }
  return r;
}

}  // namespace

OptimizerKind parseOptimizerKind(const std::string& word) {
  if (word == "ipopt") return OptimizerKind::Ipopt;
  if (word == "cmaes") return OptimizerKind::CmaEs;
  throw InputError(fmt::format("optimizer = '{}': expected one of ipopt, cmaes", word));
}

std::string getOptimizerKindName(OptimizerKind kind) {
  switch (kind) {
    case OptimizerKind::Ipopt: return "ipopt";
    case OptimizerKind::CmaEs: return "cmaes";
  }
  return "unknown";
}

void calcGradientByFiniteDifferences(const OptimizationProblem& p, const std::vector<double>& x,
                                     std::vector<double>& g, int* evaluations) {
  const double eps = std::numeric_limits<double>::epsilon();
  const double hCentral = std::cbrt(eps), hOneSided = std::sqrt(eps);
  int count = 0;
  g.assign(p.n, 0.0);
  std::vector<double> xs = x;
  for (int i = 0; i < p.n; ++i) {
    const double scale = std::max(1.0, std::abs(x[i]));
    const double hc = hCentral * scale, h1 = hOneSided * scale;
    double xp, xm;
    if (x[i] - hc >= p.lower[i] && x[i] + hc <= p.upper[i]) {
      xp = x[i] + hc;
      xm = x[i] - hc;
    } else if (x[i] + h1 <= p.upper[i]) {
      xp = x[i] + h1;
      xm = x[i];
    } else if (x[i] - h1 >= p.lower[i]) {
      xp = x[i];
      xm = x[i] - h1;
    } else {
      continue;  // fixed (or nearly fixed) parameter
    }
    xs[i] = xp;
    const double fp = evaluate(p, xs, count);
    xs[i] = xm;
    const double fm = evaluate(p, xs, count);
    xs[i] = x[i];
    // The actual spacing, as represented, not the intended one.
    g[i] = (fp - fm) / (xp - xm);
  }
  if (evaluations) *evaluations += count;
}

OptimizationResult minimize(const OptimizationProblem& problem, OptimizerKind kind, const OptimizerOptions& options) {
  checkProblem(problem);
  checkOptions(options, kind);
  switch (kind) {
    case OptimizerKind::Ipopt: return minimizeIpopt(problem, options);
    case OptimizerKind::CmaEs: return minimizeCmaes(problem, options);
  }
  throw std::logic_error("minimize: unknown OptimizerKind");
}

}  // namespace exoguard::validation
