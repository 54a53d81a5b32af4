// Unit tests of the foot-placement references (validation/foot_placement.h): the least-squares fit
// recovers known coefficients from synthetic data, exactly without noise and within its standard
// errors with noise; steps extracted from a synthetic trial give back the geometry they were built
// from; predictions of steps that obey a model have zero error; the JSON form round-trips.
// Does not prove: that Moore's fit applies to the simulated walker (see the report's notes).
#define BOOST_TEST_MODULE validation_foot_placement
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "test_paths.h"
#include "validation/errors.h"
#include "validation/foot_placement.h"
#include "validation/gait_suites.h"

#include <fstream>
#include <map>
#include <sstream>

namespace ev = exoguard::validation;
namespace tt = boost::test_tools;

namespace {

// N steps whose states are random around a mean and whose landings follow known gains.
std::vector<ev::Step> makeSteps(int n_per_leg, double noise_sd, std::mt19937_64& rng, const Eigen::Vector4d& kx_l,
                                const Eigen::Vector4d& kz_l, const Eigen::Vector2d& hof_b) {
  std::normal_distribution<double> g(0.0, 1.0);
  const Eigen::Vector4d s_mean(0.12, 0.10, 0.8, 0.02), s_sd(0.02, 0.015, 0.05, 0.04);
  std::vector<ev::Step> steps;
  for (ev::Side side : ev::kSides) {
    const double sign = side == ev::Side::Left ? 1.0 : -1.0;  // mirror for the right stance leg
    for (int i = 0; i < n_per_leg; ++i) {
      ev::Step s;
      s.stance = side;
      s.t_landing = i + (side == ev::Side::Left ? 0.0 : 0.5);
      for (int k = 0; k < 4; ++k) s.state_mid(k) = s_mean(k) + s_sd(k) * g(rng);
      s.state_mid(1) *= sign;
      const Eigen::Vector4d ds = s.state_mid - Eigen::Vector4d(s_mean(0), sign * s_mean(1), s_mean(2), s_mean(3));
      s.foot.x() = 0.55 + kx_l.dot(ds) + noise_sd * g(rng);
      s.foot.y() = sign * 0.2 + kz_l.dot(ds) + noise_sd * g(rng);
      s.xcom_landing = s.foot - hof_b;
      steps.push_back(s);
    }
  }
  return steps;
}

// Overground walking at 1 m/s: feet alternate at x = 0.6 j, z = -+0.1; the COM moves at 1 m/s with a
// lateral sway; contact from flags. Landing j at t = 0.6 j (even j: right foot). Each foot is in
// contact 0.8 s of its 1.2 s stride (double support 0.2 s). If push_dz != 0, a push acts on
// [2.05, 2.15] s, after which the COM is displaced laterally by push_dz (velocity unchanged), and the
// right foot's landing at 2.4 s (left stance) is displaced by landing_dz.
ev::GaitTrial makeSteppingTrial(double push_dz = 0, double landing_dz = 0) {
  ev::GaitTrial t;
  t.name = "synthetic steps";
  t.body_mass = 70;
  const double rate = 100, T = 0.6;
  const int n = static_cast<int>(6.0 * rate) + 1;
  t.time = Eigen::VectorXd::LinSpaced(n, 0, (n - 1) / rate);
  t.p_GCom.resize(3, n);
  t.v_GCom.resize(3, n);
  if (push_dz != 0) t.F_GPush = Eigen::Matrix3Xd::Zero(3, n);
  for (ev::Side s : ev::kSides) {
    t.updFoot(s).p_GHeel = Eigen::Matrix3Xd::Zero(3, n);
    t.updFoot(s).contact = Eigen::VectorXd::Zero(n);
  }
  for (int i = 0; i < n; ++i) {
    const double ti = i / rate;
    t.p_GCom.col(i) << ti, 1.0, 0.02 * std::sin(M_PI * ti / T) + (push_dz != 0 && i >= 215 ? push_dz : 0.0);
    t.v_GCom.col(i) << 1.0, 0.0, 0.02 * M_PI / T * std::cos(M_PI * ti / T);
    if (push_dz != 0 && i >= 205 && i <= 215) t.F_GPush.col(i) << 0.0, 0.0, 100.0;
    for (ev::Side s : ev::kSides) {
      const int first = s == ev::Side::Right ? 0 : 1;
      int j = -1;  // this foot's last landing at or before sample i
      for (int jj = first; jj * 60 <= i; jj += 2) j = jj;
      ev::FootSignals& f = t.updFoot(s);
      const double z = s == ev::Side::Right ? 0.1 : -0.1;
      if (j < 0) {
        f.p_GHeel.col(i) << -0.6 * (2 - first), 0.0, z;
        f.contact(i) = i < 20 ? 1.0 : 0.0;  // stands until 0.2 s, then swings
        continue;
      }
      const int since = i - j * 60;  // samples since landing
      f.contact(i) = since < 80 ? 1.0 : 0.0;
      f.p_GHeel.col(i) << 0.6 * j, since < 80 ? 0.0 : 0.05, z + (j == 4 ? landing_dz : 0.0);
    }
  }
  return t;
}

}  // namespace

