// Unit tests of the solver cores of `exoguard tune`, `exoguard scale` and `analyze floquet` (issue 10):
// validation/bounded_optimizer.h (Ipopt, CMA-ES) and validation/fixed_point.h (KINSOL + Floquet
// multipliers), on problems whose answers are known in closed form:
// - a bounded nonlinear least-squares fit of y = a exp(−b t) + c to noiseless data recovers (a, b, c),
//   with the analytic gradient and with finite differences; with b's upper bound below the truth the
//   solution sits on the bound and (a, c) equal the closed-form linear least-squares fit at that b;
// - the finite-difference gradient against the analytic one, with tolerances from the step
//   (central ~ε^(2/3), one-sided at a bound ~√ε), never leaving the bounds;
// - CMA-ES finds the same minimum (looser), bit-for-bit the same with the same seed;
// - planar 2-link inverse kinematics from markers made by known joint angles returns those angles;
//   a pose beyond a joint limit returns the limit;
// - KINSOL on P(x) = A (x − x*) + x* with known eigenvalues (0.5, −0.3, 0.8 ± 0.1i), the logistic
//   map's unstable fixed point (multiplier 2 − r) and a rotation-contraction with quadratic terms;
// - bad inputs raise exoguard::InputError naming the field; exceptions from user functions propagate.
// Does not prove: anything about simulated gait (the stride map of the walker is not used here), nor
// global optimality on multimodal objectives.
#define BOOST_TEST_MODULE numerics_tuning_solvers
#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/input_error.h"
#include "numerics/bounded_optimizer.h"
#include "numerics/fixed_point.h"

namespace ev = exoguard::validation;

namespace {

/// |a − b| <= abs_tol + rel_tol · max(|a|, |b|).
bool isClose(double a, double b, double rel_tol, double abs_tol) {
  return std::abs(a - b) <= abs_tol + rel_tol * std::max(std::abs(a), std::abs(b));
}

template <class F>
void checkInputError(F&& f, const std::vector<std::string>& expected_substrings) {
  try {
    f();
    BOOST_ERROR("no InputError; expected one containing '" << expected_substrings.front() << "'");
  } catch (const exoguard::InputError& e) {
    const std::string what = e.what();
    for (const auto& s : expected_substrings)
      BOOST_CHECK_MESSAGE(what.find(s) != std::string::npos, "message '" << what << "' lacks '" << s << "'");
  }
}

// ---- y = a exp(−b t) + c ------------------------------------------------------------------------

struct ExpFit {
  std::vector<double> t, y;
  ExpFit(double a, double b, double c) {
    for (int k = 0; k <= 40; ++k) {
      t.push_back(0.1 * k);
      y.push_back(a * std::exp(-b * t.back()) + c);
    }
  }
  /// ½ Σ r², r = a e^{−bt} + c − y.
  double f(const std::vector<double>& x) const {
    double s = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double r = x[0] * std::exp(-x[1] * t[k]) + x[2] - y[k];
      s += 0.5 * r * r;
    }
    return s;
  }
  void g(const std::vector<double>& x, std::vector<double>& grad) const {
    grad.assign(3, 0.0);
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double e = std::exp(-x[1] * t[k]);
      const double r = x[0] * e + x[2] - y[k];
      grad[0] += r * e;
      grad[1] += r * (-x[0] * t[k] * e);
      grad[2] += r;
    }
  }
};

const double kA = 2.5, kB = 1.3, kC = 0.4;

ev::OptimizationProblem makeExpProblem(const ExpFit& fit, bool analytic_gradient) {
  ev::OptimizationProblem p;
  p.n = 3;
  p.x0 = {1.0, 0.5, 0.0};
  p.lower = {0.0, 0.01, -2.0};
  p.upper = {10.0, 5.0, 2.0};
  p.names = {"a", "b", "c"};
  p.objective = [&fit](const std::vector<double>& x) { return fit.f(x); };
  if (analytic_gradient) p.gradient = [&fit](const std::vector<double>& x, std::vector<double>& g) { fit.g(x, g); };
  return p;
}

ev::OptimizerOptions tightOptions() {
  ev::OptimizerOptions o;
  o.tolerance = 1e-12;
  o.max_iterations = 1000;
  return o;
}

}  // namespace

