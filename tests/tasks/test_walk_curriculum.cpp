// Unit: the walking curriculum advances only on long episodes, assist before pushes; its history
// gives a resumed run its checkpoint's level; the assistant pulls toward the reference and is
// exactly zero at level 0, and holds a zero-action policy up that falls without it.
#define BOOST_TEST_MODULE tasks_walk_curriculum
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "tasks/walk/walk_curriculum.h"
#include "tasks/walk/walk_task.h"
#include "model/reference_motion.h"
#include "tests/scratch_dir.h"

using namespace exoguard;
using namespace exoguard::learning;

namespace {
IterationLog rowWithEpisode(double steps) {
    IterationLog r;
    r.meanEpisodeLength = steps;
    return r;
}

// The message of the error that loading `path` throws ("" and a test error if none).
std::string loadErrorOf(const std::filesystem::path& path) {
    try {
        loadWalkCurriculumConfig(path.string());
    } catch (const std::exception& e) {
        BOOST_TEST_MESSAGE(e.what());
        return e.what();
    }
    BOOST_ERROR("no error loading " << path);
    return "";
}

WalkCurriculumConfig enabledConfig() {
    WalkCurriculumConfig c;
    c.enabled = true;
    c.assist_position_kp = 10000;
    c.assist_position_kd = 1000;
    c.assist_rotation_kp = 2000;
    c.assist_rotation_kd = 200;
    return c;
}

// Mean episode length of a zero-action policy over a few seeds [control steps].
double zeroActionEpisodeSteps(double assist, model::HumanProfile profile = model::HumanProfile::Paper,
                              std::vector<std::pair<std::string, double>> gainScale = {}, double lead = 0) {
    WalkTaskConfig env;
    env.target_lead = lead;
    env.episode_seconds = 4.0;
    env.human_profile = profile;
    env.pd_gain_scale = gainScale;
    auto level = std::make_shared<WalkCurriculumLevel>(WalkCurriculumLevel{assist, 0.0});
    WalkEnv e(env, enabledConfig(), level);
    double total = 0;
    for (int ep = 0; ep < 3; ++ep) {
        e.reset(100 + ep);
        int n = 0;
        StepResult r;
        do {
            r = e.step(Eigen::VectorXd::Zero(kWalkActionSize));
            ++n;
        } while (r.end == StepEnd::kContinue);
        total += n;
    }
    return total / 3;
}
}  // namespace

BOOST_AUTO_TEST_CASE(advances_assist_first_then_pushes_and_holds_on_short_episodes) {
    WalkCurriculumConfig c;
    c.enabled = true;
    c.assist_step = 0.25;
    c.push_step = 0.5;
    const double episode = 10.0, dt = 0.032;  // 0.6 * 10 s = 187.5 steps of 32 ms
    WalkCurriculumLevel l{1.0, 0.0};
    l = advanceCurriculum(c, l, rowWithEpisode(187.0), episode, dt);
    BOOST_CHECK_EQUAL(l.assist, 1.0);
    l = advanceCurriculum(c, l, rowWithEpisode(std::numeric_limits<double>::quiet_NaN()), episode, dt);
    BOOST_CHECK_EQUAL(l.assist, 1.0);
    for (int k = 0; k < 4; ++k) l = advanceCurriculum(c, l, rowWithEpisode(200.0), episode, dt);
    BOOST_CHECK_EQUAL(l.assist, 0.0);
    BOOST_CHECK_EQUAL(l.push_scale, 0.0);
    l = advanceCurriculum(c, l, rowWithEpisode(200.0), episode, dt);
    BOOST_CHECK_EQUAL(l.push_scale, 0.5);
    for (int k = 0; k < 3; ++k) l = advanceCurriculum(c, l, rowWithEpisode(300.0), episode, dt);
    BOOST_CHECK_EQUAL(l.push_scale, 1.0);  // saturates
    c.enabled = false;
    const WalkCurriculumLevel same = advanceCurriculum(c, {0.5, 0.5}, rowWithEpisode(1e6), episode, dt);
    BOOST_CHECK_EQUAL(same.assist, 0.5);
}

