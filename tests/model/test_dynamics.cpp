// Unit: impulse of a push, energy conservation, attachment constraints, the exo torque clamp,
// the sensor delay.
#define BOOST_TEST_MODULE model_dynamics
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "model/delay_line.h"
#include "model/sensors.h"
#include "controllers/pd_hold_controller.h"
#include "controllers/rollout.h"
#include "tests/model/test_helpers.h"

using namespace exoguard;
using namespace exoguard::model;

namespace {

// Free-floating: no contact, the model held in the air (gravity acts vertically only).
ModelConfig freeFloating(ExoVariant v = ExoVariant::None) {
    ModelConfig c = test::withExo(v);
    c.contact.enabled = false;
    return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(push_changes_com_velocity_by_impulse_over_mass) {
    // Newton: a horizontal 800 N push for 50 ms changes the COM's horizontal velocity by
    // F dt / M = 40 / 76.652 = 0.522 m/s (the paper's "roughly 0.5 m/s"), whatever the joints do.
    for (ExoVariant v : {ExoVariant::None, ExoVariant::Sagittal}) {
        auto sys = test::makeSystem(freeFloating(v));
        Simulation sim(*sys);
        SimTK::State s = sys->makeDefaultState();
        sim.initialize(s);
        // Not aligned with the 2 ms grid on purpose: the push impulse must still be exact.
        sim.setPushes({Push{800.0, 0.0, 0.0031, 0.050}});
        const auto& matter = sys->getMatter();
        const SimTK::Vec3 v0 = matter.calcSystemMassCenterVelocityInGround(sim.getState());
        for (int i = 0; i < 40; ++i) BOOST_REQUIRE(sim.step() == StepStatus::Ok);
        const SimTK::Vec3 v1 = matter.calcSystemMassCenterVelocityInGround(sim.getState());
        const double M = sys->getHumanMass() + sys->getExoMass();
        BOOST_TEST_INFO("exo " << toString(v) << " dv " << v1[0] - v0[0]);
        BOOST_CHECK_CLOSE(v1[0] - v0[0], 800.0 * 0.050 / M, 1.0);  // within 1 %
        BOOST_CHECK_SMALL(v1[2] - v0[2], 1e-9);
    }
}

BOOST_AUTO_TEST_CASE(energy_is_conserved_without_contact_damping_or_actuation) {
    // With no contact, damping, limits or actuation the system is conservative. Semi-explicit
    // Euler is symplectic: its energy error oscillates with amplitude O(h) and does not drift (1.2 %
    // of the kinetic energy measured with every joint spinning at 1 rad/s at h = 0.5 ms; we allow
    // 2 %), and must be larger than the error of an accurate RK-Merson run (1e-4 % allowed).
    double worstByKind[2] = {0, 0};
    for (IntegratorKind kind : {IntegratorKind::SemiExplicitEuler, IntegratorKind::RungeKuttaMerson}) {
        ModelConfig c = freeFloating();
        c.limits.enabled = false;
        c.limits.joint_damping = false;
        c.integrator.kind = kind;
        c.integrator.accuracy = 1e-8;
        auto sys = test::makeSystem(c);
        SimTK::State s = sys->makeDefaultState();
        // Spin the limbs: every joint moving at 1 rad/s, the pelvis tumbling.
        std::array<double, 23> q{}, u{};
        for (auto& x : u) x = 1.0;
        sys->setHumanState(s, SimTK::Transform(SimTK::Vec3(0, 2, 0)),
                           SimTK::SpatialVec(SimTK::Vec3(0.5, 0.2, -0.3), SimTK::Vec3(1, 2, 0)), q.data(), u.data());
        Simulation sim(*sys);
        sim.initialize(s);
        const auto& system = sys->getSystem();
        const double E0 = system.calcEnergy(sim.getState());
        const double KE0 = system.calcKineticEnergy(sim.getState());
        double worst = 0;
        for (int i = 0; i < 500; ++i) {
            BOOST_REQUIRE(sim.step() == StepStatus::Ok);
            worst = std::max(worst, std::abs(system.calcEnergy(sim.getState()) - E0));
        }
        const double tol = kind == IntegratorKind::SemiExplicitEuler ? 2e-2 : 1e-6;
        BOOST_TEST_INFO(toString(kind) << ": worst energy error " << worst << " J of KE " << KE0 << " J");
        BOOST_CHECK_LT(worst, tol * KE0);
        worstByKind[kind == IntegratorKind::SemiExplicitEuler ? 0 : 1] = worst;
    }
    BOOST_CHECK_GT(worstByKind[0], worstByKind[1]);
}

BOOST_AUTO_TEST_CASE(attachment_constraints_hold_during_motion) {
    for (ExoVariant v : {ExoVariant::Sagittal, ExoVariant::SagittalFrontal}) {
        auto sys = test::makeSystem(test::withExo(v));
        SimTK::State s = sys->makeDefaultState();
        BOOST_CHECK_LT(sys->calcConstraintViolation(s), 1e-6);
        // Swing the legs hard: PD towards a flexed, abducted pose while the exo pushes.
        std::array<double, 23> pose{};
        sys->getCoordinateValues(s, pose.data());
        pose[0] = 0.6;
        pose[6] = -0.3;
        pose[1] = -0.2;
        controllers::PdHoldController ctrl(controllers::defaultPdGains(), pose);
        Simulation sim(*sys);
        sim.initialize(s);
        controllers::RolloutOptions opt;
        opt.duration = 1.0;
        opt.stop_on_fall = false;
        const auto r = controllers::runRollout(sim, ctrl, nullptr, opt);
        BOOST_TEST_INFO(toString(v) << " worst violation " << r.max_constraint_violation);
        BOOST_CHECK(!r.diverged);
        // Within the integrator's tolerance (1e-6 m, and radians), up to round-off.
        BOOST_CHECK_LE(r.max_constraint_violation, 1.001 * sys->getConfig().integrator.constraint_tolerance);
        BOOST_CHECK_LE(sys->getConfig().integrator.constraint_tolerance, 1e-6);
    }
}

// The two pelvis anchors are two ways of enforcing one rigid attachment (session 16 made the rigid
// mount the default). Spinning free-floating limbs, with and without a 2000 N, 40 ms push on the
// pelvis, they follow the same motion to round-off (measured: 5e-16 m, 2e-15 rad after 0.2 s) and
// both give the push's exact impulse. Walks still part after a second or so: contact amplifies
// round-off (validation/README.md, "One saved state").
BOOST_AUTO_TEST_CASE(the_two_exo_anchors_give_the_same_motion) {
    struct Run {
        SimTK::Vec3 p_GP, dv;
        std::array<double, 23> q;
        double energy;
    };
    auto run = [](PelvisAnchor anchor, bool push) {
        ModelConfig c = freeFloating(ExoVariant::SagittalFrontal);
        c.exo.anchor = anchor;
        auto sys = test::makeSystem(c);
        SimTK::State s = sys->makeDefaultState();
        std::array<double, 23> q{}, u{};
        for (int k = 0; k < 23; ++k) {
            q[k] = 0.2 * std::sin(1.0 + k);
            u[k] = 1.5 * std::cos(2.0 + k);
        }
        sys->setHumanState(s, SimTK::Transform(SimTK::Rotation(0.2, SimTK::YAxis), SimTK::Vec3(0, 2, 0)),
                           SimTK::SpatialVec(SimTK::Vec3(0.5, 0.2, -0.3), SimTK::Vec3(0.3, -0.4, 0.2)), q.data(), u.data());
        Simulation sim(*sys);
        sim.initialize(s);
        if (push) sim.setPushes({Push{2000.0, -150.0 * SimTK::Pi / 180, 0.0101, 0.040}});
        const SimTK::Vec3 v0 = sys->getMatter().calcSystemMassCenterVelocityInGround(sim.getState());
        for (int i = 0; i < 100; ++i) BOOST_REQUIRE(sim.step() == StepStatus::Ok);  // 0.2 s
        Run r{};
        const SimTK::Vec3 v1 = sys->getMatter().calcSystemMassCenterVelocityInGround(sim.getState());
        r.dv = v1 - v0 - SimTK::Vec3(0, -9.81 * sim.getTime(), 0);  // what the push alone did
        r.p_GP = sys->getPelvis().getBodyOriginLocation(sim.getState());
        sys->getCoordinateValues(sim.getState(), r.q.data());
        r.energy = sys->getSystem().calcEnergy(sim.getState());
        return r;
    };
    const auto sys = test::makeSystem(freeFloating(ExoVariant::SagittalFrontal));
    const double M = sys->getHumanMass() + sys->getExoMass(), impulse = 2000.0 * 0.040;
    for (bool push : {false, true}) {
        const Run weld = run(PelvisAnchor::WeldConstraint, push), rigid = run(PelvisAnchor::RigidMount, push);
        double worstQ = 0;
        for (int k = 0; k < 23; ++k) worstQ = std::max(worstQ, std::abs(weld.q[k] - rigid.q[k]));
        BOOST_TEST_INFO("push " << push << ": pelvis apart " << (weld.p_GP - rigid.p_GP).norm() << " m, joints apart "
                        << worstQ << " rad, energies " << weld.energy << " / " << rigid.energy << " J, |dv| "
                        << weld.dv.norm() << " / " << rigid.dv.norm() << " m/s");
        BOOST_CHECK_LT((weld.p_GP - rigid.p_GP).norm(), 1e-9);
        BOOST_CHECK_LT(worstQ, 1e-9);
        BOOST_CHECK(test::near(weld.energy, rigid.energy, 1e-9));
        // Newton: F dt / M (0.9895 m/s), within 0.1 % (the sub-steps sample the push's edges).
        const double expected = push ? impulse / M : 0.0;
        BOOST_CHECK_SMALL(weld.dv.norm() - expected, 1e-3);
        BOOST_CHECK_SMALL(rigid.dv.norm() - expected, 1e-3);
    }
}

// The lean stepper (model/semi_explicit_euler_stepper.h) claims Simbody's semi-explicit Euler step,
// operation for operation, minus a repeated Position realization. Standing on the ground under PD
// towards a pose that swings the legs, pushed hard mid-run, the whole state must match
// SimTK::SemiExplicitEulerIntegrator's (driven as Simulation drove it before session 17) bit for
// bit at every control step: any change in the arithmetic shows up here, amplified by contact.
BOOST_AUTO_TEST_CASE(the_lean_stepper_matches_simbodys_integrator) {
    struct Case { ExoVariant variant; PelvisAnchor anchor; };
    for (const Case& k : {Case{ExoVariant::None, PelvisAnchor::RigidMount},
                          Case{ExoVariant::Sagittal, PelvisAnchor::RigidMount},
                          Case{ExoVariant::SagittalFrontal, PelvisAnchor::WeldConstraint}}) {
        ModelConfig c = test::withExo(k.variant);
        c.exo.anchor = k.anchor;
        auto sys = test::makeSystem(c);
        SimTK::State s0 = sys->makeDefaultState();
        std::array<double, 23> pose{};
        sys->getCoordinateValues(s0, pose.data());
        pose[0] = 0.5;    // a hip flexed, the other side abducted: the feet slide and lift
        pose[1] = -0.2;
        pose[6] = -0.3;
        const auto gains = controllers::defaultPdGains();
        std::vector<JointCommand> commands(23);
        for (int i = 0; i < 23; ++i) commands[i] = {pose[i], 0.0, gains.kp[i], gains.kd[i], 0.0, gains.tau_max[i]};
        sys->setJointCommands(s0, commands);
        if (sys->hasExo()) sys->setExoTorques(s0, std::vector<double>(sys->numExoActuators(), 12.0));
        const std::vector<Push> pushes{Push{600.0, 0.4, 0.2031, 0.05}};

        Simulation lean(*sys);
        lean.initialize(s0);
        lean.setPushes(pushes);
        SimTK::SemiExplicitEulerIntegrator simbody(sys->getSystem(), c.integrator.substep);
        simbody.setConstraintTolerance(c.integrator.constraint_tolerance);
        simbody.setAllowInterpolation(false);
        simbody.setReturnEveryInternalStep(false);
        simbody.setProjectInterpolatedStates(false);
        simbody.initialize(s0);

        const double dt = c.integrator.control_interval;
        int firstMismatch = -1;
        double worst = 0;
        for (int step = 0; step < 300; ++step) {  // 0.6 s
            const double t0 = simbody.getTime(), t1 = t0 + dt;
            sys->setPelvisWrench(simbody.updAdvancedState(),
                                 SimTK::SpatialVec(SimTK::Vec3(0), calcAveragePushForce(pushes, t0, t1)));
            while (simbody.getTime() < t1 - 1e-12) simbody.stepTo(t1);
            BOOST_REQUIRE(lean.step() == StepStatus::Ok);
            const SimTK::Vector d = lean.getState().getY() - simbody.getState().getY();
            const double err = SimTK::max(SimTK::abs(d));
            worst = std::max(worst, err);
            if (firstMismatch < 0 && (err != 0 || lean.getTime() != simbody.getTime())) firstMismatch = step;
        }
        // The motion is not trivial: the push moved the pelvis.
        const SimTK::Vec3 p_GP = sys->getPelvis().getBodyOriginLocation(lean.getState());
        const SimTK::Vec3 p_GP0 = sys->getPelvis().getBodyOriginLocation(s0);
        BOOST_TEST_INFO(toString(k.variant) << " / " << toString(k.anchor) << ": first mismatch at step " << firstMismatch
                        << ", worst |dy| " << worst << ", pelvis moved " << (p_GP - p_GP0).norm() << " m");
        BOOST_CHECK_EQUAL(firstMismatch, -1);
        BOOST_CHECK_GT((p_GP - p_GP0).norm(), 0.05);
    }
}

// The joint force element (HumanExoSystem::JointForcesImpl) replaced Simbody's MobilityLinearDamper,
// MobilityLinearSpring and MobilityLinearStop elements in session 17. Each coordinate's generalized
// force must be the sum of their laws and the servo's: checked here against the formulas, with
// every coordinate past a bound (alternately above and below), moving, and commanded, and with the
// limits and damping switched off by the config.
BOOST_AUTO_TEST_CASE(the_joint_forces_follow_the_damper_spring_stop_and_servo_laws) {
    for (bool passiveOn : {true, false}) {
        ModelConfig c = freeFloating();
        c.limits.enabled = passiveOn;
        c.limits.joint_damping = passiveOn;
        auto sys = test::makeSystem(c);
        const HumanDescription& human = sys->getHuman();
        SimTK::State s = sys->makeDefaultState();
        std::array<double, 23> q{}, u{};
        std::vector<JointCommand> commands(23);
        for (int i = 0; i < 23; ++i) {
            const auto& h = sys->getCoordinates()[i];
            q[i] = i % 2 ? h.range_high + 0.05 + 0.01 * i : h.range_low - 0.04 - 0.01 * i;
            u[i] = 0.3 * std::sin(1.0 + i);
            commands[i] = {0.1 * i, -0.2, 100.0 + i, 5.0, 1.5, i == 3 ? 2.0 : 1e4};  // one saturates
        }
        sys->setHumanState(s, SimTK::Transform(SimTK::Vec3(0, 2, 0)), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)),
                           q.data(), u.data());
        sys->setJointCommands(s, commands);
        sys->getSystem().realize(s, SimTK::Stage::Dynamics);
        const SimTK::Vector& f = sys->getSystem().getMobilityForces(s, SimTK::Stage::Dynamics);
        double worst = 0;
        int engaged = 0;
        for (int i = 0; i < 23; ++i) {
            const auto& h = sys->getCoordinates()[i];
            const auto& mb = sys->getMatter().getMobilizedBody(h.mobod);
            const double qi = mb.getOneQ(s, h.which), ui = mb.getOneU(s, h.which);
            const CoordinateDescription* cd = nullptr;
            for (const auto& b : human.bodies)
                for (const auto& cc : b.coordinates)
                    if (cc.name == h.name) cd = &cc;
            BOOST_REQUIRE(cd);
            double expected = std::clamp(commands[i].kp * (commands[i].q_target - qi) + commands[i].kd * (commands[i].u_target - ui) +
                                             commands[i].tau_ff, -commands[i].tau_max, commands[i].tau_max);
            expected += -cd->stiffness * qi;
            if (passiveOn) {
                expected += -cd->damping * ui;
                const double k = c.limits.stiffness, d = c.limits.dissipation;
                if (qi > h.range_high) expected += std::min(0.0, -k * (qi - h.range_high) * (1 + d * ui)), ++engaged;
                if (qi < h.range_low) expected += std::max(0.0, -k * (qi - h.range_low) * (1 - d * ui)), ++engaged;
            }
            worst = std::max(worst, std::abs(mb.getOneFromUPartition(s, h.which, f) - expected));
        }
        BOOST_TEST_INFO("passive " << passiveOn << ": worst |f - law| " << worst << " N m");
        BOOST_CHECK_LT(worst, 1e-9);
        BOOST_CHECK_EQUAL(engaged, passiveOn ? 23 : 0);
        // The servo and the passive torques the model reports add up to what it applies (the net
        // joint moment the validation compares with inverse-dynamics data).
        std::array<double, 23> servo{}, passive{};
        sys->calcJointTorques(s, servo.data());
        sys->calcPassiveJointTorques(s, passive.data());
        double worstSum = 0, largestPassive = 0;
        for (int i = 0; i < 23; ++i) {
            const auto& h = sys->getCoordinates()[i];
            const auto& mb = sys->getMatter().getMobilizedBody(h.mobod);
            worstSum = std::max(worstSum, std::abs(mb.getOneFromUPartition(s, h.which, f) - (servo[i] + passive[i])));
            largestPassive = std::max(largestPassive, std::abs(passive[i]));
        }
        BOOST_TEST_INFO("worst |f - (servo + passive)| " << worstSum << " N m");
        BOOST_CHECK_LT(worstSum, 1e-9);
        BOOST_CHECK_GT(largestPassive, passiveOn ? 1.0 : 0.1);  // the limit stops are engaged; the ankle spring always is
        // The potential energy holds the springs' and engaged stops' 1/2 k x^2.
        if (passiveOn) {
            double pe = 0;
            for (int i = 0; i < 23; ++i) {
                const auto& h = sys->getCoordinates()[i];
                const double x = q[i] > h.range_high ? q[i] - h.range_high : q[i] - h.range_low;
                pe += 0.5 * c.limits.stiffness * x * x;
            }
            for (const auto& b : human.bodies)
                for (const auto& cc : b.coordinates)
                    if (cc.stiffness > 0) pe += 0.5 * cc.stiffness * q[sys->findCoordinate(cc.name)] * q[sys->findCoordinate(cc.name)];
            const double gravityPe = sys->getHumanMass() * 9.81 * sys->calcHumanComPosition(s)[1];
            BOOST_TEST_INFO("potential energy " << sys->getSystem().calcPotentialEnergy(s) << " J, joints " << pe << " J");
            BOOST_CHECK(test::near(sys->getSystem().calcPotentialEnergy(s), gravityPe + pe, 1e-12, 1e-9));
        }
    }
}