// ---- words ------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(optimizer_kind_words) {
  BOOST_CHECK(ev::parseOptimizerKind("ipopt") == ev::OptimizerKind::Ipopt);
  BOOST_CHECK(ev::parseOptimizerKind("cmaes") == ev::OptimizerKind::CmaEs);
  BOOST_CHECK_EQUAL(ev::getOptimizerKindName(ev::OptimizerKind::Ipopt), "ipopt");
  BOOST_CHECK_EQUAL(ev::getOptimizerKindName(ev::OptimizerKind::CmaEs), "cmaes");
  checkInputError([] { ev::parseOptimizerKind("lbfgs"); }, {"'lbfgs'", "ipopt", "cmaes"});
  checkInputError([] { ev::parseOptimizerKind("IPOPT"); }, {"'IPOPT'"});
}

// ---- Ipopt -------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(ipopt_recovers_exponential_parameters_analytic_gradient) {
  const ExpFit fit(kA, kB, kC);
  int progress_calls = 0, last_iteration = -1;
  bool iterations_increase = true;
  ev::OptimizerOptions o = tightOptions();
  o.progress = [&](const ev::OptimizationProgress& pr) {
    ++progress_calls;
    if (pr.iteration <= last_iteration) iterations_increase = false;
    last_iteration = pr.iteration;
  };
  const auto r = ev::minimize(makeExpProblem(fit, true), ev::OptimizerKind::Ipopt, o);
  BOOST_TEST_MESSAGE("ipopt analytic: x = (" << r.x[0] << ", " << r.x[1] << ", " << r.x[2] << "), f = " << r.f
                                             << ", iterations " << r.iterations << ", evaluations " << r.evaluations
                                             << ", " << r.message);
  BOOST_CHECK(r.converged);
  BOOST_CHECK_CLOSE_FRACTION(r.x[0], kA, 1e-6);
  BOOST_CHECK_CLOSE_FRACTION(r.x[1], kB, 1e-6);
  BOOST_CHECK_CLOSE_FRACTION(r.x[2], kC, 1e-6);
  BOOST_CHECK_LT(r.f, 1e-12);
  BOOST_CHECK_CLOSE_FRACTION(r.f0, fit.f({1.0, 0.5, 0.0}), 1e-15);
  BOOST_CHECK_GT(r.iterations, 1);
  BOOST_CHECK_GT(progress_calls, 1);
  BOOST_CHECK(iterations_increase);
  BOOST_CHECK_EQUAL(last_iteration, r.iterations);
}

BOOST_AUTO_TEST_CASE(ipopt_recovers_exponential_parameters_finite_differences) {
  const ExpFit fit(kA, kB, kC);
  const auto analytic = ev::minimize(makeExpProblem(fit, true), ev::OptimizerKind::Ipopt, tightOptions());
  const auto r = ev::minimize(makeExpProblem(fit, false), ev::OptimizerKind::Ipopt, tightOptions());
  BOOST_TEST_MESSAGE("ipopt finite differences: x = (" << r.x[0] << ", " << r.x[1] << ", " << r.x[2]
                                                       << "), iterations " << r.iterations << ", evaluations "
                                                       << r.evaluations << ", " << r.message);
  BOOST_CHECK(r.converged);
  BOOST_CHECK_CLOSE_FRACTION(r.x[0], kA, 1e-6);
  BOOST_CHECK_CLOSE_FRACTION(r.x[1], kB, 1e-6);
  BOOST_CHECK_CLOSE_FRACTION(r.x[2], kC, 1e-6);
  // Finite differences cost 2n objective evaluations per gradient.
  BOOST_CHECK_GT(r.evaluations, analytic.evaluations + 2 * 3 * (r.iterations / 2));
}

