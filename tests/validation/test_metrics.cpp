// Unit tests of the curve comparison and hip-loop metrics (validation/gait_metrics.h) against closed
// forms: sinusoids (correlation cos(2*pi*shift), RMSE of an offset), an ellipse (area pi a b, direction).
// Does not prove: agreement with any published data (see test_winter_suites.cpp).
#define BOOST_TEST_MODULE validation_metrics
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "validation/gait_events.h"
#include "validation/gait_metrics.h"
#include "validation/winter_reference.h"

namespace ev = exoguard::validation;
namespace tt = boost::test_tools;

namespace {
Eigen::VectorXd sinusoid(double amplitude, double offset, double shift_pct) {
  Eigen::VectorXd x(ev::kCyclePoints);
  for (int k = 0; k < ev::kCyclePoints; ++k) x(k) = offset + amplitude * std::sin(2 * M_PI * (k - shift_pct) / 100.0);
  return x;
}
}  // namespace

BOOST_AUTO_TEST_CASE(identical_curves_have_zero_error_and_unit_correlation) {
  const Eigen::VectorXd m = sinusoid(0.3, 0.1, 0);
  const Eigen::VectorXd sd = Eigen::VectorXd::Constant(ev::kCyclePoints, 0.05);
  const ev::CurveComparison c = ev::compareCurves(m, m, sd);
  BOOST_TEST(c.rmse == 0.0);
  BOOST_TEST(c.rmse_offset_removed == 0.0);
  BOOST_TEST(c.pearson_r == 1.0, tt::tolerance(1e-12));
  BOOST_TEST(c.fraction_within_1sd == 1.0);
  BOOST_TEST(c.range == c.range_reference);
  BOOST_TEST(c.peak_max_lag_pct == 0.0);
  BOOST_TEST(c.peak_max_pct == 25.0);
  BOOST_TEST(c.peak_min_pct == 75.0);
}

BOOST_AUTO_TEST_CASE(an_offset_is_removed_and_a_shift_lowers_r_as_the_cosine) {
  const Eigen::VectorXd m = sinusoid(1.0, 0.0, 0);
  const Eigen::VectorXd sd = Eigen::VectorXd::Constant(ev::kCyclePoints, 0.5);
  const ev::CurveComparison off = ev::compareCurves(sinusoid(1.0, 0.7, 0), m, sd);
  BOOST_TEST(off.rmse == 0.7, tt::tolerance(1e-12));
  BOOST_TEST(off.mean_offset == 0.7, tt::tolerance(1e-12));
  BOOST_TEST(off.rmse_offset_removed < 1e-12);
  BOOST_TEST(off.fraction_within_1sd == 0.0);  // 0.7 > 0.5 everywhere
  BOOST_TEST(off.fraction_within_2sd == 1.0);
  const ev::CurveComparison sh = ev::compareCurves(sinusoid(1.0, 0.0, 10), m, sd);
  // Over the 100 distinct phases (discrete orthogonality) r is exactly cos(36 deg).
  BOOST_TEST(sh.pearson_r == std::cos(2 * M_PI * 0.1), tt::tolerance(1e-12));
  BOOST_TEST(sh.peak_max_lag_pct == 10.0);
  BOOST_TEST(sh.peak_min_lag_pct == 10.0);
}

BOOST_AUTO_TEST_CASE(circular_lag_wraps_around_the_cycle) {
  BOOST_TEST(ev::calcCircularLagPct(95, 5) == -10.0);
  BOOST_TEST(ev::calcCircularLagPct(5, 95) == 10.0);
  BOOST_TEST(ev::calcCircularLagPct(60, 10) == 50.0);
  BOOST_TEST(ev::calcCircularLagPct(10, 60) == 50.0);
}

BOOST_AUTO_TEST_CASE(constant_curve_has_no_correlation) {
  const Eigen::VectorXd c = Eigen::VectorXd::Constant(ev::kCyclePoints, 0.2);
  BOOST_TEST(std::isnan(ev::calcPearsonR(c, sinusoid(1, 0, 0))));
}

BOOST_AUTO_TEST_CASE(hip_loop_of_an_ellipse_has_area_pi_a_b_and_its_direction) {
  // theta = a cos(phi), tau = b sin(phi): the loop (theta, -tau) in Winter's plane runs clockwise and
  // W = closed integral of tau d(theta) = -pi a b.
  const double a = 0.4, b = 0.5;
  const int n = 2000;  // fine polygon: the trapezoid rule converges as 1/n^2
  Eigen::VectorXd th(n + 1), tau(n + 1);
  for (int k = 0; k <= n; ++k) {
    const double phi = 2 * M_PI * k / n;
    th(k) = a * std::cos(phi);
    tau(k) = b * std::sin(phi);
  }
  const ev::HipLoop h = ev::calcHipLoop(th, tau);
  BOOST_TEST(h.net_work == -M_PI * a * b, tt::tolerance(1e-5));
  BOOST_TEST(static_cast<int>(h.direction) == static_cast<int>(ev::LoopDirection::Clockwise));
  BOOST_TEST(h.angle_range == 2 * a, tt::tolerance(1e-9));
  BOOST_TEST(h.moment_range == 2 * b, tt::tolerance(1e-9));
  const ev::HipLoop r = ev::calcHipLoop(th, -tau);
  BOOST_TEST(r.net_work == M_PI * a * b, tt::tolerance(1e-5));
  BOOST_TEST(static_cast<int>(r.direction) == static_cast<int>(ev::LoopDirection::CounterClockwise));
  // A loop that retraces itself encloses nothing.
  const ev::HipLoop d = ev::calcHipLoop(th, th * 0.3);
  BOOST_TEST(static_cast<int>(d.direction) == static_cast<int>(ev::LoopDirection::Degenerate));
}

BOOST_AUTO_TEST_CASE(shift_cycle_moves_a_periodic_curve) {
  const Eigen::VectorXd x = sinusoid(1.0, 0.0, 0);
  const Eigen::VectorXd y = ev::shiftCycle(x, 10.0);
  for (int k = 0; k < ev::kCyclePoints; ++k) BOOST_TEST(std::abs(y(k) - std::sin(2 * M_PI * (k - 10) / 100.0)) < 1e-12);
  const Eigen::VectorXd half = ev::shiftCycle(ev::shiftCycle(x, 50.0), 50.0);
  BOOST_TEST((half - x).cwiseAbs().maxCoeff() < 1e-12);
}
