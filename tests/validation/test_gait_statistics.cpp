// Unit tests of validation::calcGaitStatistics on synthetic walks with known footprints: a straight
// walk along a heading 40 deg off +x of G (step length, speed, cadence and symmetry measured along
// the direction of progression, not along x), a walk on a circle (the heading change is the arc's
// angle) and an asymmetric gait (the ratios).
// Does not prove: event detection from forces (test_gait_events.cpp does; these use contact flags).
#define BOOST_TEST_MODULE validation_gait_statistics
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <functional>

#include "validation/gait_statistics.h"

namespace ev = exoguard::validation;
namespace tt = boost::test_tools;

namespace {

// A walk whose COM follows path(s) (horizontal x, z of G at arc length s), with speed v. Steps
// alternate left, right with step times t_left (right heel strike to left) and t_right; each foot is
// planted at its heel strike beside the path (0.1 m to its side) and stays until the other foot has
// landed and 0.1 s more (double support), then swings. Heel strikes: right at 0.2 s, then `steps`
// more, alternating.
struct Walk {
  std::function<Eigen::Vector2d(double)> path;     // s -> (x, z)
  std::function<Eigen::Vector2d(double)> tangent;  // s -> unit tangent (x, z)
  double v = 1.2;
  double t_left = 0.55, t_right = 0.55;
  int steps = 12;
  double rate = 500;
};

ev::GaitTrial makeWalk(const Walk& w) {
  // Heel-strike times, sides (0 left, 1 right) and footprints.
  std::vector<double> hs{0.2};
  std::vector<int> side{1};
  for (int k = 1; k <= w.steps; ++k) {
    side.push_back(1 - side.back());
    hs.push_back(hs.back() + (side.back() == 0 ? w.t_left : w.t_right));
  }
  const double t_end = hs.back() + 0.3;
  const int n = static_cast<int>(std::lround(t_end * w.rate)) + 1;
  ev::GaitTrial t;
  t.name = "synthetic walk";
  t.body_mass = 70;
  t.time = Eigen::VectorXd::LinSpaced(n, 0.0, (n - 1) / w.rate);
  t.p_GCom.resize(3, n);
  for (auto& f : t.feet) {
    f.p_GHeel.setZero(3, n);
    f.p_GToe.setZero(3, n);
    f.contact.setZero(n);
  }
  auto footprint = [&](std::size_t k) {
    // The heel lands level with the COM at that instant, 0.1 m to its side (left is -z when facing +x).
    // A strike after the last (the standing foot of a trial with no second strike) is where the
    // next one would land, at the last strike's time.
    const double s = w.v * (k < hs.size() ? hs[k] : hs.back());
    const int foot = k < side.size() ? side[k] : 1 - side.back();
    const Eigen::Vector2d u = w.tangent(s);
    const Eigen::Vector2d left(u.y(), -u.x());  // the tangent turned 90 deg to the person's left, in (x, z)
    return Eigen::Vector2d(w.path(s) + (foot == 0 ? 0.1 : -0.1) * left);
  };
  for (int i = 0; i < n; ++i) {
    const double time = t.time(i);
    const Eigen::Vector2d c = w.path(w.v * time);
    t.p_GCom.col(i) = Eigen::Vector3d(c.x(), 0.95, c.y());
    for (int foot = 0; foot < 2; ++foot) {
      // The latest heel strike of this foot, and whether it is still on the ground.
      int k = -1;
      for (std::size_t j = 0; j < hs.size(); ++j)
        if (side[j] == foot && hs[j] <= time + 1e-12) k = static_cast<int>(j);
      // Before its first heel strike the right foot swings towards it and the left foot stands,
      // until 0.1 s after it, so that the first strike is an event too.
      Eigen::Vector2d p = footprint(side[0] == foot ? 0 : 1);
      bool on = side[0] != foot && time < hs[0] + 0.1;
      if (k >= 0) {
        p = footprint(k);
        const double lift = static_cast<std::size_t>(k + 1) < hs.size() ? hs[k + 1] + 0.1 : 1e9;
        on = time < lift;
      }
      t.feet[foot].p_GHeel.col(i) = Eigen::Vector3d(p.x(), 0.0, p.y());
      t.feet[foot].contact(i) = on ? 1.0 : 0.0;
    }
  }
  return t;
}

Walk straightWalk(double heading_deg) {
  const double a = heading_deg * M_PI / 180.0;
  const Eigen::Vector2d u(std::cos(a), -std::sin(a));  // + heading to the left: towards -z
  Walk w;
  w.path = [u](double s) { return Eigen::Vector2d(s * u); };
  w.tangent = [u](double) { return u; };
  return w;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_straight_walk_off_the_x_axis_is_measured_along_its_heading) {
  const Walk w = straightWalk(40.0);
  const ev::GaitStatistics g = ev::calcGaitStatistics(makeWalk(w));
  // Step length = the COM's travel over one step (the heels land level with it): v * step time.
  BOOST_TEST(g.step_length_left_m == w.v * w.t_left, tt::tolerance(1e-3));
  BOOST_TEST(g.step_length_right_m == w.v * w.t_right, tt::tolerance(1e-3));
  BOOST_TEST(g.speed_mps == w.v, tt::tolerance(1e-3));
  BOOST_TEST(g.step_time_left_s == w.t_left, tt::tolerance(1e-3));
  BOOST_TEST(g.cadence_steps_per_min == 60.0 / w.t_left, tt::tolerance(1e-3));
  BOOST_TEST(g.steps == w.steps);
  BOOST_TEST(g.step_length_symmetry == 1.0, tt::tolerance(1e-3));
  BOOST_TEST(std::abs(g.heading_change_deg) < 1e-6);
  // The same walk along +x gives the same numbers: nothing depends on the heading.
  const ev::GaitStatistics g0 = ev::calcGaitStatistics(makeWalk(straightWalk(0.0)));
  BOOST_TEST(g0.step_length_left_m == g.step_length_left_m, tt::tolerance(1e-9));
  BOOST_TEST(g0.speed_mps == g.speed_mps, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(a_walk_on_a_circle_reports_its_turn) {
  // Radius 4 m, turning left (towards -z): over the steps the heading changes by the arc's angle.
  const double R = 4.0;
  Walk w;
  w.path = [R](double s) { return Eigen::Vector2d(R * std::sin(s / R), -R * (1 - std::cos(s / R))); };
  w.tangent = [R](double s) { return Eigen::Vector2d(std::cos(s / R), -std::sin(s / R)); };
  const ev::GaitTrial t = makeWalk(w);
  const ev::GaitStatistics g = ev::calcGaitStatistics(t);
  // Step directions are chords between consecutive heel strikes: the first one's midpoint is half a
  // step after the first strike, the last one's half a step before the last strike.
  const double first_mid = w.v * (0.2 + 0.5 * w.t_left), last_mid = w.v * (0.2 + w.steps * w.t_left - 0.5 * w.t_left);
  BOOST_TEST(g.heading_change_deg == (last_mid - first_mid) / R * 180.0 / M_PI, tt::tolerance(1e-3));
  BOOST_TEST(g.heading_change_deg > 90.0);  // it turns through more than a right angle
  // Steps are still about v * t long (the chord of a 0.66 m arc on a 4 m circle is 0.2 % shorter, and
  // the footprints sit 0.1 m in and out of the path).
  BOOST_TEST(g.step_length_left_m == w.v * w.t_left, tt::tolerance(0.02));
  BOOST_TEST(g.step_length_right_m == w.v * w.t_right, tt::tolerance(0.02));
  BOOST_TEST(g.speed_mps == w.v, tt::tolerance(0.01));
}

BOOST_AUTO_TEST_CASE(an_asymmetric_gait_gives_its_ratios) {
  Walk w = straightWalk(-25.0);
  w.t_left = 0.6;
  w.t_right = 0.5;
  const ev::GaitStatistics g = ev::calcGaitStatistics(makeWalk(w));
  BOOST_TEST(g.step_time_symmetry == 0.6 / 0.5, tt::tolerance(1e-3));
  BOOST_TEST(g.step_length_symmetry == 0.6 / 0.5, tt::tolerance(1e-3));
  BOOST_TEST(g.cadence_steps_per_min == 120.0 / 1.1, tt::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(a_standing_trial_has_no_steps) {
  Walk w = straightWalk(0.0);
  w.v = 0;
  w.steps = 0;
  const ev::GaitStatistics g = ev::calcGaitStatistics(makeWalk(w));
  BOOST_TEST(g.steps == 0);
  BOOST_TEST(std::isnan(g.step_length_left_m));
  BOOST_TEST(std::isnan(g.cadence_steps_per_min));
  BOOST_TEST(std::isnan(g.heading_change_deg));
  BOOST_TEST(g.speed_mps == 0.0);
}
