// Unit tests of gait-event detection, stride segmentation and time normalisation
// (validation/gait_events.h) on synthetic contact signals with known event times.
// Does not prove: that the default thresholds suit every contact model (a property of the data).
#define BOOST_TEST_MODULE validation_gait_events
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "validation/errors.h"
#include "validation/gait_events.h"

namespace ev = exoguard::validation;

namespace {

ev::GaitTrial makeTrial(double rate, double duration, double mass = 80) {
  ev::GaitTrial t;
  t.name = "synthetic";
  t.body_mass = mass;
  const int n = static_cast<int>(std::lround(duration * rate)) + 1;
  t.time = Eigen::VectorXd::LinSpaced(n, 0.0, (n - 1) / rate);
  return t;
}

}  // namespace

BOOST_AUTO_TEST_CASE(contact_flags_give_events_at_the_first_sample_of_each_phase) {
  ev::GaitTrial t = makeTrial(100, 5.0);
  const int n = t.getNumSamples();
  // Right foot: contact on [0.30, 0.92) + k (stride 1.0 s, stance 62 %).
  Eigen::VectorXd c(n);
  for (int i = 0; i < n; ++i) {
    const int ph = ((i - 30) % 100 + 100) % 100;  // samples since the last heel strike
    c(i) = ph < 62 ? 1.0 : 0.0;
  }
  t.updFoot(ev::Side::Right).contact = c;
  const ev::FootEvents e = ev::detectFootEvents(t, ev::Side::Right);
  BOOST_TEST(static_cast<int>(e.source) == static_cast<int>(ev::ContactSource::Flag));
  BOOST_TEST_REQUIRE(e.heel_strike.size() == 5u);  // 0.3, 1.3, 2.3, 3.3, 4.3
  BOOST_TEST_REQUIRE(e.toe_off.size() == 5u);      // 0.92, ..., 4.92
  for (int k = 0; k < 5; ++k) {
    BOOST_TEST(e.heel_strike[k] == 0.30 + k, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(e.toe_off[k] == 0.92 + k, boost::test_tools::tolerance(1e-9));
  }
  const auto strides = ev::segmentStrides(e, ev::Side::Right);
  BOOST_TEST_REQUIRE(strides.size() == 4u);
  BOOST_TEST(strides[0].getDuration() == 1.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(strides[0].getStancePercent() == 62.0, boost::test_tools::tolerance(1e-7));
}

BOOST_AUTO_TEST_CASE(force_hysteresis_interpolates_threshold_crossings) {
  // Vertical GRF: a trapezoid per stride, ramps of 0.1 s from 0 to 1.2 BW: contact starts where F
  // crosses 5 % BW (0.1 s * 0.05/1.2 after the ramp begins) and ends where it falls below 3 %.
  const double mass = 80, bw = mass * 9.81;
  ev::GaitTrial t = makeTrial(1000, 3.0, mass);
  const int n = t.getNumSamples();
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, n);
  for (int i = 0; i < n; ++i) {
    const double ph = (((i - 200) % 1000 + 1000) % 1000) / 1000.0;  // ramp up on [0, 0.1], flat to 0.5, down to 0.6
    double y = 0;
    if (ph < 0.1) y = ph / 0.1;
    else if (ph < 0.5) y = 1;
    else if (ph < 0.6) y = (0.6 - ph) / 0.1;
    f(1, i) = 1.2 * bw * y;
  }
  // Flicker: a 3 ms spike in flight must not create a contact.
  for (int i = 0; i < n; ++i)
    if (i > 1000 && i < 1003) f(1, i) = 0.2 * bw;
  t.updFoot(ev::Side::Left).F_GFoot = f;
  const ev::FootEvents e = ev::detectFootEvents(t, ev::Side::Left);
  BOOST_TEST(static_cast<int>(e.source) == static_cast<int>(ev::ContactSource::Force));
  BOOST_TEST_REQUIRE(e.heel_strike.size() == 3u);
  BOOST_TEST_REQUIRE(e.toe_off.size() == 3u);
  const double t_on = 0.1 * 0.05 / 1.2, t_off = 0.6 - 0.1 * 0.03 / 1.2;
  for (int k = 0; k < 3; ++k) {
    BOOST_TEST(e.heel_strike[k] == 0.2 + k + t_on, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(e.toe_off[k] == 0.2 + k + t_off, boost::test_tools::tolerance(1e-6));
  }
}

BOOST_AUTO_TEST_CASE(a_foot_that_lifts_and_lands_again_without_swinging_has_not_stepped) {
  // Contact flags per 1.0 s stride from 0.3 s: stance to 0.85, a 0.1 s lift (a pre-swing stutter),
  // contact again to 0.92, swing to the next heel strike. And a 0.03 s brush of the ground in
  // mid-swing of the last stride, which must not fill the swing either.
  ev::GaitTrial t = makeTrial(1000, 4.0);
  const int n = t.getNumSamples();
  Eigen::VectorXd c(n);
  for (int i = 0; i < n; ++i) {
    const int ph = ((i - 300) % 1000 + 1000) % 1000;
    c(i) = (ph < 550 || (ph >= 650 && ph < 720)) ? 1.0 : 0.0;
    if (i >= 3100 && i < 3130) c(i) = 1.0;
  }
  t.updFoot(ev::Side::Right).contact = c;
  const ev::FootEvents e = ev::detectFootEvents(t, ev::Side::Right);
  BOOST_TEST_REQUIRE(e.heel_strike.size() == 4u);  // 0.3, 1.3, 2.3, 3.3
  BOOST_TEST_REQUIRE(e.toe_off.size() == 4u);      // 0.02 (the record starts in pre-swing), ..., 3.02
  for (int k = 0; k < 4; ++k) {
    BOOST_TEST(e.heel_strike[k] == 0.3 + k, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(e.toe_off[k] == 0.02 + k, boost::test_tools::tolerance(1e-9));
  }
  BOOST_TEST(ev::segmentStrides(e, ev::Side::Right).size() == 3u);

  // With the lift counted as a swing (the rule off), every stride has two heel strikes.
  ev::GaitEventOptions off;
  off.min_swing_duration = off.min_phase_duration;
  const ev::FootEvents e_off = ev::detectFootEvents(t, ev::Side::Right, off);
  BOOST_TEST(e_off.heel_strike.size() == 8u);
  ev::GaitEventOptions bad;
  bad.min_swing_duration = 0.01;
  BOOST_CHECK_THROW(ev::detectFootEvents(t, ev::Side::Right, bad), ev::InputError);
}

BOOST_AUTO_TEST_CASE(foot_height_is_the_last_resort) {
  ev::GaitTrial t = makeTrial(100, 2.0);
  const int n = t.getNumSamples();
  Eigen::Matrix3Xd heel = Eigen::Matrix3Xd::Zero(3, n);
  for (int i = 0; i < n; ++i) heel(1, i) = (i > 50 && i < 90) ? 0.10 : 0.0;  // flight between 0.50 and 0.90 s
  t.updFoot(ev::Side::Left).p_GHeel = heel;
  const ev::FootEvents e = ev::detectFootEvents(t, ev::Side::Left);
  BOOST_TEST(static_cast<int>(e.source) == static_cast<int>(ev::ContactSource::FootHeight));
  BOOST_TEST_REQUIRE(e.toe_off.size() == 1u);
  BOOST_TEST_REQUIRE(e.heel_strike.size() == 1u);
  // Crossings of 0.02 m interpolated on the 0 -> 0.1 m jumps: 20 % of the sample interval after 0.50 / before 0.90.
  BOOST_TEST(e.toe_off[0] == 0.502, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(e.heel_strike[0] == 0.898, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(normalisation_of_a_linear_signal_is_exact_and_mean_sd_over_strides) {
  ev::GaitTrial t = makeTrial(100, 4.0);
  const int n = t.getNumSamples();
  Eigen::VectorXd c(n), hip(n);
  for (int i = 0; i < n; ++i) {
    const int k = ((i - 50) % 100 + 100) % 100;  // samples since the last heel strike (0.5 + j s)
    c(i) = k < 60 ? 1.0 : 0.0;
    const int stride = (i - 50 + 100) / 100 - 1;
    hip(i) = k / 100.0 + 0.1 * stride;  // a ramp per stride, offset by 0.1 rad more each stride
  }
  t.updFoot(ev::Side::Right).contact = c;
  t.q["hip_flexion_r"] = hip;
  const ev::GaitCycleAnalysis a = ev::analyzeGaitCycles(t);
  const ev::LegCycles& leg = a.getLeg(ev::Side::Right);
  BOOST_TEST_REQUIRE(leg.strides.size() == 3u);  // HS at 0.5, 1.5, 2.5, 3.5
  const ev::CycleCurve& hc = leg.curves.at("hip_flexion");
  BOOST_TEST(hc.num_strides == 3);
  // At k % the strides read k/100 + {0, 0.1, 0.2} (the 100 % point is the next stride's start, k/100 = 0).
  for (int k = 0; k < 100; ++k) {
    BOOST_TEST(hc.mean(k) == k / 100.0 + 0.1, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(hc.sd(k) == 0.1, boost::test_tools::tolerance(1e-9));
  }
  BOOST_TEST(leg.per_stride.size() == 3u);
  BOOST_TEST(leg.per_stride[2].at("hip_flexion")(50) == 0.5 + 0.2, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(a.getLeg(ev::Side::Left).strides.empty());
}

BOOST_AUTO_TEST_CASE(strides_need_one_toe_off_and_a_plausible_duration) {
  ev::FootEvents e;
  e.heel_strike = {0.0, 1.0, 2.0, 2.1, 6.0};
  e.toe_off = {0.6, 1.6, 2.05, 3.0};
  const auto s = ev::segmentStrides(e, ev::Side::Left);
  // [0,1] ok; [1,2] ok; [2,2.1] too short; [2.1,6] too long.
  BOOST_TEST_REQUIRE(s.size() == 2u);
  BOOST_TEST(s[1].t_heel_strike == 1.0);
  BOOST_TEST(s[1].t_toe_off == 1.6);
  ev::FootEvents two_toe_offs;
  two_toe_offs.heel_strike = {0.0, 1.0};
  two_toe_offs.toe_off = {0.3, 0.6};
  BOOST_TEST(ev::segmentStrides(two_toe_offs, ev::Side::Left).empty());
}

BOOST_AUTO_TEST_CASE(bad_event_options_name_the_field_and_value) {
  ev::GaitEventOptions o;
  o.force_off = 0.2;  // above force_on
  try {
    ev::segmentStrides({}, ev::Side::Left, o);
    BOOST_FAIL("expected an InputError");
  } catch (const ev::InputError& e) {
    const std::string m = e.what();
    BOOST_TEST(m.find("force_off") != std::string::npos);
    BOOST_TEST(m.find("0.2") != std::string::npos);
  }
}