BOOST_AUTO_TEST_CASE(short_episodes_move_the_curriculum_back_when_retreat_is_on) {
    WalkCurriculumConfig c;
    c.enabled = true;
    c.advance_episode_fraction = 0.6;
    c.retreat_episode_fraction = 0.3;  // 93.75 steps of 32 ms in a 10 s episode
    c.assist_step = 0.25;
    c.push_step = 0.5;
    const double episode = 10.0, dt = 0.032;
    WalkCurriculumLevel l{0.5, 0.0};
    l = advanceCurriculum(c, l, rowWithEpisode(100.0), episode, dt);  // between: held
    BOOST_CHECK_EQUAL(l.assist, 0.5);
    l = advanceCurriculum(c, l, rowWithEpisode(90.0), episode, dt);   // short: more help
    BOOST_CHECK_EQUAL(l.assist, 0.75);
    for (int k = 0; k < 3; ++k) l = advanceCurriculum(c, l, rowWithEpisode(10.0), episode, dt);
    BOOST_CHECK_EQUAL(l.assist, 1.0);  // saturates
    // In the push stage it takes the pushes back first, and only then brings the assistant back.
    l = {0.0, 0.5};
    l = advanceCurriculum(c, l, rowWithEpisode(10.0), episode, dt);
    BOOST_CHECK_EQUAL(l.push_scale, 0.0);
    BOOST_CHECK_EQUAL(l.assist, 0.0);
    l = advanceCurriculum(c, l, rowWithEpisode(10.0), episode, dt);
    BOOST_CHECK_EQUAL(l.assist, 0.25);
    c.retreat_episode_fraction = 0.0;  // off: short episodes only hold it
    BOOST_CHECK_EQUAL(advanceCurriculum(c, {0.5, 0.0}, rowWithEpisode(1.0), episode, dt).assist, 0.5);
    // A retreat threshold at or above the advance one is a config error naming both.
    test::ScratchDir dir("curriculum_retreat");
    const auto bad = dir.write("bad.toml", "[curriculum]\nenabled = true\nadvance_episode_fraction = 0.5\n"
                                           "retreat_episode_fraction = 0.5\n");
    const std::string equalError = loadErrorOf(bad);
    BOOST_CHECK(equalError.find("retreat_episode_fraction = 0.5") != std::string::npos);
    BOOST_CHECK(equalError.find("advance_episode_fraction = 0.5") != std::string::npos);
    const auto good = dir.write("good.toml", "[curriculum]\nenabled = true\nadvance_episode_fraction = 0.6\n"
                                            "retreat_episode_fraction = 0.3\n");
    BOOST_CHECK_EQUAL(loadWalkCurriculumConfig(good.string()).retreat_episode_fraction, 0.3);
}

