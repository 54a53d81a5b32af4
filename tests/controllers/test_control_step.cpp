// The one control step and the rollout built on it: what each step does, in which order, and what
// it reports (divergence, falls, a monitor's stop), on the standing PD controller.
#define BOOST_TEST_MODULE control_step
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <memory>

#include "controllers/control_step.h"
#include "controllers/pd_gains.h"
#include "controllers/pd_hold_controller.h"
#include "controllers/rollout.h"
#include "model/human_exo_system.h"

using namespace exoguard;

namespace {

std::unique_ptr<model::HumanExoSystem> makeSystem(model::ExoVariant exo = model::ExoVariant::None) {
    model::ModelConfig cfg;
    cfg.human.profile = model::HumanProfile::Paper;  // the ideal servo: the hand loop below sets its commands
    cfg.exo.variant = exo;
    return std::make_unique<model::HumanExoSystem>(
        model::loadHumanDescription(std::string(EXOGUARD_SOURCE_DIR) + "/model/data/kima_human.toml"), cfg);
}

controllers::PdHoldController makeStand(const model::HumanExoSystem& sys, const SimTK::State& s) {
    std::array<double, controllers::kNumActuated> pose;
    sys.getCoordinateValues(s, pose.data());
    return controllers::PdHoldController(controllers::defaultPdGains(), pose);
}

/// A person whose servos are switched off: the body falls.
class LimpController : public controllers::HumanController {
public:
    void reset(const model::HumanExoSystem&, const SimTK::State&) override {}
    void compute(const model::HumanExoSystem&, const SimTK::State&, std::vector<model::JointCommand>& c) override {
        c.assign(controllers::kNumActuated, model::JointCommand{});
    }
};

/// A person whose servo targets are not numbers: the state turns non-finite.
class NanController : public controllers::HumanController {
public:
    void reset(const model::HumanExoSystem&, const SimTK::State&) override {}
    void compute(const model::HumanExoSystem&, const SimTK::State&, std::vector<model::JointCommand>& c) override {
        model::JointCommand j;
        j.kp = 100;
        j.q_target = std::numeric_limits<double>::quiet_NaN();
        c.assign(controllers::kNumActuated, j);
    }
};

/// An ExoController that asks for more than the device has and remembers what it was shown.
class GreedyDevice : public controllers::ExoController {
public:
    void reset() override { ++resets; }
    void compute(const model::DeviceReading& delayed, std::vector<double>& torques) override {
        ++calls;
        last_hip_q = delayed.hip_q;
        for (auto& t : torques) t = 500.0;
    }
    int resets = 0, calls = 0;
    decltype(model::DeviceReading::hip_q) last_hip_q{};
};

}  // namespace

BOOST_AUTO_TEST_CASE(rollout_equals_a_loop_of_control_steps_bit_for_bit) {
    auto sys = makeSystem();
    const SimTK::State s0 = sys->makeDefaultState();
    model::Push push;
    push.magnitude = 150;
    push.direction = 0.3;
    push.start = 0.1;
    push.duration = 0.1;

    model::Simulation a(*sys);
    a.initialize(s0);
    auto standA = makeStand(*sys, a.getState());
    controllers::RolloutOptions o;
    o.duration = 0.4;
    o.pushes = {push};
    o.record = false;
    const auto r = controllers::runRollout(a, standA, nullptr, o);
    BOOST_TEST(!r.fell);
    BOOST_TEST(!r.diverged);
    BOOST_TEST(r.control_steps == 200);

    model::Simulation b(*sys);
    b.initialize(s0);
    b.setPushes({push});
    auto standB = makeStand(*sys, b.getState());
    controllers::ControlStep step(b, standB);
    step.reset();
    for (int k = 0; k < 200; ++k) BOOST_REQUIRE(!step.advance().ended());
    BOOST_TEST(step.getStepCount() == 200);
    BOOST_TEST(a.getTime() == b.getTime());
    const SimTK::Vector& qa = a.getState().getQ();
    const SimTK::Vector& qb = b.getState().getQ();
    for (int i = 0; i < qa.size(); ++i) BOOST_TEST(qa[i] == qb[i]);
    const SimTK::Vector& ua = a.getState().getU();
    const SimTK::Vector& ub = b.getState().getU();
    for (int i = 0; i < ua.size(); ++i) BOOST_TEST(ua[i] == ub[i]);
}

BOOST_AUTO_TEST_CASE(monitor_sees_every_step_and_can_stop_the_rollout) {
    auto sys = makeSystem();
    model::Simulation sim(*sys);
    sim.initialize(sys->makeDefaultState());
    auto stand = makeStand(*sys, sim.getState());
    controllers::RolloutOptions o;
    o.duration = 1.0;
    o.record = true;
    long long seen = 0;
    const auto r = controllers::runRollout(sim, stand, nullptr, o,
                                           [&](const controllers::ControlStep& step, const controllers::StepReport& rep) {
                                               ++seen;
                                               BOOST_TEST(step.getStepCount() == seen);
                                               BOOST_TEST(!rep.ended());
                                               return seen == 25 ? controllers::MonitorVerdict::kStop
                                                                 : controllers::MonitorVerdict::kContinue;
                                           });
    BOOST_TEST(seen == 25);
    BOOST_TEST(r.stopped_by_monitor);
    BOOST_TEST(r.control_steps == 25);
    BOOST_TEST(r.steps.size() == 26u);  // the start and each step
    BOOST_TEST(std::abs(r.sim_seconds - 0.05) < 1e-12);
}