BOOST_AUTO_TEST_CASE(the_lean_stepper_takes_the_configured_substeps_and_rejects_bad_ones) {
    auto sys = test::makeSystem();
    SemiExplicitEulerStepper stepper(sys->getSystem(), 0.0005, 1e-6);
    stepper.initialize(sys->makeDefaultState());
    BOOST_REQUIRE(stepper.stepTo(0.002));
    BOOST_CHECK_EQUAL(stepper.getSubstepCount(), 4);
    BOOST_CHECK_EQUAL(stepper.getTime(), 0.002);
    BOOST_REQUIRE(stepper.stepTo(0.0031));  // 2 full sub-steps and one of 0.1 ms, landing exactly
    BOOST_CHECK_EQUAL(stepper.getSubstepCount(), 7);
    BOOST_CHECK_EQUAL(stepper.getTime(), 0.0031);
    BOOST_CHECK_THROW(SemiExplicitEulerStepper(sys->getSystem(), 0.0, 1e-6), std::invalid_argument);
    BOOST_CHECK_THROW(SemiExplicitEulerStepper(sys->getSystem(), 0.0005, -1.0), std::invalid_argument);
}

// Regression (session 7): assembling the exo projected all speeds by least squares with the exo's
// left at zero, so the person lost most of the given velocity (a 0.97 m/s walking start began at
// 0.28 m/s) and every walker fell in 1.1 s once it wore the exo. The exo must follow the person.
BOOST_AUTO_TEST_CASE(assembling_the_exo_keeps_the_persons_speeds) {
    for (ExoVariant v : {ExoVariant::Sagittal, ExoVariant::SagittalFrontal}) {
        auto sys = test::makeSystem(freeFloating(v));
        SimTK::State s = sys->makeDefaultState();
        std::array<double, 23> q{}, u{};
        for (int k = 0; k < 23; ++k) {
            q[k] = 0.2 * std::sin(1.0 + k);
            u[k] = 1.5 * std::cos(2.0 + k);
        }
        const SimTK::SpatialVec V_GP(SimTK::Vec3(0.3, -0.4, 0.2), SimTK::Vec3(1.1, 0.1, -0.2));
        sys->setHumanState(s, SimTK::Transform(SimTK::Rotation(0.2, SimTK::YAxis), SimTK::Vec3(0, 1, 0)), V_GP,
                           q.data(), u.data());
        std::array<double, 23> uOut{};
        sys->getCoordinateSpeeds(s, uOut.data());
        BOOST_TEST_INFO(toString(v));
        for (int k = 0; k < 23; ++k) BOOST_CHECK_SMALL(uOut[k] - u[k], 1e-9);
        const SimTK::SpatialVec V = sys->getPelvis().getBodyVelocity(s);
        BOOST_CHECK_SMALL((V[0] - V_GP[0]).norm(), 1e-9);
        BOOST_CHECK_SMALL((V[1] - V_GP[1]).norm(), 1e-9);
        BOOST_CHECK_LT(s.getUErr().normInf(), 1e-9);  // the exo moves with the person
        BOOST_CHECK_LE(sys->calcConstraintViolation(s), 0.1 * sys->getConfig().integrator.constraint_tolerance);  // assembly's
    }
}

