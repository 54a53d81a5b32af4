// Unit: the walking environment is deterministic for a seed, its observation is the state of
// exactly observation_delay ago, its reward peaks on the reference, [env] pd_gain_scale scales the gains.
#define BOOST_TEST_MODULE tasks_walk_task
#include <boost/test/unit_test.hpp>

#include "tasks/walk/walk_task.h"
#include "tasks/walk/walk_curriculum.h"
#include "model/human_profile.h"
#include "config/input_error.h"
#include "model/sensors.h"
#include "model/simulation.h"
#include "tests/scratch_dir.h"

#include <random>

using namespace exoguard;
using namespace exoguard::learning;

// The simulated task is left/right symmetric, so mirrored samples are samples of the same task:
// the reference PD from phase p and from p + 1/2 (its mirror) give observations that are mirror
// images of each other as the motion unfolds, through contact, limits and the 40 ms delay.
BOOST_AUTO_TEST_CASE(the_closed_loop_dynamics_are_mirror_symmetric) {
    model::ModelConfig mc;
    model::HumanExoSystem sys(model::loadHumanDescription(model::defaultHumanDescriptionPath()), mc);
    const auto ref = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
    std::vector<Eigen::VectorXd> seen[2];
    for (int k = 0; k < 2; ++k) {
        const double start = (0.1 + 0.5 * k) * ref.getPeriod();
        WalkTask task(sys, ref, WalkTaskConfig{});
        model::Simulation sim(sys);
        SimTK::State s = sys.makeDefaultState();
        model::applyReferencePose(sys, ref.sample(start), s);
        sim.initialize(s);
        task.reset(sim.getState(), start);
        std::vector<model::JointCommand> commands;
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kWalkActionSize);
        for (int i = 0; i < 300; ++i) {  // 0.6 s: a heel strike and most of a step
            task.commands(sim.getState(), zero, commands);
            sys.setJointCommands(sim.updCommandState(), commands);
            BOOST_REQUIRE(sim.step() == model::StepStatus::Ok);
            task.record(sim.getState());
            if (i % 50 == 49) seen[k].push_back(task.observe(sim.getState()));
        }
    }
    for (std::size_t j = 0; j < seen[0].size(); ++j) {
        const double mismatch = (seen[1][j] - mirrorWalkObservation(seen[0][j])).cwiseAbs().maxCoeff();
        BOOST_TEST_MESSAGE("t = " << 0.1 * (j + 1) << " s: largest mirror mismatch " << mismatch);
        BOOST_CHECK_SMALL(mismatch, 1e-6);
        BOOST_CHECK_GT((seen[1][j].head(23) - seen[0][j].head(23)).cwiseAbs().maxCoeff(), 0.05);  // not trivially equal
    }
}

BOOST_AUTO_TEST_CASE(same_seed_same_episode_bit_for_bit) {
    WalkTaskConfig c;
    c.first_push_min = 0.05;  // a push inside the test's 0.3 s
    c.first_push_max = 0.10;
    WalkEnv a(c), b(c);
    const Eigen::VectorXd oa = a.reset(42), ob = b.reset(42);
    BOOST_CHECK(oa == ob);
    BOOST_CHECK_EQUAL(oa.size(), kWalkObservationSize);
    Eigen::VectorXd act = Eigen::VectorXd::Constant(kWalkActionSize, 0.05);
    for (int k = 0; k < 10; ++k) {
        const StepResult ra = a.step(act), rb = b.step(act);
        BOOST_CHECK(ra.observation == rb.observation);
        BOOST_CHECK_EQUAL(ra.reward, rb.reward);
        if (ra.end != StepEnd::kContinue) break;
    }
    const Eigen::VectorXd oc = WalkEnv(c).reset(43);
    BOOST_CHECK(oc != oa);  // another seed, another start phase
}

