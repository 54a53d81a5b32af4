// Unit: retargeting keeps the clip's angles where the joint map is one-to-one; the shipped table
// round-trips.
#define BOOST_TEST_MODULE reference_motion
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>

#include "config/input_error.h"
#include "model/reference_motion.h"
#include "tests/model/test_helpers.h"

using namespace exoguard;
using namespace exoguard::model;

namespace {
const std::string kClip = std::string(EXOGUARD_SOURCE_DIR) + "/reference_data/sources/deepmimic/humanoid3d_walk.txt";
}

BOOST_AUTO_TEST_CASE(one_to_one_joints_keep_the_clip_angles) {
    BOOST_TEST_REQUIRE(std::filesystem::exists(kClip), "the clip is missing at " << kClip);  // fail, not skip
    auto sys = test::makeSystem();
    const ReferenceMotion m = ReferenceMotion::loadDeepMimic(kClip, *sys);
    BOOST_REQUIRE_EQUAL(m.numFrames(), 38);  // 39 frames, the last closes the loop
    const int kr = sys->findCoordinate("knee_flexion_r"), kl = sys->findCoordinate("knee_flexion_l");
    const int er = sys->findCoordinate("elbow_flexion_r"), el = sys->findCoordinate("elbow_flexion_l");
    for (int f = 0; f < m.numFrames(); ++f) {
        const ReferencePose p = m.sample(f * m.getFrameInterval());
        const auto& c = m.getClipHingeAngles()[f];
        BOOST_CHECK_CLOSE(p.q[kr], -c[0], 1e-9);  // the clip's knee flexion is negative
        BOOST_CHECK_CLOSE(p.q[er], c[1], 1e-9);
        BOOST_CHECK_CLOSE(p.q[kl], -c[2], 1e-9);
        BOOST_CHECK_CLOSE(p.q[el], c[3], 1e-9);
    }
    // Walking speed of the clip (README of the sources: 0.978 m/s) survives the 0.998 leg scale.
    BOOST_CHECK_CLOSE(m.getReport().speed, 0.978 * m.getReport().leg_scale, 0.5);
    BOOST_CHECK_LT(m.getReport().max_penetration, 0.005);
}

BOOST_AUTO_TEST_CASE(shipped_table_matches_a_fresh_retarget) {
    BOOST_TEST_REQUIRE(std::filesystem::exists(kClip), "the clip is missing at " << kClip);
    auto sys = test::makeSystem();
    const ReferenceMotion fresh = ReferenceMotion::loadDeepMimic(kClip, *sys);
    const ReferenceMotion table = ReferenceMotion::loadTable(ReferenceMotion::defaultTablePath(), *sys);
    BOOST_CHECK_CLOSE(table.getPeriod(), fresh.getPeriod(), 1e-6);
    for (double t : {0.0, 0.31, 0.77, 1.9}) {
        const ReferencePose a = fresh.sample(t), b = table.sample(t);
        for (int k = 0; k < 23; ++k) BOOST_CHECK_SMALL(a.q[k] - b.q[k], 1e-7);
        BOOST_CHECK_SMALL((a.X_GP.p() - b.X_GP.p()).norm(), 1e-7);
    }
}

// Regression: ReferenceMotion::finish applied each pose to a State before the poses' velocities were
// differentiated; V_GP was SimTK's default Vec (uninitialised in a Release Simbody, NaN in Debian's),
// so with an exo attached the State's projection saw garbage speeds and threw at random (session 7).
BOOST_AUTO_TEST_CASE(a_default_pose_has_zero_pelvis_velocity) {
    const ReferencePose p;
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < 3; ++i) BOOST_CHECK_EQUAL(p.V_GP[k][i], 0.0);
    for (double q : p.q) BOOST_CHECK_EQUAL(q, 0.0);
    for (double u : p.u) BOOST_CHECK_EQUAL(u, 0.0);
}

BOOST_AUTO_TEST_CASE(the_table_loads_onto_every_exo_variant) {
    for (ExoVariant v : {ExoVariant::Sagittal, ExoVariant::SagittalFrontal}) {
        auto sys = test::makeSystem(test::withExo(v));
        const ReferenceMotion table = ReferenceMotion::loadTable(ReferenceMotion::defaultTablePath(), *sys);
        BOOST_CHECK_GT(table.getPeriod(), 1.0);
        for (double t : {0.0, 0.5}) {
            const ReferencePose p = table.sample(t);
            for (int k = 0; k < 2; ++k)
                for (int i = 0; i < 3; ++i) BOOST_CHECK(std::isfinite(p.V_GP[k][i]));
        }
    }
}

