#include "validation/gait_metrics.h"

#include <cmath>
#include <limits>

#include "validation/errors.h"

namespace exoguard::validation {

double calcPearsonR(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  EXOGUARD_VALIDATION_DEMAND(a.size() == b.size() && a.size() > 1);
  const Eigen::ArrayXd da = a.array() - a.mean(), db = b.array() - b.mean();
  const double saa = (da * da).sum(), sbb = (db * db).sum();
  // A curve constant to rounding has no shape to correlate.
  const double tiny = 1e-24 * static_cast<double>(a.size());
  if (saa <= tiny || sbb <= tiny) return std::numeric_limits<double>::quiet_NaN();
  return (da * db).sum() / std::sqrt(saa * sbb);
}

double calcCircularLagPct(double a, double b) {
  double d = std::fmod(a - b, 100.0);
  if (d <= -50.0) d += 100.0;
  if (d > 50.0) d -= 100.0;
  return d;
}

namespace {
double pctOf(Eigen::Index i, Eigen::Index n) { return 100.0 * static_cast<double>(i) / static_cast<double>(n - 1); }
}  // namespace

CurveComparison compareCurves(const Eigen::VectorXd& x_full, const Eigen::VectorXd& m_full,
                              const Eigen::VectorXd& s_full) {
  EXOGUARD_VALIDATION_DEMAND(x_full.size() == m_full.size() && x_full.size() > 3);
  EXOGUARD_VALIDATION_DEMAND(s_full.size() == 0 || s_full.size() == x_full.size());
  // The last point (100 %) is the next heel strike, the phase of 0 %: each phase counts once.
  const Eigen::Index n = x_full.size() - 1;
  const Eigen::VectorXd x = x_full.head(n), m = m_full.head(n);
  CurveComparison c;
  const Eigen::ArrayXd e = (x - m).array();
  c.rmse = std::sqrt(e.square().mean());
  c.mean_offset = e.mean();
  c.rmse_offset_removed = std::sqrt((e - c.mean_offset).square().mean());
  c.pearson_r = calcPearsonR(x, m);
  if (s_full.size()) {
    const Eigen::ArrayXd s = s_full.head(n).array();
    const Eigen::ArrayXd ae = e.abs();
    // A relative slack of 1e-12 keeps points on the band's edge inside despite rounding.
    c.fraction_within_1sd = (ae <= s * (1 + 1e-12)).cast<double>().mean();
    c.fraction_within_2sd = (ae <= 2 * s * (1 + 1e-12)).cast<double>().mean();
  } else {
    c.fraction_within_1sd = c.fraction_within_2sd = std::numeric_limits<double>::quiet_NaN();
  }
  Eigen::Index imax, imin, rmax, rmin;
  c.range = x.maxCoeff(&imax) - x.minCoeff(&imin);
  c.range_reference = m.maxCoeff(&rmax) - m.minCoeff(&rmin);
  const Eigen::Index np = x_full.size();
  c.peak_max_pct = pctOf(imax, np);
  c.peak_min_pct = pctOf(imin, np);
  c.peak_max_pct_reference = pctOf(rmax, np);
  c.peak_min_pct_reference = pctOf(rmin, np);
  c.peak_max_lag_pct = calcCircularLagPct(c.peak_max_pct, c.peak_max_pct_reference);
  c.peak_min_lag_pct = calcCircularLagPct(c.peak_min_pct, c.peak_min_pct_reference);
  return c;
}

const char* getLoopDirectionName(LoopDirection d) {
  switch (d) {
    case LoopDirection::CounterClockwise: return "counter-clockwise";
    case LoopDirection::Clockwise: return "clockwise";
    case LoopDirection::Degenerate: return "degenerate";
  }
  return "degenerate";
}

HipLoop calcHipLoop(const Eigen::VectorXd& angle, const Eigen::VectorXd& moment) {
  EXOGUARD_VALIDATION_DEMAND(angle.size() == moment.size() && angle.size() > 2);
  HipLoop h;
  // The last point (100 %) is the phase of 0 %: the polygon is points 0 .. n-2, closed back to 0.
  const Eigen::Index n = angle.size() - 1;
  h.angle_range = angle.head(n).maxCoeff() - angle.head(n).minCoeff();
  h.moment_range = moment.head(n).maxCoeff() - moment.head(n).minCoeff();
  double w = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index j = (i + 1) % n;
    w += 0.5 * (moment(i) + moment(j)) * (angle(j) - angle(i));
  }
  h.net_work = w;
  h.direction = std::abs(w) < 1e-9 ? LoopDirection::Degenerate
                : w > 0            ? LoopDirection::CounterClockwise
                                   : LoopDirection::Clockwise;
  return h;
}

}  // namespace exoguard::validation