BOOST_AUTO_TEST_CASE(ipopt_solution_on_an_active_bound) {
  // b <= 1 < 1.3: the fit sits on the bound, and (a, c) are then the linear least-squares fit of
  // y ≈ a e^{−t} + c, solved here independently by normal equations.
  const ExpFit fit(kA, kB, kC);
  for (bool analytic : {true, false}) {
    auto p = makeExpProblem(fit, analytic);
    p.upper[1] = 1.0;
    const auto r = ev::minimize(p, ev::OptimizerKind::Ipopt, tightOptions());
    Eigen::MatrixXd M(fit.t.size(), 2);
    Eigen::VectorXd y(fit.t.size());
    for (std::size_t k = 0; k < fit.t.size(); ++k) {
      M(k, 0) = std::exp(-1.0 * fit.t[k]);
      M(k, 1) = 1.0;
      y(k) = fit.y[k];
    }
    const Eigen::Vector2d ac = (M.transpose() * M).ldlt().solve(M.transpose() * y);
    BOOST_TEST_MESSAGE("active bound (" << (analytic ? "analytic" : "finite differences") << "): b = " << r.x[1]
                                        << ", a = " << r.x[0] << " vs " << ac(0) << ", c = " << r.x[2] << " vs "
                                        << ac(1) << ", " << r.message);
    BOOST_CHECK(r.converged);
    BOOST_CHECK_LE(r.x[1], 1.0);
    BOOST_CHECK_CLOSE_FRACTION(r.x[1], 1.0, 1e-8);
    BOOST_CHECK(isClose(r.x[0], ac(0), 1e-6, 1e-8));
    BOOST_CHECK(isClose(r.x[2], ac(1), 1e-6, 1e-8));
    // KKT: the objective still wants a larger b there.
    std::vector<double> g;
    fit.g(r.x, g);
    BOOST_CHECK_LT(g[1], 0.0);
  }
}

BOOST_AUTO_TEST_CASE(finite_difference_gradient_matches_analytic) {
  const ExpFit fit(kA, kB, kC);
  auto p = makeExpProblem(fit, true);
  bool left_box = false;
  p.objective = [&](const std::vector<double>& x) {
    for (int i = 0; i < 3; ++i)
      if (x[i] < p.lower[i] || x[i] > p.upper[i]) left_box = true;
    return fit.f(x);
  };
  // Interior: central differences, error ~ ε^(2/3) (≈ 4e-11) times the scale of f and its derivatives.
  const std::vector<double> x_interior = {1.7, 0.8, -0.3};
  std::vector<double> g_fd, g_exact;
  int evaluations = 0;
  ev::calcGradientByFiniteDifferences(p, x_interior, g_fd, &evaluations);
  fit.g(x_interior, g_exact);
  BOOST_CHECK_EQUAL(evaluations, 6);
  for (int i = 0; i < 3; ++i) {
    BOOST_TEST_MESSAGE("central dF/dx" << i << ": " << g_fd[i] << " vs " << g_exact[i]);
    BOOST_CHECK(isClose(g_fd[i], g_exact[i], 1e-8, 1e-8));
  }
  // On the upper bound of a and the lower bound of c: one-sided into the box, error ~ √ε |f''| (≈ 1.5e-8).
  const std::vector<double> x_bound = {10.0, 0.8, -2.0};
  ev::calcGradientByFiniteDifferences(p, x_bound, g_fd);
  fit.g(x_bound, g_exact);
  for (int i = 0; i < 3; ++i) {
    BOOST_TEST_MESSAGE("at bounds dF/dx" << i << ": " << g_fd[i] << " vs " << g_exact[i]);
    BOOST_CHECK(isClose(g_fd[i], g_exact[i], 1e-5, 1e-5));
  }
  BOOST_CHECK(!left_box);
  // A fixed parameter gets 0.
  p.lower[1] = p.upper[1] = 0.8;
  ev::calcGradientByFiniteDifferences(p, x_interior, g_fd);
  BOOST_CHECK_EQUAL(g_fd[1], 0.0);
}

BOOST_AUTO_TEST_CASE(ipopt_reports_iteration_limit) {
  const ExpFit fit(kA, kB, kC);
  ev::OptimizerOptions o = tightOptions();
  o.max_iterations = 2;
  const auto r = ev::minimize(makeExpProblem(fit, true), ev::OptimizerKind::Ipopt, o);
  BOOST_CHECK(!r.converged);
  BOOST_CHECK_NE(r.message.find("maximum"), std::string::npos);
  BOOST_CHECK_LE(r.iterations, 2);
  BOOST_CHECK_LT(r.f, r.f0);
}