BOOST_AUTO_TEST_CASE(observation_is_forty_ms_old_and_phase_is_current) {
    // Drive a WalkTask by hand and compare its observation with states recorded 20 steps before.
    WalkTaskConfig c;
    model::ModelConfig mc;
    model::HumanExoSystem sys(model::loadHumanDescription(model::defaultHumanDescriptionPath()), mc);
    const auto ref = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
    WalkTask task(sys, ref, c);
    SimTK::State s = sys.makeDefaultState();
    model::applyReferencePose(sys, ref.sample(0.3), s);
    model::Simulation sim(sys);
    sim.initialize(s);
    task.reset(sim.getState(), 0.3);
    std::vector<std::array<double, 52>> history{model::calcHumanObservation(sys, sim.getState())};
    std::vector<model::JointCommand> cmd;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kWalkActionSize);
    for (int k = 1; k <= 30; ++k) {
        task.commands(sim.getState(), zero, cmd);
        sys.setJointCommands(sim.updCommandState(), cmd);
        BOOST_REQUIRE(sim.step() == model::StepStatus::Ok);
        task.record(sim.getState());
        history.push_back(model::calcHumanObservation(sys, sim.getState()));
        const Eigen::VectorXd o = task.observe(sim.getState());
        const auto& want = history[std::max(0, k - 20)];
        for (int i = 0; i < 52; ++i) BOOST_CHECK_EQUAL(o[i], want[i]);
        BOOST_CHECK_CLOSE(o[52], ref.phaseAt(sim.getTime() + 0.3), 1e-9);
    }
}

BOOST_AUTO_TEST_CASE(reward_is_highest_on_the_reference) {
    WalkTaskConfig c;
    model::ModelConfig mc;
    model::HumanExoSystem sys(model::loadHumanDescription(model::defaultHumanDescriptionPath()), mc);
    const auto ref = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
    WalkTask task(sys, ref, c);
    SimTK::State s = sys.makeDefaultState();
    model::applyReferencePose(sys, ref.sample(0.5), s);
    s.setTime(0.5);
    task.reset(s, 0.0);
    const double onReference = task.reward(s);
    // With no servo command the torque term is zero: the imitation terms give their maximum 7.5.
    BOOST_CHECK_CLOSE(onReference, c.reward_scale * (c.w_q + c.w_c + c.w_e), 1e-6);
    model::ReferencePose off = ref.sample(0.5);
    off.q[3] += 0.3;  // bend a knee
    model::applyReferencePose(sys, off, s);
    BOOST_CHECK_LT(task.reward(s), onReference);
    // The per-coordinate error names exactly that joint, and the pose term is its kernel.
    const WalkRewardTerms t = task.calcRewardTerms(s);
    for (int i = 0; i < kWalkActionSize; ++i) BOOST_CHECK_SMALL(t.pose_error[i] - (i == 3 ? 0.3 : 0.0), 1e-9);
    BOOST_CHECK_CLOSE(t.pose, std::exp(-c.k_q * 0.09), 1e-6);
    BOOST_CHECK_EQUAL(sys.getHuman().coordinateNames().size(), static_cast<size_t>(kWalkActionSize));
}

