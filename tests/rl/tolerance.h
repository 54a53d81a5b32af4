// Tolerances of the learning tests: relative plus absolute error, scaled by magnitude
// (after Simbody's numericallyEqual). Set EXOGUARD_TOL_VERBOSE=1 to print every residual.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace exoguard::learning::test {

/// |a − b| ≤ abs + rel · max(|a|, |b|).
inline bool isClose(double a, double b, double rel, double abs, const std::string& what = {}) {
  const double err = std::abs(a - b);
  const double bound = abs + rel * std::max(std::abs(a), std::abs(b));
  static const bool verbose = std::getenv("EXOGUARD_TOL_VERBOSE") != nullptr;
  if (verbose || !(err <= bound))
    std::printf("%s%s: %.17g vs %.17g, |diff| %.3g, bound %.3g\n", err <= bound ? "" : "FAIL ",
                what.c_str(), a, b, err, bound);
  return err <= bound;
}

/// Central differences with step h have truncation error O(h² f''') and rounding error
/// O(ε f / h); with h = 1e-6 in double both are below ~1e-9 for the O(1) functions tested here,
/// so 1e-6 relative + 1e-8 absolute leaves a margin of 100 and still catches any wrong term.
constexpr double kFdStep = 1e-6;
constexpr double kFdRel = 1e-6;
constexpr double kFdAbs = 1e-8;

}  // namespace exoguard::learning::test