// ---- CMA-ES -------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(cmaes_finds_the_same_minimum_and_repeats_with_a_seed) {
  const ExpFit fit(kA, kB, kC);
  ev::OptimizerOptions o;
  o.tolerance = 1e-16;
  o.max_iterations = 3000;
  o.seed = 7;
  int generations_seen = 0;
  o.progress = [&](const ev::OptimizationProgress& pr) { generations_seen = pr.iteration; };
  const auto p = makeExpProblem(fit, false);
  const bool par_file_before = std::filesystem::exists("actparcmaes.par");
  const auto r1 = ev::minimize(p, ev::OptimizerKind::CmaEs, o);
  // c-cmaes's settings dump in the working directory is cleaned up.
  BOOST_CHECK_EQUAL(std::filesystem::exists("actparcmaes.par"), par_file_before);
  BOOST_TEST_MESSAGE("cmaes: x = (" << r1.x[0] << ", " << r1.x[1] << ", " << r1.x[2] << "), f = " << r1.f
                                    << ", generations " << r1.iterations << ", evaluations " << r1.evaluations
                                    << ", " << r1.message);
  BOOST_CHECK(r1.converged);
  BOOST_CHECK_CLOSE_FRACTION(r1.x[0], kA, 1e-4);
  BOOST_CHECK_CLOSE_FRACTION(r1.x[1], kB, 1e-4);
  BOOST_CHECK_CLOSE_FRACTION(r1.x[2], kC, 1e-4);
  BOOST_CHECK_EQUAL(generations_seen, r1.iterations);
  for (int i = 0; i < 3; ++i) BOOST_CHECK(r1.x[i] >= p.lower[i] && r1.x[i] <= p.upper[i]);

  const auto r2 = ev::minimize(p, ev::OptimizerKind::CmaEs, o);
  BOOST_CHECK_EQUAL(r2.evaluations, r1.evaluations);
  BOOST_CHECK_EQUAL(r2.f, r1.f);
  for (int i = 0; i < 3; ++i) BOOST_CHECK_EQUAL(r2.x[i], r1.x[i]);

  o.seed = 8;
  const auto r3 = ev::minimize(p, ev::OptimizerKind::CmaEs, o);
  BOOST_CHECK_CLOSE_FRACTION(r3.x[1], kB, 1e-4);
  BOOST_CHECK(r3.x[0] != r1.x[0] || r3.x[1] != r1.x[1] || r3.evaluations != r1.evaluations);
}

BOOST_AUTO_TEST_CASE(cmaes_reports_generation_limit) {
  const ExpFit fit(kA, kB, kC);
  ev::OptimizerOptions o;
  o.max_iterations = 5;
  o.population = 6;
  const auto r = ev::minimize(makeExpProblem(fit, false), ev::OptimizerKind::CmaEs, o);
  BOOST_CHECK(!r.converged);
  BOOST_CHECK_EQUAL(r.iterations, 5);
  BOOST_CHECK_EQUAL(r.evaluations, 1 + 5 * 6);
  BOOST_CHECK_LE(r.f, r.f0);
}

BOOST_AUTO_TEST_CASE(cmaes_leaves_fixed_parameters_alone) {
  // c = 0.4 fixed by its bounds: CMA-ES searches (a, b) only and returns c untouched.
  const ExpFit fit(kA, kB, kC);
  auto p = makeExpProblem(fit, false);
  p.lower[2] = p.upper[2] = p.x0[2] = kC;
  ev::OptimizerOptions o;
  o.tolerance = 1e-16;
  o.max_iterations = 3000;
  const auto r = ev::minimize(p, ev::OptimizerKind::CmaEs, o);
  BOOST_CHECK(r.converged);
  BOOST_CHECK_EQUAL(r.x[2], kC);
  BOOST_CHECK_CLOSE_FRACTION(r.x[0], kA, 1e-4);
  BOOST_CHECK_CLOSE_FRACTION(r.x[1], kB, 1e-4);
  p.lower[1] = p.upper[1] = p.x0[1] = kB;
  checkInputError([&] { ev::minimize(p, ev::OptimizerKind::CmaEs, o); }, {"1 free parameters"});
  // Ipopt treats a fixed parameter as a constant.
  const auto ri = ev::minimize(p, ev::OptimizerKind::Ipopt, tightOptions());
  BOOST_CHECK(ri.converged);
  BOOST_CHECK_EQUAL(ri.x[1], kB);
  BOOST_CHECK_CLOSE_FRACTION(ri.x[0], kA, 1e-6);
}

