// Unit: the walking environment is deterministic for a seed, its observation is the state of
// exactly observation_delay ago, its reward peaks on the reference.
#define BOOST_TEST_MODULE walk_task
#include <boost/test/unit_test.hpp>

#include "learning/walk_task.h"
#include "model/sensors.h"

using namespace exoguard;
using namespace exoguard::learning;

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
    BOOST_CHECK_THROW(mirrorWalkAction(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}