BOOST_AUTO_TEST_CASE(mirror_maps_are_involutions_and_take_the_reference_half_a_cycle_on) {
    // The retargeted clip is left/right symmetric: its state at phase p, mirrored, is its state
    // at p + 0.5. So the maps, applied to observations of the reference, must give the
    // observation half a cycle later; errors in a partner index or a sign show up here.
    model::ModelConfig mc;
    model::HumanExoSystem sys(model::loadHumanDescription(model::defaultHumanDescriptionPath()), mc);
    const auto ref = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
    auto observationAt = [&](double phase) {
        SimTK::State s = sys.makeDefaultState();
        model::applyReferencePose(sys, ref.sample(phase * ref.getPeriod()), s);
        const auto o52 = model::calcHumanObservation(sys, s);
        Eigen::VectorXd o(kWalkObservationSize);
        for (int i = 0; i < 52; ++i) o[i] = o52[i];
        o[52] = phase;
        return o;
    };
    // The coordinate names pair up as the map says.
    const auto& coords = sys.getCoordinates();
    Eigen::VectorXd index(kWalkActionSize);
    for (int i = 0; i < kWalkActionSize; ++i) index[i] = i + 1;
    const Eigen::VectorXd partner = mirrorWalkAction(index);
    for (int i = 0; i < kWalkActionSize; ++i) {
        std::string name = coords[i].name, mirrored = coords[int(std::abs(partner[i])) - 1].name;
        if (name.size() > 2 && name.substr(name.size() - 2) == "_l") name.replace(name.size() - 2, 2, "_r");
        else if (name.size() > 2 && name.substr(name.size() - 2) == "_r") name.replace(name.size() - 2, 2, "_l");
        BOOST_CHECK_EQUAL(name, mirrored);
    }
    for (double p : {0.05, 0.3, 0.62, 0.9}) {
        const Eigen::VectorXd o = observationAt(p), later = observationAt(std::fmod(p + 0.5, 1.0));
        const Eigen::VectorXd m = mirrorWalkObservation(o);
        BOOST_CHECK_SMALL((mirrorWalkObservation(m) - o).cwiseAbs().maxCoeff(), 1e-12);
        BOOST_TEST_MESSAGE("phase " << p << ": largest mirror mismatch " << (m - later).cwiseAbs().maxCoeff());
        BOOST_CHECK_SMALL((m.head(46) - later.head(46)).cwiseAbs().maxCoeff(), 1e-6);   // q, u
        BOOST_CHECK_SMALL((m.segment(46, 6) - later.segment(46, 6)).cwiseAbs().maxCoeff(), 1e-6);  // COM rates
        BOOST_CHECK_SMALL(m[52] - later[52], 1e-12);
        // A map that ignored the sides would fail: the legs differ at these phases.
        BOOST_CHECK_GT((o.head(23) - later.head(23)).cwiseAbs().maxCoeff(), 0.1);
    }
    const Eigen::VectorXd a = Eigen::VectorXd::LinSpaced(kWalkActionSize, -1, 1);
    BOOST_CHECK(mirrorWalkAction(mirrorWalkAction(a)) == a);
    // The maps fit the model itself, not only the clip: a random pose and its mirror put every
    // body's mass centre at the other's mirror image (z -> -z, x forward, y up).
    {
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(-0.4, 0.4);
        Eigen::VectorXd q(kWalkActionSize);
        for (int i = 0; i < kWalkActionSize; ++i) q[i] = u(rng);
        const Eigen::VectorXd qm = mirrorWalkAction(q);
        const double zero[kWalkActionSize] = {};
        SimTK::State s1 = sys.makeDefaultState(), s2 = s1;
        const SimTK::SpatialVec still(SimTK::Vec3(0), SimTK::Vec3(0));
        sys.setHumanState(s1, SimTK::Transform(), still, q.data(), zero);
        sys.setHumanState(s2, SimTK::Transform(), still, qm.data(), zero);
        sys.getSystem().realize(s1, SimTK::Stage::Position);
        sys.getSystem().realize(s2, SimTK::Stage::Position);
        auto comOf = [&](const SimTK::State& s, int b) {
            const SimTK::MobilizedBody& B = sys.getBody(b);
            return B.findStationLocationInGround(s, B.getBodyMassCenterStation(s));
        };
        auto worstDistance = [&](const SimTK::State& other) {
            double worst = 0;
            for (int b = 0; b < sys.numBodies(); ++b) {
                SimTK::Vec3 p = comOf(s1, b);
                p[2] = -p[2];
                double nearest = 1e9;  // its mirror partner is the body closest to the reflection
                for (int c = 0; c < sys.numBodies(); ++c) nearest = std::min(nearest, (comOf(other, c) - p).norm());
                worst = std::max(worst, nearest);
            }
            return worst;
        };
        BOOST_TEST_MESSAGE("largest body COM distance from its mirror image: " << worstDistance(s2) << " m");
        BOOST_CHECK_SMALL(worstDistance(s2), 1e-9);
        BOOST_CHECK_GT(worstDistance(s1), 0.05);  // the pose itself is not its own mirror
    }
    BOOST_CHECK_THROW(mirrorWalkAction(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(pd_gain_scale_scales_kp_and_kd_of_the_named_coordinates_only) {
    const test::ScratchDir dir("walk_pd");
    const auto write = [&](const std::string& name, const std::string& text) { return dir.write(name, text).string(); };
    const WalkTaskConfig c = loadWalkTaskConfig(
        write("ok.toml", "[env]\npd_gain_scale = { hip_flexion_l = 0.5, knee_flexion_r = 2.0 }\n"));
    BOOST_REQUIRE_EQUAL(c.pd_gain_scale.size(), 2u);
    model::ModelConfig mc;
    model::HumanExoSystem sys(model::loadHumanDescription(model::defaultHumanDescriptionPath()), mc);
    const auto ref = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
    const SimTK::State s = sys.makeDefaultState();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kWalkActionSize);
    std::vector<model::JointCommand> plain, scaled;
    WalkTask(sys, ref, WalkTaskConfig{}).commands(s, zero, plain);
    WalkTask(sys, ref, c).commands(s, zero, scaled);
    const int hip = sys.findCoordinate("hip_flexion_l"), knee = sys.findCoordinate("knee_flexion_r");
    for (int i = 0; i < kWalkActionSize; ++i) {
        const double f = i == hip ? 0.5 : i == knee ? 2.0 : 1.0;
        BOOST_CHECK_EQUAL(scaled[i].kp, f * plain[i].kp);
        BOOST_CHECK_EQUAL(scaled[i].kd, f * plain[i].kd);
        BOOST_CHECK_EQUAL(scaled[i].tau_max, plain[i].tau_max);
        BOOST_CHECK_EQUAL(scaled[i].q_target, plain[i].q_target);
    }
    // A name that is not a coordinate, and a factor out of range, are errors that name them.
    const WalkTaskConfig typo = loadWalkTaskConfig(write("typo.toml", "[env]\npd_gain_scale = { hip_flex_l = 0.5 }\n"));
    BOOST_CHECK_EXCEPTION(WalkTask(sys, ref, typo), InputError,
                          [](const InputError& e) { return std::string(e.what()).find("'hip_flex_l'") != std::string::npos; });
    BOOST_CHECK_EXCEPTION(loadWalkTaskConfig(write("range.toml", "[env]\npd_gain_scale = { hip_flexion_l = 0 }\n")), InputError,
                          [](const InputError& e) { return std::string(e.what()).find("hip_flexion_l") != std::string::npos; });
}

// [env] phase_sync = "touchdown": a foot that lands after at least phase_sync_min_clear in the air
// moves the phase onto the clip's landing phase of that foot, by the shortest way round the
// cycle, unless the move exceeds phase_sync_max_jump; "clock" (the default) never moves it. The
// states are reference poses set by hand, so the test sees the law alone, not a simulation.
BOOST_AUTO_TEST_CASE(phase_sync_resets_the_phase_at_landings_within_the_largest_jump) {
    model::ModelConfig mc;
    model::HumanExoSystem sys(model::loadHumanDescription(model::defaultHumanDescriptionPath()), mc);
    const auto ref = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
    const double T = ref.getPeriod();
    // Per foot: a pose with it in mid-swing and one with it just down. The clip's other foot is
    // clear of the ground in both (its stance foot touches the ground only near its landing), so
    // it makes no landing of its own here.
    SimTK::State airborne[2] = {sys.makeDefaultState(), sys.makeDefaultState()};
    SimTK::State landed[2] = {sys.makeDefaultState(), sys.makeDefaultState()};
    for (int foot = 0; foot < 2; ++foot) {
        const double landing = ref.getTouchdownPhases()[foot];
        model::applyReferencePose(sys, ref.sample((landing - 0.2) * T), airborne[foot]);
        model::applyReferencePose(sys, ref.sample((landing + 0.01) * T), landed[foot]);
        BOOST_REQUIRE_LT(sys.calcFootSphereDepth(airborne[foot], foot), 0.0);
        BOOST_REQUIRE_GT(sys.calcFootSphereDepth(landed[foot], foot), 0.0);
        BOOST_REQUIRE_LT(sys.calcFootSphereDepth(airborne[foot], 1 - foot), 0.0);
        BOOST_REQUIRE_LT(sys.calcFootSphereDepth(landed[foot], 1 - foot), 0.0);
    }
    WalkTaskConfig sync;
    sync.phase_sync = WalkTaskConfig::PhaseSync::kTouchdown;
    // The foot in the air from t = 0, down at t_down, with the clip's phase at t_down equal to
    // `phase_at_landing` without a reset: the task's phase after the landing, and its counts.
    struct Outcome {
        double phase;
        int resets, skipped;
    };
    const auto run = [&](const WalkTaskConfig& c, double t_down, double phase_at_landing, int foot = 0) {
        WalkTask task(sys, ref, c);
        airborne[foot].setTime(0);
        task.reset(airborne[foot], phase_at_landing * T - t_down);
        for (double t = 0.002; t < t_down - 1e-9; t += 0.002) {
            airborne[foot].setTime(t);
            task.record(airborne[foot]);
        }
        landed[foot].setTime(t_down);
        task.record(landed[foot]);
        return Outcome{task.observe(landed[foot])[52], task.getPhaseResets(), task.getPhaseResetsSkipped()};
    };
    const double landing = ref.getTouchdownPhases()[0];
    const auto tol = boost::test_tools::tolerance(1e-9);
    // Early by a tenth of a cycle: the phase jumps forward onto the landing phase; late by a tenth, back.
    for (double early : {0.1, -0.1}) {
        const Outcome o = run(sync, 0.3, landing - early);
        BOOST_TEST(o.phase == landing, tol);
        BOOST_TEST(o.resets == 1);
    }
    // 0.2 early is more than the largest jump (0.15): skipped, and counted.
    Outcome o = run(sync, 0.3, landing - 0.2);
    BOOST_TEST(o.phase == landing - 0.2, tol);
    BOOST_TEST((o.resets == 0 && o.skipped == 1));
    WalkTaskConfig wide = sync;
    wide.phase_sync_max_jump = 0.25;
    BOOST_TEST(run(wide, 0.3, landing - 0.2).phase == landing, tol);
    // The shortest way round the cycle's end: the right foot lands near phase 1, and landing at
    // 0.05 past it (a phase near 0.05) is 0.05 late, not 0.95 early.
    const double right = ref.getTouchdownPhases()[1];
    BOOST_REQUIRE_GT(right, 0.9);
    o = run(sync, 0.3, right + 0.05 - 1.0, 1);
    BOOST_TEST(o.phase == right, tol);
    BOOST_TEST(o.resets == 1);
    // In the air for less than phase_sync_min_clear (0.2 s): a scuff, not a landing.
    o = run(sync, 0.15, landing - 0.1);
    BOOST_TEST(o.phase == landing - 0.1, tol);
    BOOST_TEST(o.resets + o.skipped == 0);
    // The clock never moves the phase.
    o = run(WalkTaskConfig{}, 0.3, landing - 0.1);
    BOOST_TEST(o.phase == landing - 0.1, tol);
    BOOST_TEST(o.resets == 0);

    // phase_sync_blend = 0.1 s: the same reset (a tenth of a cycle early) is moved in at a steady
    // rate over 0.1 s, so the phase is continuous at the landing and reaches the jump's value after.
    WalkTaskConfig blend = sync;
    blend.phase_sync_blend = 0.1;
    WalkTask task(sys, ref, blend);
    const double t_down = 0.3, before = landing - 0.1;
    airborne[0].setTime(0);
    task.reset(airborne[0], before * T - t_down);
    for (double t = 0.002; t < t_down - 1e-9; t += 0.002) {
        airborne[0].setTime(t);
        task.record(airborne[0]);
    }
    const auto phaseAt = [&](double t) {
        landed[0].setTime(t);
        task.record(landed[0]);  // the foot stays down: no second landing
        return task.observe(landed[0])[52];
    };
    BOOST_TEST(phaseAt(t_down) == before, tol);                                  // no jump at the landing
    BOOST_TEST(phaseAt(t_down + 0.05) == before + 0.05 / T + 0.05, tol);        // half the reset in
    // A task that follows this one mid-blend has its clip time (the recovery reward follows its
    // walker this way), whatever its own config.
    WalkTask follower(sys, ref, WalkTaskConfig{});
    follower.followPhaseOf(task);
    BOOST_TEST(follower.clipTime(landed[0]) == task.clipTime(landed[0]));
    landed[0].setTime(t_down + 0.07);
    BOOST_TEST(follower.clipTime(landed[0]) == task.clipTime(landed[0]));
    BOOST_TEST(phaseAt(t_down + 0.1) == landing + 0.1 / T, tol);                 // all of it
    BOOST_TEST(phaseAt(t_down + 0.3) == landing + 0.3 / T, tol);                 // then the clock
    BOOST_TEST(task.getPhaseResets() == 1);
}

BOOST_AUTO_TEST_CASE(phase_sync_is_read_strictly) {
    const test::ScratchDir dir("walk_sync");
    const auto write = [&](const std::string& name, const std::string& text) { return dir.write(name, text).string(); };
    BOOST_TEST((loadWalkTaskConfig(write("none.toml", "[env]\n")).phase_sync == WalkTaskConfig::PhaseSync::kClock));
    const WalkTaskConfig c = loadWalkTaskConfig(write(
        "ok.toml", "[env]\nphase_sync = \"touchdown\"\nphase_sync_max_jump = 0.1\nphase_sync_min_clear = 0.25\nphase_sync_blend = 0.08\n"));
    BOOST_TEST((c.phase_sync == WalkTaskConfig::PhaseSync::kTouchdown));
    BOOST_TEST(c.phase_sync_max_jump == 0.1);
    BOOST_TEST(c.phase_sync_min_clear == 0.25);
    BOOST_TEST(c.phase_sync_blend == 0.08);
    const auto names = [](const std::string& what) {
        return [what](const InputError& e) { return std::string(e.what()).find(what) != std::string::npos; };
    };
    BOOST_CHECK_EXCEPTION(loadWalkTaskConfig(write("bad.toml", "[env]\nphase_sync = \"heel_strike\"\n")), InputError,
                          names("phase_sync"));
    BOOST_CHECK_EXCEPTION(loadWalkTaskConfig(write("jump.toml", "[env]\nphase_sync_max_jump = 0.6\n")), InputError,
                          names("phase_sync_max_jump"));
}

// [env] integrator and substep choose the walker's simulation (the fast path of bench/README.md);
// the defaults are the model's, on which every shipped policy was trained.
BOOST_AUTO_TEST_CASE(the_walkers_integrator_is_read_strictly_and_reaches_its_model) {
    const test::ScratchDir dir("walk_integrator");
    const auto write = [&](const std::string& name, const std::string& text) { return dir.write(name, text).string(); };
    const WalkTaskConfig d = loadWalkTaskConfig(write("none.toml", "[env]\n"));
    BOOST_TEST((d.integrator == model::IntegratorConfig{}.kind));
    BOOST_TEST(d.substep == model::IntegratorConfig{}.substep);
    const WalkTaskConfig c =
        loadWalkTaskConfig(write("ok.toml", "[env]\nintegrator = \"implicit_damping_euler\"\nsubstep = 0.002\nexo = \"sagittal\"\n"));
    const model::ModelConfig mc = makeWalkerModelConfig(c);
    BOOST_TEST((mc.integrator.kind == model::IntegratorKind::ImplicitDampingEuler));
    BOOST_TEST(mc.integrator.substep == 0.002);
    BOOST_TEST((mc.exo.variant == model::ExoVariant::Sagittal));
    WalkEnv env(c);
    BOOST_TEST((env.getSystem().getConfig().integrator.kind == model::IntegratorKind::ImplicitDampingEuler));
    const auto names = [](const std::string& what) {
        return [what](const InputError& e) { return std::string(e.what()).find(what) != std::string::npos; };
    };
    BOOST_CHECK_EXCEPTION(loadWalkTaskConfig(write("kind.toml", "[env]\nintegrator = \"verlet\"\n")), InputError,
                          names("integrator"));
    BOOST_CHECK_EXCEPTION(loadWalkTaskConfig(write("adaptive.toml", "[env]\nintegrator = \"cpodes\"\n")), InputError,
                          names("fixed-step"));
    BOOST_CHECK_EXCEPTION(loadWalkTaskConfig(write("divisor.toml", "[env]\nsubstep = 0.0007\n")), InputError,
                          names("divisor"));
    BOOST_CHECK_EXCEPTION(loadWalkTaskConfig(write("range.toml", "[env]\nsubstep = 0.004\n")), InputError, names("substep"));
}

// [env] phase_rate_action: a 24th action entry sets the speed of the reference's clock, clamped
// to [phase_rate_min, phase_rate_max] and held over the policy interval; without the key the
// action is the paper's 23 offsets and the clock runs at 1. The mirror keeps the rate.
BOOST_AUTO_TEST_CASE(the_phase_rate_action_moves_the_reference_clock) {
    WalkTaskConfig c;
    c.human_profile = model::HumanProfile::Paper;
    BOOST_TEST(walkActionSize(c) == 23);
    c.phase_rate_action = true;
    BOOST_TEST(walkActionSize(c) == 24);
    WalkEnv env(c);
    BOOST_TEST(env.getActionSize() == 24);
    const Eigen::VectorXd o0 = env.reset(5);
    const double interval = c.policy_interval_steps * 0.002;
    auto phaseAfter = [&](double rateEntry) {
        Eigen::VectorXd a = Eigen::VectorXd::Zero(24);
        a[23] = rateEntry;
        const StepResult r = env.step(a);
        BOOST_REQUIRE(r.end == StepEnd::kContinue);
        return r.observation[52];
    };
    const double period = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), env.getSystem()).getPeriod();
    auto advance = [&](double from, double to) { return std::fmod(to - from + 1.0, 1.0) * period; };
    const double p1 = phaseAfter(0.0);
    BOOST_TEST(advance(o0[52], p1) == interval, boost::test_tools::tolerance(1e-9));
    const double p2 = phaseAfter(0.3);
    BOOST_TEST(advance(p1, p2) == 1.3 * interval, boost::test_tools::tolerance(1e-9));
    const double p3 = phaseAfter(5.0);  // clamped to phase_rate_max
    BOOST_TEST(advance(p2, p3) == c.phase_rate_max * interval, boost::test_tools::tolerance(1e-9));
    Eigen::VectorXd a = Eigen::VectorXd::LinSpaced(24, -0.2, 0.3);
    const Eigen::VectorXd m = mirrorWalkAction(a);
    BOOST_TEST(m[23] == a[23]);
    BOOST_TEST((mirrorWalkAction(m) - a).norm() == 0.0);
    BOOST_CHECK_THROW(mirrorWalkAction(Eigen::VectorXd::Zero(25)), std::invalid_argument);
}

