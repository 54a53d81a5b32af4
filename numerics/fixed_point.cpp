#include "numerics/fixed_point.h"

#include <Eigen/Dense>
#include <fmt/format.h>
#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "config/input_error.h"

namespace exoguard::validation {

namespace {

/// What the KINSOL callbacks share: the map, its evaluation count, the first exception it threw
/// (rethrown after KINSol returns: KINSOL is C and cannot unwind), and KINSOL's messages.
struct MapContext {
  const StrideMap* map = nullptr;
  int n = 0;
  int evaluations = 0;
  std::vector<double> x, y;
  std::exception_ptr error;
  std::string messages;
  bool verbose = false;

  void evaluate(const std::vector<double>& in, std::vector<double>& out) {
    out.assign(n, 0.0);
    ++evaluations;
    (*map)(in, out);
    if (static_cast<int>(out.size()) != n)
      throw InputError(fmt::format("fixed point: the map wrote {} values: expected n = {} (the size of x0)",
                                   out.size(), n));
  }
};

int residualFunction(N_Vector u, N_Vector f, void* user_data) {
  auto& c = *static_cast<MapContext*>(user_data);
  if (c.error) return -1;
  try {
    const double* pu = N_VGetArrayPointer(u);
    c.x.assign(pu, pu + c.n);
    c.evaluate(c.x, c.y);
    double* pf = N_VGetArrayPointer(f);
    for (int i = 0; i < c.n; ++i) {
      pf[i] = c.y[i] - c.x[i];
      // A non-finite value is recoverable for KINSOL's line search (it shortens the step).
      if (!std::isfinite(pf[i])) return 1;
    }
    return 0;
  } catch (...) {
    c.error = std::current_exception();
    return -1;  // unrecoverable: KINSol returns at once
  }
}

void errorHandler(int error_code, const char* module, const char* function, char* msg, void* user_data) {
  auto& c = *static_cast<MapContext*>(user_data);
  const std::string line = fmt::format("[{} {} {}] {}", module ? module : "", function ? function : "", error_code,
                                       msg ? msg : "");
  if (c.verbose) std::fprintf(stderr, "%s\n", line.c_str());
  if (!c.messages.empty()) c.messages += "; ";
  c.messages += line;
}

/// Owns the SUNDIALS objects of one solve.
struct KinsolHandles {
  SUNContext ctx = nullptr;
  N_Vector u = nullptr, scale = nullptr;
  SUNMatrix J = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  ~KinsolHandles() {
    if (mem) KINFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (J) SUNMatDestroy(J);
    if (scale) N_VDestroy(scale);
    if (u) N_VDestroy(u);
    if (ctx) SUNContext_Free(&ctx);
  }
};

void demand(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(fmt::format("fixed point: {} failed with flag {}", call, flag));
}
template <class T>
T* demandPointer(T* p, const char* call) {
  if (!p) throw std::runtime_error(fmt::format("fixed point: {} returned null", call));
  return p;
}

void checkInputs(const std::vector<double>& x0, const FixedPointOptions& o) {
  if (x0.empty()) throw InputError("fixed point: x0 is empty: expected the n >= 1 values of the start state");
  for (std::size_t i = 0; i < x0.size(); ++i)
    if (!std::isfinite(x0[i])) throw InputError(fmt::format("fixed point: x0[{}] = {}: expected a finite number", i, x0[i]));
  if (!(o.residual_tolerance > 0 && std::isfinite(o.residual_tolerance)))
    throw InputError(fmt::format("fixed point: residual_tolerance = {}: expected a finite value > 0", o.residual_tolerance));
  if (!(o.step_tolerance > 0 && std::isfinite(o.step_tolerance)))
    throw InputError(fmt::format("fixed point: step_tolerance = {}: expected a finite value > 0", o.step_tolerance));
  if (o.max_iterations < 1)
    throw InputError(fmt::format("fixed point: max_iterations = {}: expected >= 1", o.max_iterations));
  if (o.jacobian_update_interval < 1)
    throw InputError(fmt::format("fixed point: jacobian_update_interval = {}: expected >= 1", o.jacobian_update_interval));
  if (!(o.jacobian_relative_step > 0 && o.jacobian_relative_step < 1))
    throw InputError(fmt::format("fixed point: jacobian_relative_step = {}: expected a value in (0, 1)",
                                 o.jacobian_relative_step));
}

std::string describeKinsolFlag(int flag) {
  switch (flag) {
    case KIN_SUCCESS: return "kinsol: residual below tolerance";
    case KIN_INITIAL_GUESS_OK: return "kinsol: the initial guess already satisfies the tolerance";
    case KIN_STEP_LT_STPTOL: return "kinsol: Newton step below the step tolerance";
    default: {
      const char* name = KINGetReturnFlagName(flag);
      std::string s = fmt::format("kinsol: failed ({})", name ? name : std::to_string(flag));
      return s;
    }
  }
}

}  // namespace

std::vector<std::complex<double>> calcSortedEigenvalues(const std::vector<double>& a, int n) {
  if (n < 1 || static_cast<int>(a.size()) != n * n)
    throw InputError(fmt::format("eigenvalues: matrix has {} values: expected n² = {}", a.size(), n * n));
  Eigen::MatrixXd m(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m(i, j) = a[i * n + j];
  Eigen::EigenSolver<Eigen::MatrixXd> solver(m, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) throw std::runtime_error("eigenvalues: Eigen::EigenSolver did not converge");
  std::vector<std::complex<double>> ev(n);
  for (int i = 0; i < n; ++i) ev[i] = solver.eigenvalues()[i];
  std::sort(ev.begin(), ev.end(), [](const std::complex<double>& p, const std::complex<double>& q) {
    if (std::abs(p) != std::abs(q)) return std::abs(p) > std::abs(q);
    if (p.real() != q.real()) return p.real() > q.real();
    return p.imag() > q.imag();
  });
  return ev;
}

FixedPointResult findFixedPoint(const StrideMap& map, const std::vector<double>& x0, const FixedPointOptions& o) {
  if (!map) throw InputError("fixed point: map is empty: expected a function");
  checkInputs(x0, o);
  const int n = static_cast<int>(x0.size());

  MapContext c;
  c.map = &map;
  c.n = n;
  c.verbose = o.verbose;

  KinsolHandles h;
  demand(SUNContext_Create(nullptr, &h.ctx), "SUNContext_Create");
  h.u = demandPointer(N_VNew_Serial(n, h.ctx), "N_VNew_Serial");
  h.scale = demandPointer(N_VNew_Serial(n, h.ctx), "N_VNew_Serial");
  std::copy(x0.begin(), x0.end(), N_VGetArrayPointer(h.u));
  N_VConst(1.0, h.scale);
  h.mem = demandPointer(KINCreate(h.ctx), "KINCreate");
  demand(KINSetErrHandlerFn(h.mem, errorHandler, &c), "KINSetErrHandlerFn");
  demand(KINInit(h.mem, residualFunction, h.u), "KINInit");
  demand(KINSetUserData(h.mem, &c), "KINSetUserData");
  h.J = demandPointer(SUNDenseMatrix(n, n, h.ctx), "SUNDenseMatrix");
  h.LS = demandPointer(SUNLinSol_Dense(h.u, h.J, h.ctx), "SUNLinSol_Dense");
  demand(KINSetLinearSolver(h.mem, h.LS, h.J), "KINSetLinearSolver");
  demand(KINSetFuncNormTol(h.mem, o.residual_tolerance), "KINSetFuncNormTol");
  demand(KINSetScaledStepTol(h.mem, o.step_tolerance), "KINSetScaledStepTol");
  demand(KINSetNumMaxIters(h.mem, o.max_iterations), "KINSetNumMaxIters");
  demand(KINSetMaxSetupCalls(h.mem, o.jacobian_update_interval), "KINSetMaxSetupCalls");

  const int flag = KINSol(h.mem, h.u, KIN_LINESEARCH, h.scale, h.scale);
  if (c.error) std::rethrow_exception(c.error);

  FixedPointResult r;
  long iterations = 0;
  KINGetNumNonlinSolvIters(h.mem, &iterations);
  r.iterations = static_cast<int>(iterations);
  const double* pu = N_VGetArrayPointer(h.u);
  r.x.assign(pu, pu + n);

  std::vector<double> y;
  c.evaluate(r.x, y);
  r.residual_inf = 0;
  for (int i = 0; i < n; ++i) r.residual_inf = std::max(r.residual_inf, std::abs(y[i] - r.x[i]));
  r.converged = flag >= 0 && r.residual_inf <= o.residual_tolerance;
  r.message = describeKinsolFlag(flag);
  if (flag >= 0 && !r.converged)
    r.message += fmt::format(", but residual {:.3g} > residual_tolerance {:.3g}", r.residual_inf, o.residual_tolerance);
  if (!c.messages.empty()) r.message += " — " + c.messages;

  // DP(x*) by central differences, column by column.
  r.jacobian.assign(static_cast<std::size_t>(n) * n, 0.0);
  std::vector<double> xs = r.x, yp, ym;
  for (int j = 0; j < n; ++j) {
    const double hj = o.jacobian_relative_step * std::max(1.0, std::abs(r.x[j]));
    const double xp = r.x[j] + hj, xm = r.x[j] - hj;
    xs[j] = xp;
    c.evaluate(xs, yp);
    xs[j] = xm;
    c.evaluate(xs, ym);
    xs[j] = r.x[j];
    for (int i = 0; i < n; ++i) r.jacobian[i * n + j] = (yp[i] - ym[i]) / (xp - xm);
  }
  for (double v : r.jacobian)
    if (!std::isfinite(v)) throw std::runtime_error("fixed point: the map's Jacobian at x* is not finite");
  r.multipliers = calcSortedEigenvalues(r.jacobian, n);
  r.max_multiplier_magnitude = std::abs(r.multipliers.front());
  r.evaluations = c.evaluations;
  return r;
}

}  // namespace exoguard::validation