// ---- errors ---------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(bad_problems_name_the_field) {
  const ExpFit fit(kA, kB, kC);
  for (auto kind : {ev::OptimizerKind::Ipopt, ev::OptimizerKind::CmaEs}) {
    auto p = makeExpProblem(fit, true);
    p.x0 = {1.0, 0.5};
    checkInputError([&] { ev::minimize(p, kind); }, {"x0", "2 values", "n = 3"});
    p = makeExpProblem(fit, true);
    p.lower[1] = 6.0;
    checkInputError([&] { ev::minimize(p, kind); }, {"'b'", "lower = 6", "upper = 5"});
    p = makeExpProblem(fit, true);
    p.x0[2] = 3.0;
    checkInputError([&] { ev::minimize(p, kind); }, {"'c'", "x0 = 3"});
    p = makeExpProblem(fit, true);
    p.upper.pop_back();
    checkInputError([&] { ev::minimize(p, kind); }, {"upper", "n = 3"});
    p = makeExpProblem(fit, true);
    p.objective = nullptr;
    checkInputError([&] { ev::minimize(p, kind); }, {"objective"});
    p = makeExpProblem(fit, true);
    ev::OptimizerOptions o;
    o.tolerance = 0;
    checkInputError([&] { ev::minimize(p, kind, o); }, {"tolerance = 0"});
  }
  ev::OptimizationProblem one;
  one.n = 1;
  one.x0 = {0.5};
  one.lower = {0};
  one.upper = {1};
  one.objective = [](const std::vector<double>& x) { return (x[0] - 0.25) * (x[0] - 0.25); };
  checkInputError([&] { ev::minimize(one, ev::OptimizerKind::CmaEs); }, {"1 free parameters", "cmaes", "n >= 2"});
  const auto r = ev::minimize(one, ev::OptimizerKind::Ipopt, tightOptions());
  BOOST_CHECK(r.converged);
  BOOST_CHECK(isClose(r.x[0], 0.25, 1e-7, 1e-7));
}

BOOST_AUTO_TEST_CASE(exceptions_from_the_objective_reach_the_caller) {
  const ExpFit fit(kA, kB, kC);
  for (auto kind : {ev::OptimizerKind::Ipopt, ev::OptimizerKind::CmaEs}) {
    for (bool analytic : {true, false}) {
      auto p = makeExpProblem(fit, analytic);
      int calls = 0;
      p.objective = [&](const std::vector<double>& x) {
        if (++calls == 20) throw std::domain_error("simulation fell");
        return fit.f(x);
      };
      BOOST_CHECK_THROW(ev::minimize(p, kind), std::domain_error);
    }
  }
}

// ---- inverse kinematics: planar 2-link chain ----------------------------------------------------------

namespace {

// Hip at the origin of G; thigh T rotated by q1 about z, shank S by q1 + q2. Markers fixed in T and S.
const double kLength_T = 0.45;  // m, hip to knee
const std::vector<Eigen::Vector2d> kMarkers_T = {{0.20, 0.03}, {0.45, -0.02}};
const std::vector<Eigen::Vector2d> kMarkers_S = {{0.15, 0.025}, {0.40, -0.01}};
const double kQ1Min = -0.5, kQ1Max = 2.0;  // rad, hip
const double kQ2Min = -2.4, kQ2Max = 0.0;  // rad, knee (flexion negative)

Eigen::Matrix2d rotation(double q) {
  Eigen::Matrix2d R;
  R << std::cos(q), -std::sin(q), std::sin(q), std::cos(q);
  return R;
}

/// Marker positions p_GM (m, G), thigh markers first.
std::vector<Eigen::Vector2d> calcMarkerPositions(double q1, double q2) {
  std::vector<Eigen::Vector2d> p_GM;
  for (const auto& m : kMarkers_T) p_GM.push_back(rotation(q1) * m);
  const Eigen::Vector2d p_GKnee = rotation(q1) * Eigen::Vector2d(kLength_T, 0);
  for (const auto& m : kMarkers_S) p_GM.push_back(p_GKnee + rotation(q1 + q2) * m);
  return p_GM;
}

/// Bounded least squares ½ Σ |p_GM(q) − p_GM_measured|² with the analytic gradient.
ev::OptimizationProblem makeIkProblem(const std::vector<Eigen::Vector2d>& p_GM_measured, std::vector<double> q0) {
  ev::OptimizationProblem p;
  p.n = 2;
  p.x0 = std::move(q0);
  p.lower = {kQ1Min, kQ2Min};
  p.upper = {kQ1Max, kQ2Max};
  p.names = {"hip_flexion", "knee_flexion"};
  p.objective = [p_GM_measured](const std::vector<double>& q) {
    const auto p_GM = calcMarkerPositions(q[0], q[1]);
    double s = 0;
    for (std::size_t k = 0; k < p_GM.size(); ++k) s += 0.5 * (p_GM[k] - p_GM_measured[k]).squaredNorm();
    return s;
  };
  p.gradient = [p_GM_measured](const std::vector<double>& q, std::vector<double>& g) {
    const auto p_GM = calcMarkerPositions(q[0], q[1]);
    const Eigen::Matrix2d J90 = rotation(M_PI / 2);  // d/dq R(q) = R(q + π/2)
    g.assign(2, 0.0);
    const Eigen::Vector2d p_GKnee = rotation(q[0]) * Eigen::Vector2d(kLength_T, 0);
    for (std::size_t k = 0; k < p_GM.size(); ++k) {
      const Eigen::Vector2d r = p_GM[k] - p_GM_measured[k];
      // Every marker turns about the hip with q1; shank markers also about the knee with q2.
      g[0] += r.dot(J90 * p_GM[k]);
      if (k >= kMarkers_T.size()) g[1] += r.dot(J90 * (p_GM[k] - p_GKnee));
    }
  };
  return p;
}

}  // namespace

