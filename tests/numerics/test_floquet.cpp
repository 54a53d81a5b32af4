// Unit tests of `exoguard analyze floquet`'s pipeline (validation/floquet.h; issue 10) on a Simbody
// system with a closed-form answer: the rimless wheel (stance integrated by Simbody with an event at
// the next heel strike, impact map ω⁺ = cos 2α ω⁻). KINSOL must find ω* and the multiplier cos² 2α;
// iterating the Simbody map must shrink a perturbation by that factor per stride; a map that cannot
// complete a stride must give found = false and a null multiplier in JSON, not a number.
// (The linear, logistic and rotation-contraction maps are in test_tuning_solvers.cpp.)
#define BOOST_TEST_MODULE numerics_floquet
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "config/input_error.h"
#include "numerics/floquet.h"

using namespace exoguard;
using namespace exoguard::validation;

BOOST_AUTO_TEST_CASE(rimless_wheel_fixed_point_and_multiplier_match_the_closed_form) {
  for (const auto& [alpha, gamma] : {std::pair{0.3, 0.08}, std::pair{0.4, 0.2}}) {
    const RimlessWheel wheel(1.0, alpha, gamma);
    FixedPointOptions opt;
    opt.residual_tolerance = 1e-9;
    opt.jacobian_relative_step = 1e-4;
    const auto a = analyzePeriodicOrbit(wheel.getMap(), {1.5}, opt);
    BOOST_REQUIRE_MESSAGE(a.found, a.message);
    BOOST_TEST(a.fixed_point.x[0] == wheel.getFixedPointClosedForm(), boost::test_tools::tolerance(1e-8));
    BOOST_TEST(a.fixed_point.max_multiplier_magnitude == wheel.getMultiplierClosedForm(), boost::test_tools::tolerance(1e-5));
    // The perturbation decays by the multiplier per stride in the simulated map itself.
    const double w = a.fixed_point.x[0], d = 0.01;
    const double next = wheel.stride(w + d) - w;
    BOOST_TEST(next / d == wheel.getMultiplierClosedForm(), boost::test_tools::tolerance(2e-3));
    const auto j = toJson(a);
    BOOST_TEST(j["periodic_orbit_found"].get<bool>());
    BOOST_TEST(j["max_floquet_multiplier"].get<double>() == wheel.getMultiplierClosedForm(), boost::test_tools::tolerance(1e-5));
    BOOST_TEST(j["orbitally_stable"].get<bool>());
  }
  BOOST_CHECK_THROW(RimlessWheel(1.0, 0.3, 0.5), InputError);
}

BOOST_AUTO_TEST_CASE(a_walker_that_falls_has_no_orbit_and_no_multiplier) {
  // Too slow to vault over the stance leg: the wheel rocks back, no stride.
  const RimlessWheel wheel(1.0, 0.3, 0.08);
  BOOST_CHECK_THROW(wheel.stride(0.1), StrideFailure);
  const auto a = analyzePeriodicOrbit(wheel.getMap(), {0.1});
  BOOST_TEST(!a.found);
  BOOST_TEST(a.message.find("too slow") != std::string::npos, a.message);
  const auto j = toJson(a);
  BOOST_TEST(j["max_floquet_multiplier"].is_null());
  BOOST_TEST(j["multipliers"].empty());
  // A map that fails far from its unstable fixed point at 1 (multiplier 2) still gives that point
  // when no evaluation goes there: failures are only reported when they happen.
  const StrideMap falls = [](const std::vector<double>& x, std::vector<double>& y) {
    if (x[0] > 3) throw StrideFailure("fell");
    y[0] = 2 * x[0] - 1;
  };
  const auto b = analyzePeriodicOrbit(falls, {2.9});
  BOOST_TEST(b.found);
  BOOST_TEST(b.fixed_point.max_multiplier_magnitude == 2.0, boost::test_tools::tolerance(1e-6));
}