BOOST_AUTO_TEST_CASE(a_limp_person_falls_and_the_step_says_so) {
    auto sys = makeSystem();
    model::Simulation sim(*sys);
    sim.initialize(sys->makeDefaultState());
    LimpController limp;
    controllers::RolloutOptions o;
    o.duration = 5.0;
    o.record = false;
    long long fallSeen = 0;
    const auto r = controllers::runRollout(sim, limp, nullptr, o,
                                           [&](const controllers::ControlStep& step, const controllers::StepReport& rep) {
                                               if (rep.fall.fell) fallSeen = step.getStepCount();
                                               return controllers::MonitorVerdict::kContinue;
                                           });
    BOOST_TEST(r.fell);
    BOOST_TEST(!r.diverged);
    BOOST_TEST(!r.fall_reason.empty());
    // The monitor sees the falling step, then the rollout stops there.
    BOOST_TEST(fallSeen == r.control_steps);
    BOOST_TEST(std::abs(r.fall_time - r.control_steps * sim.getControlInterval()) < 1e-9);
    BOOST_TEST(r.fall_time < 5.0);

    // Without stop_on_fall the rollout goes on to its duration and keeps the first fall.
    model::Simulation sim2(*sys);
    sim2.initialize(sys->makeDefaultState());
    o.duration = r.fall_time + 0.1;
    o.stop_on_fall = false;
    const auto r2 = controllers::runRollout(sim2, limp, nullptr, o);
    BOOST_TEST(r2.fell);
    BOOST_TEST(r2.fall_time == r.fall_time);
    BOOST_TEST(r2.control_steps == std::llround(o.duration / sim2.getControlInterval()));
}

BOOST_AUTO_TEST_CASE(a_diverging_step_is_reported_not_thrown) {
    auto sys = makeSystem();
    model::Simulation sim(*sys);
    sim.initialize(sys->makeDefaultState());
    NanController bad;
    controllers::ControlStep step(sim, bad);
    step.reset();
    const controllers::StepReport& rep = step.advance();
    BOOST_TEST(rep.diverged);
    BOOST_TEST(rep.ended());
    BOOST_TEST(!rep.divergence.empty());
    BOOST_TEST(!rep.fall.fell);  // no fall check on a state that is not one
    BOOST_TEST(step.getStepCount() == 0);

    model::Simulation sim2(*sys);
    sim2.initialize(sys->makeDefaultState());
    controllers::RolloutOptions o;
    o.duration = 0.1;
    const auto r = controllers::runRollout(sim2, bad, nullptr, o);
    BOOST_TEST(r.diverged);
    BOOST_TEST(!r.divergence.empty());
    BOOST_TEST(r.control_steps == 0);
}

BOOST_AUTO_TEST_CASE(held_exo_torques_are_applied_within_the_limit) {
    auto sys = makeSystem(model::ExoVariant::Sagittal);
    model::Simulation sim(*sys);
    sim.initialize(sys->makeDefaultState());
    auto stand = makeStand(*sys, sim.getState());
    controllers::ControlStep step(sim, stand);
    BOOST_CHECK_THROW(step.holdExoTorques({1.0}), std::invalid_argument);
    const int n = sys->numExoActuators();
    step.holdExoTorques(std::vector<double>(n, -1000.0));
    step.reset();
    BOOST_REQUIRE(!step.advance().ended());
    const double limit = sys->getConfig().exo.torque_limit;
    BOOST_REQUIRE(static_cast<int>(step.getAppliedExoTorques().size()) == n);
    for (double t : step.getAppliedExoTorques()) BOOST_TEST(t == -limit);
    for (double t : sys->getExoTorques(sim.getState())) BOOST_TEST(t == -limit);
    // Released, the step leaves the state's exo torques as they were.
    step.releaseExo();
    BOOST_REQUIRE(!step.advance().ended());
    BOOST_TEST(step.getAppliedExoTorques().empty());
    for (double t : sys->getExoTorques(sim.getState())) BOOST_TEST(t == -limit);
}

BOOST_AUTO_TEST_CASE(a_device_reads_the_delayed_sensors_and_needs_them) {
    auto sys = makeSystem(model::ExoVariant::Sagittal);
    model::Simulation sim(*sys);
    sim.initialize(sys->makeDefaultState());
    auto stand = makeStand(*sys, sim.getState());
    GreedyDevice device;
    controllers::ControlStep step(sim, stand);
    step.setDevice(&device);
    step.reset();
    BOOST_TEST(device.resets == 1);
    BOOST_CHECK_THROW(step.advance(), std::logic_error);

    model::SensorConfig sc;
    sc.delay = 0.01;  // five control steps
    model::DeviceSensors sensors(*sys, sc, sim.getControlInterval());
    step.setSensors(&sensors);
    step.reset(false);  // sensors restarted, controllers kept
    BOOST_TEST(device.resets == 1);
    for (int k = 0; k < 10; ++k) BOOST_REQUIRE(!step.advance().ended());
    BOOST_TEST(device.calls == 10);  // not called by the refused step
    for (double q : device.last_hip_q) BOOST_TEST(std::isfinite(q));
    for (double t : step.getAppliedExoTorques()) BOOST_TEST(t == sys->getConfig().exo.torque_limit);
}