BOOST_AUTO_TEST_CASE(ik_returns_the_joint_angles_that_made_the_markers) {
  ev::OptimizerOptions o = tightOptions();
  std::vector<double> q_previous = {0.0, -0.1};
  double worst = 0;
  int worst_frame = -1;
  for (int frame = 0; frame < 50; ++frame) {
    const double s = 2 * M_PI * frame / 50.0;
    const double q1 = 0.6 + 0.9 * std::sin(s), q2 = -1.1 + 0.9 * std::cos(1.3 * s);
    const auto r = ev::minimize(makeIkProblem(calcMarkerPositions(q1, q2), q_previous), ev::OptimizerKind::Ipopt, o);
    BOOST_CHECK_MESSAGE(r.converged, "frame " << frame << ": " << r.message);
    const double err = std::max(std::abs(r.x[0] - q1), std::abs(r.x[1] - q2));
    if (err > worst) {
      worst = err;
      worst_frame = frame;
    }
    q_previous = r.x;
  }
  BOOST_TEST_MESSAGE("IK: worst joint-angle error " << worst << " rad (frame " << worst_frame << ")");
  BOOST_CHECK_LT(worst, 1e-6);
}

BOOST_AUTO_TEST_CASE(ik_beyond_a_joint_limit_returns_the_limit) {
  // Markers of a hyperextended knee (+0.3 rad, limit 0): the knee stops at its limit.
  const auto r = ev::minimize(makeIkProblem(calcMarkerPositions(0.4, 0.3), {0.0, -0.5}), ev::OptimizerKind::Ipopt,
                              tightOptions());
  BOOST_TEST_MESSAGE("IK beyond limit: q = (" << r.x[0] << ", " << r.x[1] << "), " << r.message);
  BOOST_CHECK(r.converged);
  BOOST_CHECK_LE(r.x[1], kQ2Max);
  BOOST_CHECK_SMALL(r.x[1] - kQ2Max, 1e-8);
  BOOST_CHECK_GT(r.f, 1e-6);  // the markers cannot be matched
  // With the knee at 0 the chain is rigid: the best hip angle is the 2-D Procrustes rotation
  // q1 = atan2(Σ m × p, Σ m · p) of the markers at q = 0 (m) onto the measured ones (p).
  const auto m = calcMarkerPositions(0.0, kQ2Max), p = calcMarkerPositions(0.4, 0.3);
  double cross = 0, dot = 0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    cross += m[k].x() * p[k].y() - m[k].y() * p[k].x();
    dot += m[k].dot(p[k]);
  }
  BOOST_CHECK_SMALL(r.x[0] - std::atan2(cross, dot), 1e-7);
}

// ---- KINSOL: fixed points and Floquet multipliers ---------------------------------------------------

