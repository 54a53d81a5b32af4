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
