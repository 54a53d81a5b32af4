#pragma once
/// @file gait_metrics.h
/// Comparisons of a cycle curve with a reference curve, and the hip torque loop.
/// All functions take 101-point curves (0..100 % of the stride, heel strike at 0 %) in SI units.
/// The last point (100 %) is the next heel strike, the same phase as 0 %, so the metrics use the
/// points 0..99 % and each phase counts once (Winter's own 0 % and 100 % rows differ slightly: his
/// ensemble is not exactly periodic).

#include <Eigen/Core>

#include <string>

namespace exoguard::validation {

/// Agreement of a simulated cycle curve x with a reference mean m (and SD s, if any).
struct CurveComparison {
  double rmse = 0;                  ///< sqrt(mean((x - m)^2)), unit of the curves
  double mean_offset = 0;           ///< mean(x - m)
  double rmse_offset_removed = 0;   ///< RMSE of (x - m - mean_offset): shape error without a constant offset
  double pearson_r = 0;             ///< Pearson correlation of x and m (NaN if either is constant)
  double fraction_within_1sd = 0;   ///< share of the 101 points with |x - m| <= s (NaN without SD)
  double fraction_within_2sd = 0;   ///< same for 2 s
  double range = 0;                 ///< max x - min x (range of motion for angles)
  double range_reference = 0;       ///< max m - min m
  double peak_max_pct = 0;          ///< % of the cycle where x is largest
  double peak_max_pct_reference = 0;
  double peak_min_pct = 0;          ///< % of the cycle where x is smallest
  double peak_min_pct_reference = 0;
  double peak_max_lag_pct = 0;      ///< circular difference peak_max_pct - reference, in (-50, 50]
  double peak_min_lag_pct = 0;
};

/// @pre x, m (and s if non-empty) have the same number (> 3) of points, the last one at 100 %.
/// s may be empty (no band fractions: NaN).
CurveComparison compareCurves(const Eigen::VectorXd& x, const Eigen::VectorXd& m, const Eigen::VectorXd& s);

/// Pearson correlation coefficient; NaN if either vector is constant.
double calcPearsonR(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

/// Circular difference a - b of two cycle positions in %, mapped to (-50, 50].
double calcCircularLagPct(double a_pct, double b_pct);

/// Direction in which the hip loop is travelled, in the plane of Winter's loop figure:
/// x = hip flexion angle (flexion +), y = hip EXTENSOR moment (Winter's sign, = minus the model's
/// generalized force).
enum class LoopDirection { CounterClockwise, Clockwise, Degenerate };
const char* getLoopDirectionName(LoopDirection d);

/// Hip moment against hip angle over one cycle.
struct HipLoop {
  double angle_range = 0;   ///< rad, max - min of the hip flexion angle
  double moment_range = 0;  ///< N·m/kg, max - min of the moment
  /// Net work of the hip moment on the joint over the cycle per kg, W = ∮ τ dθ (J/kg), τ the model's
  /// generalized force (flexor +). Equals the signed (counter-clockwise +) area of the loop in
  /// Winter's plane (θ, −τ): W > 0 means the loop runs counter-clockwise there and the hip generates
  /// net energy. Trapezoidal rule over the closed polygon of the points 0..99 %.
  double net_work = 0;
  LoopDirection direction = LoopDirection::Degenerate;  ///< sign of net_work (|W| < 1e-9 J/kg: degenerate)
};

/// @param angle hip flexion angle (rad), 101 points. @param moment generalized force per kg (N·m/kg,
/// flexor +, the model's sign), 101 points; the last (100 %) repeats the phase of the first.
HipLoop calcHipLoop(const Eigen::VectorXd& angle, const Eigen::VectorXd& moment);

}  // namespace exoguard::validation