// The landing phases that `[env] phase_sync = "touchdown"` resets the walking task's phase to: each
// foot is clear of the ground just before its phase and in contact just after, and the two feet land
// about half a cycle apart (the clip is its own mirror half a cycle later).
BOOST_AUTO_TEST_CASE(each_foot_lands_once_a_cycle_at_its_touchdown_phase) {
    auto sys = test::makeSystem();
    const ReferenceMotion m = ReferenceMotion::loadTable(ReferenceMotion::defaultTablePath(), *sys);
    const auto td = m.getTouchdownPhases();
    BOOST_TEST_MESSAGE(std::setprecision(17) << "touchdown phases: left " << td[0] << ", right " << td[1]);
    SimTK::State s = sys->makeDefaultState();
    for (int foot = 0; foot < 2; ++foot) {
        BOOST_TEST_REQUIRE(td[foot] >= 0.0);
        BOOST_TEST_REQUIRE(td[foot] < 1.0);
        const double t = td[foot] * m.getPeriod();
        applyReferencePose(*sys, m.sample(t - 0.004), s);
        BOOST_TEST(sys->calcFootSphereDepth(s, foot) <= 0.0, "foot " << foot << " clear before its landing");
        applyReferencePose(*sys, m.sample(t + 0.001), s);
        BOOST_TEST(sys->calcFootSphereDepth(s, foot) > 0.0, "foot " << foot << " in contact after its landing");
        // Mid-swing (a quarter cycle before landing) the foot is clear.
        applyReferencePose(*sys, m.sample(t - 0.25 * m.getPeriod()), s);
        BOOST_TEST(sys->calcFootSphereDepth(s, foot) < 0.0, "foot " << foot << " clear in mid-swing");
    }
    double apart = std::abs(td[0] - td[1]);
    apart = std::min(apart, 1.0 - apart);
    BOOST_TEST(apart == 0.5, boost::test_tools::tolerance(0.06));
}

// A gait with shorter steps at a lower cadence (an older adult's): the period, the stride and the
// hips' excursion scale as asked, the feet stay nearly still in stance, each foot still lands once a
// cycle, and (1, 1) or a scale out of range are the clip itself or an error.
BOOST_AUTO_TEST_CASE(a_gait_scaled_to_shorter_steps_keeps_its_feet_on_the_ground) {
    auto sys = test::makeSystem();
    const ReferenceMotion clip = ReferenceMotion::loadTable(ReferenceMotion::defaultTablePath(), *sys);
    const ReferenceMotion older = clip.withGaitScale(*sys, 0.9, 0.95);
    BOOST_TEST(older.getPeriod() == clip.getPeriod() / 0.95, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(older.getReport().stride_length == 0.9 * clip.getReport().stride_length, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(older.getReport().speed == 0.9 * 0.95 * clip.getReport().speed, boost::test_tools::tolerance(1e-9));
    const auto range = [](const ReferenceMotion& m, int k) {
        double lo = 1e9, hi = -1e9;
        for (const auto& f : m.getFrames()) lo = std::min(lo, f.q[k]), hi = std::max(hi, f.q[k]);
        return hi - lo;
    };
    const int hipL = 0, kneeL = 3;  // docs/notation.md order
    BOOST_TEST(range(older, hipL) == 0.9 * range(clip, hipL), boost::test_tools::tolerance(1e-9));
    BOOST_TEST(range(older, kneeL) == range(clip, kneeL), boost::test_tools::tolerance(1e-12));
    // The stance foot slides at most 1.5 cm more than in the clip (2.9 cm against 1.8 cm at 0.9, 0.95).
    BOOST_TEST_INFO("slide " << older.getReport().max_stance_slide << " m, clip " << clip.getReport().max_stance_slide);
    BOOST_TEST(older.getReport().max_stance_slide < clip.getReport().max_stance_slide + 0.015);
    for (int foot = 0; foot < 2; ++foot) BOOST_TEST(older.getTouchdownPhases()[foot] >= 0.0);
    const ReferenceMotion same = clip.withGaitScale(*sys, 1.0, 1.0);
    BOOST_TEST(same.getPeriod() == clip.getPeriod());
    BOOST_TEST(same.getFrames()[7].q == clip.getFrames()[7].q);
    BOOST_CHECK_THROW(clip.withGaitScale(*sys, 0.3, 1.0), exoguard::InputError);
    BOOST_CHECK_THROW(clip.withGaitScale(*sys, 1.0, 2.0), exoguard::InputError);
}