// The imitation gate: long episodes advance only if their reward per step reaches the gate.
BOOST_AUTO_TEST_CASE(advancing_can_wait_for_the_reward_per_step) {
    WalkCurriculumConfig c;
    c.enabled = true;
    c.advance_episode_fraction = 0.6;
    c.retreat_episode_fraction = 0.3;
    c.advance_min_reward_per_step = 0.5;
    c.assist_step = 0.25;
    const double episode = 10.0, dt = 0.032;
    IterationLog r = rowWithEpisode(300.0);
    r.meanReturn = 0.49 * 300.0;
    BOOST_CHECK_EQUAL(advanceCurriculum(c, {0.5, 0.0}, r, episode, dt).assist, 0.5);   // held
    r.meanReturn = 0.5 * 300.0;
    BOOST_CHECK_EQUAL(advanceCurriculum(c, {0.5, 0.0}, r, episode, dt).assist, 0.25);  // advances
    r.meanReturn = std::numeric_limits<double>::quiet_NaN();
    BOOST_CHECK_EQUAL(advanceCurriculum(c, {0.5, 0.0}, r, episode, dt).assist, 0.5);   // no data: held
    // The gate does not stop a retreat: short episodes still bring the assistant back.
    IterationLog shortRow = rowWithEpisode(10.0);
    shortRow.meanReturn = 0.9 * 10.0;
    BOOST_CHECK_EQUAL(advanceCurriculum(c, {0.5, 0.0}, shortRow, episode, dt).assist, 0.75);
    c.advance_min_reward_per_step = 0.0;  // off: the reward is not looked at
    r.meanReturn = 0.0;
    BOOST_CHECK_EQUAL(advanceCurriculum(c, {0.5, 0.0}, r, episode, dt).assist, 0.25);
    // Parsed strictly, with its range.
    test::ScratchDir dir("curriculum_gate");
    const auto good = dir.write("good.toml", "[curriculum]\nenabled = true\nadvance_min_reward_per_step = 0.55\n");
    BOOST_CHECK_EQUAL(loadWalkCurriculumConfig(good.string()).advance_min_reward_per_step, 0.55);
    const auto bad = dir.write("bad.toml", "[curriculum]\nenabled = true\nadvance_min_reward_per_step = 1.5\n");
    BOOST_CHECK(loadErrorOf(bad).find("advance_min_reward_per_step") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(history_gives_the_level_of_the_checkpoint_iteration) {
    test::ScratchDir dir("curriculum");
    CurriculumHistory h(dir.path() / "curriculum.csv");
    const WalkCurriculumLevel start{1.0, 0.0};
    BOOST_CHECK_EQUAL(h.levelAt(10, start).assist, 1.0);  // no file yet
    for (int it = 1; it <= 10; ++it) h.append(it, {1.0 - 0.1 * it, 0.0});
    BOOST_CHECK_CLOSE(h.levelAt(5, start).assist, 0.5, 1e-9);
    BOOST_CHECK_SMALL(h.levelAt(100, start).assist, 1e-9);  // 1 - 10 x 0.1
    // A killed run resumed from iteration 5 rewrites what came after it.
    h.append(6, {0.9, 0.25});
    BOOST_CHECK_CLOSE(h.levelAt(100, start).assist, 0.9, 1e-9);
    BOOST_CHECK_CLOSE(h.levelAt(100, start).push_scale, 0.25, 1e-9);
    BOOST_CHECK_CLOSE(h.levelAt(5, start).assist, 0.5, 1e-9);
    // Levels come back bit for bit: a resumed run must continue with the level it left.
    const double odd = 0.72 + 3e-16, tiny = 1.0 / 3.0 * 1e-7;
    h.append(7, {odd, tiny});
    BOOST_CHECK_EQUAL(h.levelAt(7, start).assist, odd);
    BOOST_CHECK_EQUAL(h.levelAt(7, start).push_scale, tiny);
    dir.write("bad.csv", "iteration,assist,push_scale\n1,x,0\n");
    BOOST_CHECK_THROW(CurriculumHistory(dir.path() / "bad.csv").levelAt(1, start), std::runtime_error);
}

BOOST_AUTO_TEST_CASE(assistant_pulls_toward_reference_and_vanishes_at_level_zero) {
    model::ModelConfig mc;
    model::HumanExoSystem sys(model::loadHumanDescription(model::defaultHumanDescriptionPath()), mc);
    const auto ref = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
    const model::ReferencePose pose = ref.sample(0.4);
    SimTK::State s = sys.makeDefaultState();
    model::applyReferencePose(sys, pose, s);
    sys.getSystem().realize(s, SimTK::Stage::Velocity);
    const WalkCurriculumConfig c = enabledConfig();
    SimTK::SpatialVec w = calcAssistWrench(c, 1.0, sys, s, pose);
    BOOST_CHECK_SMALL(w[0].norm() + w[1].norm(), 1e-6);  // on the reference: nothing
    // Pelvis 10 cm to the right of the reference and 5 cm too high: pulled left, never held up.
    model::ReferencePose off = pose;
    off.X_GP.updP() += SimTK::Vec3(0, -0.05, -0.10);
    w = calcAssistWrench(c, 1.0, sys, s, off);
    BOOST_CHECK_CLOSE(w[1][2], -0.10 * c.assist_position_kp, 1e-6);
    BOOST_CHECK_EQUAL(w[1][1], 0.0);
    const SimTK::SpatialVec zero = calcAssistWrench(c, 0.0, sys, s, off);
    BOOST_CHECK_EQUAL(zero[0].norm() + zero[1].norm(), 0.0);
    // Reference turned +0.1 rad about vertical: the restoring torque is +y.
    model::ReferencePose turned = pose;
    turned.X_GP.updR() = SimTK::Rotation(0.1, SimTK::YAxis) * pose.X_GP.R();
    w = calcAssistWrench(c, 0.5, sys, s, turned);
    BOOST_CHECK_CLOSE(w[0][1], 0.5 * 0.1 * c.assist_rotation_kp, 1e-6);
}

BOOST_AUTO_TEST_CASE(full_assistant_keeps_a_zero_action_policy_walking) {
    // Measured: without it the reference PD alone falls within ~1.2 s (under 40 steps).
    const double without = zeroActionEpisodeSteps(0.0), with = zeroActionEpisodeSteps(1.0);
    BOOST_TEST_MESSAGE("zero-action episode: " << without << " steps without, " << with << " with the assistant");
    BOOST_CHECK_LT(without, 60.0);
    BOOST_CHECK_GE(with, 4.0 / 0.032 - 1);  // the full 4 s
    // The young person answers about 45 ms late (reflex delay and activation): sent the pose 60 ms
    // ahead ([env] target_lead), the assistant keeps its zero-action walk going the full 4 s too;
    // sent the current pose it falls within 1.8 s (measured: 55.7 steps).
    const double young = zeroActionEpisodeSteps(1.0, model::HumanProfile::Young, {}, 0.06);
    BOOST_TEST_MESSAGE("young, 60 ms target lead: " << young << " steps with the assistant");
    BOOST_CHECK_GE(young, 4.0 / 0.032 - 1);
}
