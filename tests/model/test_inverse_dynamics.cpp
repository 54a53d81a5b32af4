// Unit: inverse dynamics of a simulated motion gives back the joint torques that drove it.
//
// Semi-explicit Euler advances u_{n+1} = u_n + h udot(q_n, u_n), so (u_{n+1} - u_n) / h is the
// exact acceleration of state n: inverse dynamics at state n must return the applied torques to
// round-off, times the conditioning of the mass matrix. We allow 1e-6 N m on torques of ~10 N m
// (a mismatch in any force element would show up at the 1 N m level). The test does not show the
// clip's estimated ground forces are right: only that the dynamics are inverted consistently.
#define BOOST_TEST_MODULE inverse_dynamics
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "model/inverse_dynamics.h"
#include "tests/model/test_helpers.h"

using namespace exoguard;
using namespace exoguard::model;

BOOST_AUTO_TEST_CASE(simulated_motion_gives_back_its_torques) {
    ModelConfig c = test::paperConfig();  // the servo law it inverts
    c.integrator.control_interval = 0.0005;  // one integrator step per control step
    c.integrator.substep = 0.0005;
    auto sys = test::makeSystem(c);
    SimTK::State s = sys->makeDefaultState();
    Simulation sim(*sys);
    sim.initialize(s);
    sim.setPushes({Push{150.0, 0.3, 0.0, 1.0}});  // contact, limits and a push all active
    double worst = 0;
    for (int n = 0; n < 200; ++n) {
        std::vector<JointCommand> cmd(23);
        std::array<double, 23> want{};
        for (int i = 0; i < 23; ++i) {
            want[i] = 10.0 * std::sin(0.3 * i + 40.0 * n * 0.0005);  // feed-forward only
            cmd[i].tau_ff = want[i];
        }
        sys->setJointCommands(sim.updCommandState(), cmd);
        const SimTK::State before = sim.getState();
        BOOST_REQUIRE(sim.step() == StepStatus::Ok);
        const SimTK::Vector udot = (sim.getState().getU() - before.getU()) / 0.0005;
        const auto tau = calcJointMomentsOfSimulatedState(*sys, before, udot);
        for (int i = 0; i < 23; ++i) worst = std::max(worst, std::abs(tau[i] - want[i]));
    }
    BOOST_TEST_MESSAGE("worst torque error " << worst << " N m");
    BOOST_CHECK_LT(worst, 1e-6);
}