// A trainer reuses its envs across episodes and a resumed run builds them anew: both must give the
// same episode for a seed, or kill-and-resume cannot be bit-identical. The env that ran another
// episode first (with a push, the assistant and a fall) must carry nothing of it over.
BOOST_AUTO_TEST_CASE(a_reused_env_gives_a_fresh_envs_episode_bit_for_bit) {
    for (const char* profile : {"paper", "young"}) {
        BOOST_TEST_CONTEXT("profile " << profile) {
            WalkTaskConfig c;
            c.human_profile = model::parseHumanProfile(profile, "test");
            c.first_push_min = 0.05;
            c.first_push_max = 0.10;
            c.push_max = 400;
            WalkCurriculumConfig curriculum;
            curriculum.enabled = true;
            auto level = std::make_shared<WalkCurriculumLevel>(WalkCurriculumLevel{0.5, 1.0});
            WalkEnv fresh(c, curriculum, level), reused(c, curriculum, level);
            std::mt19937_64 rng(5);
            std::normal_distribution<double> noise(0.0, 0.3);
            reused.reset(3);
            for (int k = 0; k < 40; ++k) {
                Eigen::VectorXd a(kWalkActionSize);
                for (int i = 0; i < a.size(); ++i) a[i] = noise(rng);
                if (reused.step(a).end != StepEnd::kContinue) break;
            }
            // The level then falls to 0, as a curriculum's does: the assistant's last wrench must
            // not stay applied in the reused env.
            *level = WalkCurriculumLevel{0.0, 1.0};
            BOOST_CHECK(fresh.reset(42) == reused.reset(42));
            for (int k = 0; k < 20; ++k) {
                const Eigen::VectorXd a = Eigen::VectorXd::Constant(kWalkActionSize, 0.02 * (k % 5) - 0.04);
                const StepResult rf = fresh.step(a), rr = reused.step(a);
                BOOST_TEST_INFO("step " << k);
                BOOST_CHECK(rf.observation == rr.observation);
                BOOST_CHECK_EQUAL(rf.reward, rr.reward);
                BOOST_CHECK(rf.end == rr.end);
                if (rf.end != StepEnd::kContinue) break;
            }
        }
    }
}