namespace {

void checkMultipliers(const std::vector<std::complex<double>>& got, const std::vector<std::complex<double>>& want,
                      double tol) {
  BOOST_REQUIRE_EQUAL(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    BOOST_TEST_MESSAGE("multiplier " << i << ": " << got[i] << " vs " << want[i]);
    BOOST_CHECK_SMALL(std::abs(got[i] - want[i]), tol);
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(kinsol_linear_map_with_known_eigenvalues) {
  // A = V B V⁻¹, B = diag(0.5, −0.3, [[0.8, 0.1], [−0.1, 0.8]]) → eigenvalues 0.5, −0.3, 0.8 ± 0.1i.
  Eigen::Matrix4d B = Eigen::Matrix4d::Zero();
  B(0, 0) = 0.5;
  B(1, 1) = -0.3;
  B(2, 2) = 0.8;
  B(2, 3) = 0.1;
  B(3, 2) = -0.1;
  B(3, 3) = 0.8;
  Eigen::Matrix4d V;
  V << 1.0, 0.3, -0.2, 0.1,  //
      0.2, 1.0, 0.4, -0.3,   //
      -0.1, 0.5, 1.0, 0.2,   //
      0.3, -0.2, 0.1, 1.0;
  const Eigen::Matrix4d A = V * B * V.inverse();
  const Eigen::Vector4d x_star(0.1, -0.2, 0.3, 1.5);
  const ev::StrideMap map = [&](const std::vector<double>& x, std::vector<double>& y) {
    const Eigen::Vector4d d = Eigen::Map<const Eigen::Vector4d>(x.data()) - x_star;
    const Eigen::Vector4d p = A * d + x_star;
    y.assign(p.data(), p.data() + 4);
  };
  const auto r = ev::findFixedPoint(map, {0, 0, 0, 0});
  BOOST_TEST_MESSAGE("linear map: iterations " << r.iterations << ", evaluations " << r.evaluations << ", residual "
                                               << r.residual_inf << ", " << r.message);
  BOOST_CHECK(r.converged);
  for (int i = 0; i < 4; ++i) BOOST_CHECK_SMALL(r.x[i] - x_star(i), 1e-10);
  BOOST_CHECK_LE(r.residual_inf, 1e-10);
  checkMultipliers(r.multipliers, {{0.8, 0.1}, {0.8, -0.1}, {0.5, 0.0}, {-0.3, 0.0}}, 1e-8);
  BOOST_CHECK_CLOSE_FRACTION(r.max_multiplier_magnitude, std::sqrt(0.65), 1e-8);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) BOOST_CHECK_SMALL(r.jacobian[i * 4 + j] - A(i, j), 1e-8);
}

BOOST_AUTO_TEST_CASE(kinsol_finds_an_unstable_fixed_point_of_the_logistic_map) {
  // P(x) = r x (1 − x), r = 3.5: x* = 1 − 1/r, P'(x*) = 2 − r = −1.5 (unstable: plain iteration leaves it).
  const double rate = 3.5;
  const ev::StrideMap map = [&](const std::vector<double>& x, std::vector<double>& y) {
    y = {rate * x[0] * (1 - x[0])};
  };
  double x_iter = 0.7;
  for (int k = 0; k < 30; ++k) x_iter = rate * x_iter * (1 - x_iter);
  BOOST_CHECK_GT(std::abs(x_iter - (1 - 1 / rate)), 1e-3);  // iteration does not find it

  const auto r = ev::findFixedPoint(map, {0.6});
  BOOST_TEST_MESSAGE("logistic: x = " << r.x[0] << ", iterations " << r.iterations << ", " << r.message);
  BOOST_CHECK(r.converged);
  BOOST_CHECK_SMALL(r.x[0] - (1 - 1 / rate), 1e-10);
  checkMultipliers(r.multipliers, {{2 - rate, 0.0}}, 1e-8);
  BOOST_CHECK_CLOSE_FRACTION(r.max_multiplier_magnitude, 1.5, 1e-8);
}

BOOST_AUTO_TEST_CASE(kinsol_rotation_contraction_with_quadratic_terms) {
  // P(x) = x* + ρ R(θ) d + κ (d₀², d₀ d₁), d = x − x*: DP(x*) = ρ R(θ), multipliers ρ e^{±iθ}.
  const double rho = 0.9, theta = 0.7, kappa = 0.8;
  const double xs0 = 0.25, xs1 = -1.2;
  const ev::StrideMap map = [&](const std::vector<double>& x, std::vector<double>& y) {
    const double d0 = x[0] - xs0, d1 = x[1] - xs1;
    y = {xs0 + rho * (std::cos(theta) * d0 - std::sin(theta) * d1) + kappa * d0 * d0,
         xs1 + rho * (std::sin(theta) * d0 + std::cos(theta) * d1) + kappa * d0 * d1};
  };
  const auto r = ev::findFixedPoint(map, {xs0 + 0.3, xs1 - 0.2});
  BOOST_TEST_MESSAGE("rotation-contraction: x = (" << r.x[0] << ", " << r.x[1] << "), iterations " << r.iterations
                                                   << ", evaluations " << r.evaluations << ", " << r.message);
  BOOST_CHECK(r.converged);
  BOOST_CHECK_SMALL(r.x[0] - xs0, 1e-10);
  BOOST_CHECK_SMALL(r.x[1] - xs1, 1e-10);
  checkMultipliers(r.multipliers, {std::polar(rho, theta), std::polar(rho, -theta)}, 1e-8);
  BOOST_CHECK_CLOSE_FRACTION(r.max_multiplier_magnitude, rho, 1e-8);
  BOOST_CHECK_LT(r.iterations, 15);
}

BOOST_AUTO_TEST_CASE(kinsol_reports_a_map_without_fixed_point) {
  // P(x) = x + 1 + 0.5 sin x: F = 1 + 0.5 sin x > 0 everywhere.
  const ev::StrideMap map = [](const std::vector<double>& x, std::vector<double>& y) {
    y = {x[0] + 1 + 0.5 * std::sin(x[0])};
  };
  ev::FixedPointOptions o;
  o.max_iterations = 50;
  const auto r = ev::findFixedPoint(map, {0.0}, o);
  BOOST_TEST_MESSAGE("no fixed point: " << r.message);
  BOOST_CHECK(!r.converged);
  BOOST_CHECK_GE(r.residual_inf, 0.5);
  BOOST_CHECK(!r.message.empty());
}

BOOST_AUTO_TEST_CASE(fixed_point_bad_inputs_and_exceptions) {
  const ev::StrideMap identityish = [](const std::vector<double>& x, std::vector<double>& y) {
    y = x;
    for (auto& v : y) v = 0.5 * v + 1;
  };
  checkInputError([&] { ev::findFixedPoint(identityish, {}); }, {"x0", "empty"});
  checkInputError([&] { ev::findFixedPoint(identityish, {1.0, std::nan("")}); }, {"x0[1]"});
  ev::FixedPointOptions o;
  o.residual_tolerance = -1;
  checkInputError([&] { ev::findFixedPoint(identityish, {1.0}, o); }, {"residual_tolerance = -1"});
  const ev::StrideMap wrong_size = [](const std::vector<double>&, std::vector<double>& y) { y = {1.0, 2.0, 3.0}; };
  checkInputError([&] { ev::findFixedPoint(wrong_size, {1.0, 2.0}); }, {"map wrote 3 values", "n = 2"});
  checkInputError([&] { ev::findFixedPoint(nullptr, {1.0}); }, {"map"});
  int calls = 0;
  const ev::StrideMap falls = [&](const std::vector<double>& x, std::vector<double>& y) {
    if (++calls == 3) throw std::domain_error("walker fell");
    y = {0.5 * x[0] + 1};
  };
  BOOST_CHECK_THROW(ev::findFixedPoint(falls, {5.0}), std::domain_error);
  const auto r = ev::findFixedPoint(identityish, {7.0, -3.0});
  BOOST_CHECK(r.converged);
  BOOST_CHECK_SMALL(r.x[0] - 2.0, 1e-10);
  checkMultipliers(r.multipliers, {{0.5, 0.0}, {0.5, 0.0}}, 1e-8);
}

BOOST_AUTO_TEST_CASE(sorted_eigenvalues) {
  const auto ev2 = ev::calcSortedEigenvalues({0.0, -2.0, 2.0, 0.0}, 2);  // ±2i
  checkMultipliers(ev2, {{0.0, 2.0}, {0.0, -2.0}}, 1e-14);
  checkInputError([] { ev::calcSortedEigenvalues({1.0, 2.0, 3.0}, 2); }, {"3 values", "n² = 4"});
}