BOOST_AUTO_TEST_CASE(fit_recovers_known_coefficients_without_noise) {
  std::mt19937_64 rng(42);
  const Eigen::Vector4d kx(0.8, -0.5, 0.25, 0.1), kz(0.05, 1.7, -0.15, 0.3);
  const Eigen::Vector2d b(-0.06, 0.12);
  const auto steps = makeSteps(40, 0.0, rng, kx, kz, b);
  const ev::FootPlacementModel m = ev::fitFootPlacement(steps, 1.0);
  for (ev::Side s : ev::kSides) {
    const ev::StanceFit& f = m.getStance(s);
    for (int k = 0; k < 4; ++k) {
      BOOST_TEST(f.fore_aft.gains(k) == kx(k), tt::tolerance(1e-9));
      BOOST_TEST(f.lateral.gains(k) == kz(k), tt::tolerance(1e-9));
    }
    BOOST_TEST(f.lateral.r_squared == 1.0, tt::tolerance(1e-12));
    BOOST_TEST(f.lateral.residual_sd < 1e-12);
    BOOST_TEST(f.lateral.n == 40);
    BOOST_TEST(f.hof.offset.x() == b.x(), tt::tolerance(1e-12));
    BOOST_TEST(f.hof.sd.x() < 1e-12);
  }
  BOOST_TEST(m.getStance(ev::Side::Left).hof.offset.y() == b.y(), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(fit_with_noise_is_within_its_standard_errors) {
  std::mt19937_64 rng(7);
  const Eigen::Vector4d kx(0.8, -0.5, 0.25, 0.1), kz(0.05, 1.7, -0.15, 0.3);
  const double noise = 0.008;  // m, about the residual SD of the Moore fit
  const auto steps = makeSteps(400, noise, rng, kx, kz, Eigen::Vector2d::Zero());
  const ev::FootPlacementModel m = ev::fitFootPlacement(steps, 1.0);
  const ev::LinearFit& lat = m.getStance(ev::Side::Left).lateral;
  BOOST_TEST(lat.residual_sd == noise, tt::tolerance(0.1));  // 10 %: SD of an SD estimate over 400 is ~3.5 %
  // Standard error of gain k: noise / (sqrt(N) * SD of input k); 4 standard errors.
  const Eigen::Vector4d s_sd(0.02, 0.015, 0.05, 0.04);
  for (int k = 0; k < 4; ++k) BOOST_TEST(std::abs(lat.gains(k) - kz(k)) < 4 * noise / (std::sqrt(400.0) * s_sd(k)));
  BOOST_TEST(lat.r_squared > 0.5);
  BOOST_TEST(lat.r_squared < 1.0);
}

BOOST_AUTO_TEST_CASE(too_few_steps_or_constant_inputs_are_input_errors) {
  std::mt19937_64 rng(1);
  auto steps = makeSteps(5, 0.0, rng, Eigen::Vector4d::Ones(), Eigen::Vector4d::Ones(), Eigen::Vector2d::Zero());
  BOOST_CHECK_THROW(ev::fitFootPlacement(steps, 1.0), ev::InputError);
  Eigen::MatrixXd x = Eigen::MatrixXd::Ones(20, 2);
  x.col(0).setLinSpaced(20, 0, 1);
  try {
    ev::fitLinear(x, Eigen::VectorXd::Zero(20));
    BOOST_FAIL("expected an InputError");
  } catch (const ev::InputError& e) {
    BOOST_TEST(std::string(e.what()).find("rank 1") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(steps_that_obey_the_model_are_predicted_with_zero_error) {
  std::mt19937_64 rng(3);
  const Eigen::Vector4d kx(0.8, -0.5, 0.25, 0.1), kz(0.05, 1.7, -0.15, 0.3);
  const auto steps = makeSteps(30, 0.0, rng, kx, kz, Eigen::Vector2d(-0.05, 0.1));
  const ev::FootPlacementModel m = ev::fitFootPlacement(steps, 1.0);
  // A "pushed" step: the state deviates far from the mean; the landing still obeys the gains.
  ev::Step pushed = steps.front();
  pushed.state_mid += Eigen::Vector4d(0.0, 0.05, 0.0, 0.3);
  const Eigen::Vector4d ds(0.0, 0.05, 0.0, 0.3);
  pushed.foot += Eigen::Vector2d(kx.dot(ds), kz.dot(ds));
  pushed.xcom_landing = pushed.foot - Eigen::Vector2d(-0.05, 0.1);
  const auto p = ev::predictFootPlacement(m, steps, {pushed});
  BOOST_TEST_REQUIRE(p.size() == 1u);
  BOOST_TEST(p[0].error_wang < 1e-9);
  BOOST_TEST(p[0].error_hof < 1e-9);
  BOOST_TEST(!p[0].nominal_from_reference);
  // Without nominal steps the model's own means stand in.
  const auto q = ev::predictFootPlacement(m, {}, {pushed});
  BOOST_TEST(q[0].nominal_from_reference);
  BOOST_TEST(q[0].error_wang < 1e-9);
}

BOOST_AUTO_TEST_CASE(steps_from_a_synthetic_trial_have_the_built_geometry) {
  const double T = 0.6;
  const ev::GaitTrial t = makeSteppingTrial();
  ev::FootPlacementOptions o;
  o.leg_length = 1.0;
  const auto steps = ev::extractSteps(t, o);
  BOOST_TEST_REQUIRE(steps.size() >= 6u);
  for (const ev::Step& s : steps) {
    BOOST_TEST(s.foot.x() == 0.6, tt::tolerance(1e-9));
    BOOST_TEST(std::abs(s.foot.y()) == 0.2, tt::tolerance(1e-9));
    BOOST_TEST(s.foot.y() * (s.stance == ev::Side::Left ? 1 : -1) > 0);  // left stance: next foot is to the right
    // Single support from the swing foot's toe-off (0.2 s after the stance landing) to its landing (0.6 s).
    BOOST_TEST(s.t_landing - s.t_stance_heel_strike == T, tt::tolerance(1e-9));
    BOOST_TEST(s.t_mid_stance - s.t_stance_heel_strike == 0.4, tt::tolerance(1e-9));
    BOOST_TEST(s.state_mid(2) == 1.0, tt::tolerance(1e-9));  // v_x relative to a standing foot
    BOOST_TEST(s.state_mid(0) == 0.4, tt::tolerance(1e-9));   // COM 0.4 m ahead of the stance foot
    BOOST_TEST(s.xcom_landing.x() == s.state_landing(0) + s.state_landing(2) / std::sqrt(ev::kGravity),
               tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(own_strategy_recovers_the_gains_its_steps_were_made_with) {
  std::mt19937_64 rng(11);
  const Eigen::Vector4d kx(0.3, -0.2, 0.7, 0.05), kz(0.02, 0.9, -0.1, 0.45);  // a speed-coupled step length
  const auto walker = makeSteps(15, 0.0, rng, kx, kz, Eigen::Vector2d(-0.05, 0.1));
  const Eigen::Vector4d hx(0.75, -1.1, 0.18, -0.11), hz(0.0, 1.8, -0.17, 0.21);
  const ev::FootPlacementModel human = ev::fitFootPlacement(makeSteps(40, 0.0, rng, hx, hz, Eigen::Vector2d(0, 0)), 1.06);
  ev::FootPlacementModel own;
  const auto gains = ev::compareFootPlacementStrategy(human, walker, 12, &own);
  BOOST_TEST_REQUIRE(gains.size() == 8u);
  std::map<std::string, std::pair<double, double>> want = {{"fore_aft_gain_vx", {kx(2), hx(2)}},
                                                          {"fore_aft_gain_px", {kx(0), hx(0)}},
                                                          {"lateral_gain_pz", {kz(1), hz(1)}},
                                                          {"lateral_gain_vz", {kz(3), hz(3)}}};
  int per_side[2] = {0, 0};
  for (const ev::StrategyGain& g : gains) {
    BOOST_TEST_CONTEXT(g.name << " " << ev::getSideName(g.stance)) {
      BOOST_TEST_REQUIRE(want.count(g.name) == 1u);
      BOOST_TEST(g.own == want[g.name].first, tt::tolerance(1e-9));
      BOOST_TEST(g.reference == want[g.name].second, tt::tolerance(1e-9));
      BOOST_TEST(g.n == 15);
      BOOST_TEST(g.unit == (g.name.find("_gain_v") != std::string::npos ? "s" : "1"));  // per m/s, or per m
    }
    ++per_side[ev::toIndex(g.stance)];
  }
  BOOST_TEST(per_side[0] == 4);
  BOOST_TEST(per_side[1] == 4);
  BOOST_TEST(own.getStance(ev::Side::Right).fore_aft.r_squared == 1.0, tt::tolerance(1e-9));
  // Too few steps of one leg, and a gait whose steps are all the same, are input errors.
  std::vector<ev::Step> short_walk(walker.begin(), walker.begin() + 20);  // 15 left, 5 right
  BOOST_CHECK_EXCEPTION(ev::compareFootPlacementStrategy(human, short_walk, 12), ev::InputError,
                        [](const ev::InputError& e) {
                          return std::string(e.what()).find("5 steps with the right foot in stance, expected at least 12") !=
                                 std::string::npos;
                        });
  std::vector<ev::Step> periodic;
  for (int i = 0; i < 15; ++i) periodic.push_back(walker[0]), periodic.push_back(walker[15]);
  BOOST_CHECK_THROW(ev::compareFootPlacementStrategy(human, periodic, 12), ev::InputError);
}

BOOST_AUTO_TEST_CASE(model_json_round_trips) {
  std::mt19937_64 rng(5);
  const auto steps = makeSteps(20, 0.01, rng, Eigen::Vector4d(0.1, 0.2, 0.3, 0.4), Eigen::Vector4d(0.4, 0.3, 0.2, 0.1),
                               Eigen::Vector2d(0.01, 0.02));
  ev::FootPlacementModel m = ev::fitFootPlacement(steps, 0.97);
  m.metadata = {{"citation", "test"}};
  const auto path = exoguard::validation::test::scratchPath("fp_model.json");
  ev::writeFootPlacementModelJson(m, path);
  const ev::FootPlacementModel r = ev::readFootPlacementModelJson(path);
  BOOST_TEST(r.leg_length == 0.97);
  BOOST_TEST(r.metadata["citation"].get<std::string>() == "test");
  for (ev::Side s : ev::kSides) {
    BOOST_TEST((r.getStance(s).lateral.gains - m.getStance(s).lateral.gains).norm() == 0.0);
    BOOST_TEST(r.getStance(s).fore_aft.r_squared == m.getStance(s).fore_aft.r_squared);
    BOOST_TEST(r.getStance(s).hof.offset.y() == m.getStance(s).hof.offset.y());
  }
  std::filesystem::remove(path);
}

BOOST_AUTO_TEST_CASE(foot_placement_suite_after_a_push_uses_the_shipped_model) {
  // After the push the COM is 2 cm further right, its velocity unchanged: Hof's rule predicts the next
  // foot 2 cm further right; the Wang-type model predicts K(:, p_z) * 2 cm. The foot lands 2 cm right:
  // Hof's error is zero and the Wang-type error is |(K_x,pz, K_z,pz - 1)| * 2 cm (left stance gains).
  const double dz = 0.02;
  auto refs = std::make_shared<const ev::ReferenceSet>(ev::loadReferenceSet());
  const ev::StanceFit& left = refs->foot_placement.getStance(ev::Side::Left);
  const double expected_wang_cm =
      100 * dz * std::hypot(left.fore_aft.gains(1), left.lateral.gains(1) - 1.0);
  for (double landing : {dz, dz + 0.05, -1.0}) {
    // -1: the first case again, with the state recorded for the pelvis instead of the COM.
    ev::GaitTrial t = makeSteppingTrial(dz, landing < 0 ? dz : landing);
    if (landing < 0) {
      std::swap(t.p_GPelvis, t.p_GCom);
      std::swap(t.v_GPelvis, t.v_GCom);
      landing = dz;
    }
    auto trial = std::make_shared<const ev::GaitTrial>(t);
    ev::ValidateOptions o;
    o.out_dir = exoguard::validation::test::scratchPath("report_push");
    o.make_figures = false;
    o.suites = {"foot_placement"};
    std::ostringstream out, err;
    const int rc = ev::runValidation(o, ev::makeGaitSuites(trial, refs), out, err);
    std::ifstream in(o.out_dir / "metrics.json");
    nlohmann::json j;
    in >> j;
    std::map<std::string, nlohmann::json> checks;
    for (const auto& c : j.at("checks")) checks[c.at("name").get<std::string>()] = c;
    BOOST_TEST_REQUIRE(checks.size() == 2u);
    for (const auto& m : j.at("metrics"))  // 5 steps per leg: too few for the motion's own gains
      BOOST_TEST(m.at("name").get<std::string>().find("foot_placement.own.") == std::string::npos);
    const double hof = checks.at("foot_placement.hof_max_error").at("value").get<double>();
    const double wang = checks.at("foot_placement.wang_max_error").at("value").get<double>();
    if (landing == dz) {
      BOOST_TEST(hof < 1e-9);
      BOOST_TEST(wang == expected_wang_cm, tt::tolerance(1e-6));
      BOOST_TEST(rc == (expected_wang_cm < 4.0 ? 0 : 1), out.str());
    } else {  // the foot lands 5 cm wider than Hof predicts: both fail
      BOOST_TEST(hof == 5.0, tt::tolerance(1e-6));
      BOOST_TEST(rc == 1);
      BOOST_TEST(!checks.at("foot_placement.hof_max_error").at("pass").get<bool>());
    }
  }
}