// The landing penalty ([env] w_grf) changes the reward only, by exactly its term: the same seed
// and actions give the same states with and without it, and a landing of the zero-action walker
// (PD tracking of the clip) exceeds a threshold of half a body weight.
BOOST_AUTO_TEST_CASE(the_landing_penalty_is_the_intervals_largest_vertical_force_over_a_threshold) {
    WalkTaskConfig off, on;
    on.w_grf = 2.0;
    on.grf_threshold = 0.5;
    WalkEnv a(off), b(on);
    BOOST_CHECK(a.reset(7) == b.reset(7));
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kWalkActionSize);
    int penalized = 0;
    for (int k = 0; k < 25; ++k) {
        const StepResult ra = a.step(zero), rb = b.step(zero);
        BOOST_REQUIRE(ra.observation == rb.observation);
        const WalkRewardTerms& tb = b.getLastRewardTerms();
        BOOST_CHECK_EQUAL(a.getLastRewardTerms().grf_excess, 0.0);  // not measured when off
        BOOST_CHECK_GE(tb.grf_excess, 0.0);
        BOOST_CHECK_SMALL(ra.reward - rb.reward - on.reward_scale * on.w_grf * tb.grf_excess * tb.grf_excess, 1e-12);
        penalized += tb.grf_excess > 0;
        if (ra.end != StepEnd::kContinue) break;
    }
    BOOST_CHECK_GT(penalized, 5);  // standing and landing on the clip's feet exceed half the weight
    // Read strictly.
    test::ScratchDir dir("grf_config");
    BOOST_CHECK_THROW(loadWalkTaskConfig(dir.write("g.toml", "[env]\ngrf_threshold = 0.1\n").string()), InputError);
    BOOST_CHECK_EQUAL(loadWalkTaskConfig(dir.write("h.toml", "[env]\nw_grf = 1.5\n").string()).w_grf, 1.5);
}

