// Regression: standing under PD hold, and PD tracking of the walking clip.
#define BOOST_TEST_MODULE model_behaviour
#include <boost/test/unit_test.hpp>

#include "controllers/clip_tracking_controller.h"
#include "controllers/pd_hold_controller.h"
#include "controllers/rollout.h"
#include "tests/model/test_helpers.h"

using namespace exoguard;
using namespace exoguard::model;

BOOST_AUTO_TEST_CASE(standing_drifts_less_than_a_centimetre_in_ten_seconds) {
    for (ExoVariant v : {ExoVariant::None, ExoVariant::Sagittal}) {
        auto sys = test::makeSystem(test::withExo(v));
        const SimTK::State s = sys->makeDefaultState();
        std::array<double, 23> pose;
        sys->getCoordinateValues(s, pose.data());
        controllers::PdHoldController ctrl(controllers::defaultPdGains(), pose);
        Simulation sim(*sys);
        sim.initialize(s);
        controllers::RolloutOptions opt;
        opt.duration = 10.0;
        opt.record = false;
        const SimTK::Vec3 c0 = sys->calcHumanComPosition(sim.getState());
        const auto r = controllers::runRollout(sim, ctrl, nullptr, opt);
        const SimTK::Vec3 c1 = sys->calcHumanComPosition(sim.getState());
        BOOST_TEST_INFO(toString(v) << ": COM drift " << (c1 - c0).norm() << " m");
        BOOST_CHECK(!r.fell);
        BOOST_CHECK_LT((c1 - c0).norm(), 0.01);
        BOOST_CHECK_LT(std::abs(sys->getPelvis().getBodyOriginLocation(sim.getState())[0] -
                                sys->getPelvis().getBodyOriginLocation(s)[0]), 0.01);
    }
}

BOOST_AUTO_TEST_CASE(clip_tracking_takes_a_full_step_before_falling) {
    auto sys = test::makeSystem();
    const ReferenceMotion ref = ReferenceMotion::loadTable(ReferenceMotion::defaultTablePath(), *sys);
    SimTK::State s = sys->makeDefaultState();
    applyReferencePose(*sys, ref.sample(0), s);
    controllers::ClipTrackingController ctrl(ref, controllers::defaultPdGains());
    Simulation sim(*sys);
    sim.initialize(s);
    controllers::RolloutOptions opt;
    opt.duration = 3.0;
    const auto r = controllers::runRollout(sim, ctrl, nullptr, opt);
    BOOST_REQUIRE(!r.steps.empty());
    // A full step: the trailing (left) foot swings past the other and lands ahead of it.
    const double leftStart = r.steps.front().p_heel[0][0], rightStart = r.steps.front().p_heel[1][0];
    double leftLanded = -1e9;
    for (const auto& st : r.steps)
        if (st.t > 0.5 && st.F_foot[0][1] > 100) {
            leftLanded = st.p_heel[0][0];
            break;
        }
    BOOST_TEST_INFO("left heel " << leftStart << " -> " << leftLanded << ", right heel " << rightStart
                                 << ", fell at " << r.fall_time);
    BOOST_CHECK_GT(leftLanded - leftStart, 0.8);
    BOOST_CHECK_GT(leftLanded, rightStart + 0.3);
    BOOST_CHECK(!r.diverged);
}