BOOST_AUTO_TEST_CASE(exo_torque_clamp_holds_whatever_is_asked) {
    auto sys = test::makeSystem(test::withExo(ExoVariant::SagittalFrontal));
    SimTK::State s = sys->makeDefaultState();
    const auto applied = sys->setExoTorques(s, {1000.0, -1e9, NAN, 12.5});
    BOOST_CHECK_EQUAL(applied[0], 30.0);
    BOOST_CHECK_EQUAL(applied[1], -30.0);
    BOOST_CHECK_EQUAL(applied[2], 0.0);
    BOOST_CHECK_EQUAL(applied[3], 12.5);
    const auto held = sys->getExoTorques(s);
    for (int a = 0; a < 4; ++a) BOOST_CHECK_EQUAL(held[a], applied[a]);
    BOOST_CHECK_THROW(sys->setExoTorques(s, {1.0}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(delay_line_is_exact_to_one_step) {
    DelayLine<int> line(20);
    line.reset(-1);
    for (int i = 0; i < 100; ++i) {
        const int out = line.push(i);
        BOOST_CHECK_EQUAL(out, i >= 20 ? i - 20 : -1);
    }
    BOOST_CHECK_EQUAL(delayInSteps(0.040, 0.002, "delay"), 20);
    BOOST_CHECK_THROW(delayInSteps(0.041, 0.002, "delay"), std::exception);
}

BOOST_AUTO_TEST_CASE(device_sensors_deliver_the_reading_of_40_ms_ago) {
    auto sys = test::makeSystem(test::withExo(ExoVariant::Sagittal));
    SimTK::State s = sys->makeDefaultState();
    Simulation sim(*sys);
    sim.initialize(s);
    sim.setPushes({Push{300.0, 0.5, 0.0, 0.2}});  // something that moves
    DeviceSensors sensors(*sys, SensorConfig{}, 0.002);
    sensors.reset(sim.getState());
    std::vector<DeviceReading> newest;
    for (int i = 0; i < 60; ++i) {
        BOOST_REQUIRE(sim.step() == StepStatus::Ok);
        const DeviceReading d = sensors.update(sim.getState());
        newest.push_back(sensors.getNewest());
        if (i >= 20) {
            BOOST_CHECK_EQUAL(d.w_GE[0], newest[i - 20].w_GE[0]);
            BOOST_CHECK_EQUAL(d.hip_q[0], newest[i - 20].hip_q[0]);
            BOOST_CHECK_EQUAL(d.v_GCom[2], newest[i - 20].v_GCom[2]);
        }
    }
    BOOST_CHECK_NE(newest[59].v_GCom[2], newest[39].v_GCom[2]);  // the test saw motion
}