// The clock penalty ([env] w_rate) changes the reward only, by exactly w_rate (rate − 1)² of the
// interval's clamped clock: the same seed and actions give the same states with and without it.
BOOST_AUTO_TEST_CASE(the_clock_penalty_is_the_squared_offset_of_the_chosen_clock) {
    WalkTaskConfig off, on;
    off.phase_rate_action = on.phase_rate_action = true;
    on.w_rate = 3.0;
    WalkEnv a(off), b(on);
    BOOST_CHECK(a.reset(11) == b.reset(11));
    // Clock actions inside the bounds, and one beyond them that the clamp holds at phase_rate_max.
    const double offsets[] = {0.0, 0.2, -0.25, 0.9};
    const double expected[] = {0.0, 0.2, -0.25, on.phase_rate_max - 1.0};
    for (int k = 0; k < 4; ++k) {
        Eigen::VectorXd act = Eigen::VectorXd::Zero(kWalkActionSize + 1);
        act[kWalkActionSize] = offsets[k];
        const StepResult ra = a.step(act), rb = b.step(act);
        BOOST_REQUIRE(ra.observation == rb.observation);
        const WalkRewardTerms& tb = b.getLastRewardTerms();
        BOOST_CHECK_CLOSE(tb.phase_rate_offset + 10.0, expected[k] + 10.0, 1e-9);
        BOOST_CHECK_EQUAL(a.getLastRewardTerms().phase_rate_offset, tb.phase_rate_offset);  // reported when off too
        BOOST_CHECK_SMALL(ra.reward - rb.reward - on.reward_scale * on.w_rate * expected[k] * expected[k], 1e-12);
        if (ra.end != StepEnd::kContinue) break;
    }
    test::ScratchDir dir("rate_config");
    BOOST_CHECK_THROW(loadWalkTaskConfig(dir.write("r.toml", "[env]\nw_rate = -1\n").string()), InputError);
    BOOST_CHECK_EQUAL(loadWalkTaskConfig(dir.write("s.toml", "[env]\nw_rate = 2.5\n").string()).w_rate, 2.5);
}

// [env] reference_stride_scale and reference_cadence_scale give the walker the scaled clip to imitate
// (read strictly, in [0.5, 1.5]).
BOOST_AUTO_TEST_CASE(the_walker_imitates_the_clip_scaled_by_its_gait_scales) {
    test::ScratchDir dir("gait_scale_config");
    const WalkTaskConfig c = loadWalkTaskConfig(
        dir.write("o.toml", "[env]\nreference_stride_scale = 0.9\nreference_cadence_scale = 0.95\n").string());
    const WalkEnv scaled(c), clip{WalkTaskConfig{}};
    const auto& a = scaled.getReference().getReport();
    const auto& b = clip.getReference().getReport();
    BOOST_TEST(a.stride_length == 0.9 * b.stride_length, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(a.period == b.period / 0.95, boost::test_tools::tolerance(1e-12));
    BOOST_CHECK_THROW(loadWalkTaskConfig(dir.write("p.toml", "[env]\nreference_stride_scale = 0.2\n").string()), InputError);
}
