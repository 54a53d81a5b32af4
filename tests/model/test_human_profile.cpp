// The physiological person (model/human_profile.h, model/physiological_actuation.h): Anderson et
// al.'s strength curves read as published, the bound never exceeded, activation as the closed-form
// first-order response, the reflex delay, the older profile's published age differences, and the
// state it keeps (snapshots branch with it).
#define BOOST_TEST_MODULE human_profile
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "config/input_error.h"
#include "config/strict_toml.h"
#include "controllers/control_step.h"
#include "controllers/pd_gains.h"
#include "model/physiological_actuation.h"
#include "model/simulation.h"
#include "test_helpers.h"

using namespace exoguard;
using model::HumanProfile;

namespace {

model::ModelConfig profileConfig(HumanProfile p, model::ExoVariant exo = model::ExoVariant::None) {
    model::ModelConfig c;
    c.human.profile = p;
    c.exo.variant = exo;
    return c;
}

const model::PhysiologicalActuation& actuation(const model::HumanExoSystem& sys) {
    BOOST_REQUIRE(sys.getPhysiologicalActuation() != nullptr);
    return *sys.getPhysiologicalActuation();
}

}  // namespace

BOOST_AUTO_TEST_CASE(paper_has_no_physiology_and_young_is_the_default) {
    BOOST_TEST((model::ModelConfig{}.human.profile == HumanProfile::Young));
    auto paper = test::makeSystem(profileConfig(HumanProfile::Paper));
    BOOST_TEST(paper->getPhysiologicalActuation() == nullptr);
    BOOST_CHECK_THROW(model::parseHumanProfile("elderly", "--human-profile"), InputError);
}

BOOST_AUTO_TEST_CASE(kima_stature_and_anderson_peaks) {
    auto sys = test::makeSystem(profileConfig(HumanProfile::Young));
    // Top of the head box to the bottom of the heel spheres at the zero pose.
    BOOST_TEST(sys->getStature() == 1.701, boost::test_tools::tolerance(0.002));
    const auto& p = actuation(*sys).getProfile();
    const double mgh = sys->getHumanMass() * 9.81 * sys->getStature();
    const int hip = sys->findCoordinate("hip_flexion_l"), knee = sys->findCoordinate("knee_flexion_l"),
              ankle = sys->findCoordinate("ankle_dorsiflexion_l");
    // Anderson 2007 Table 3, men 18-25: c1 of hip flexion/extension, knee flexion/extension,
    // dorsiflexion/plantarflexion. Positive = flexion/dorsiflexion (docs/notation.md).
    BOOST_TEST(p.joints[hip].positive.peak == 0.113 * mgh, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(p.joints[hip].negative.peak == 0.161 * mgh, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(p.joints[knee].positive.peak == 0.087 * mgh, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(p.joints[knee].negative.peak == 0.163 * mgh, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(p.joints[ankle].positive.peak == 0.033 * mgh, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(p.joints[ankle].negative.peak == 0.095 * mgh, boost::test_tools::tolerance(1e-12));
    // Read with Anderson's angle convention (= ours), the optima fall where dynamometry puts them:
    // hip extensors strongest in flexion, flexors near neutral or extended; knee extensors at
    // 50-80 deg of flexion, flexors at 20-40; plantarflexors in dorsiflexion.
    BOOST_TEST(p.joints[hip].negative.c3 > 0.6);
    BOOST_TEST(p.joints[hip].positive.c3 < 0.1);
    BOOST_TEST((p.joints[knee].negative.c3 > 0.87 && p.joints[knee].negative.c3 < 1.4));
    BOOST_TEST((p.joints[knee].positive.c3 > 0.35 && p.joints[knee].positive.c3 < 0.7));
    BOOST_TEST(p.joints[ankle].negative.c3 > 0.2);
    // Every coordinate has both generators, with a positive peak and a source.
    for (const auto& js : p.joints)
        for (const auto* g : {&js.positive, &js.negative}) {
            BOOST_TEST(g->peak > 10);
            BOOST_TEST(!g->source.empty());
        }
}

BOOST_AUTO_TEST_CASE(velocity_curve_is_andersons) {
    model::TorqueGenerator g;
    g.peak = 100;
    g.c4 = 1.578;
    g.c5 = 3.19;
    g.c6 = 0.242;
    BOOST_TEST(model::strengthVelocityFactor(g, 0.0) == 1.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(model::strengthVelocityFactor(g, g.c4) == 0.75, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(model::strengthVelocityFactor(g, g.c5) == 0.5, boost::test_tools::tolerance(1e-12));
    // Continuous through zero, and the floor far past the concentric curve's zero.
    BOOST_TEST(std::abs(model::strengthVelocityFactor(g, 1e-9) - model::strengthVelocityFactor(g, -1e-9)) < 1e-8);
    BOOST_TEST(model::strengthVelocityFactor(g, 20.0) == model::kStrengthFloor, boost::test_tools::tolerance(1e-12));
    // Eccentric: the mirrored concentric curve times (1 - c6 w).
    const double w = -1.0, k = 2 * g.c4 * g.c5;
    const double mirrored = (k - w * (g.c5 - 3 * g.c4)) / (k - w * (2 * g.c5 - 4 * g.c4));
    BOOST_TEST(model::strengthVelocityFactor(g, w) == mirrored * (1 - g.c6 * w), boost::test_tools::tolerance(1e-12));
    // Angle curve: c2 = 0 is angle-independent; otherwise cos(c2 (theta - c3)) above the floor.
    BOOST_TEST(model::strengthAngleFactor(g, 1.3) == 1.0);
    g.c2 = 0.958;
    g.c3 = 0.932;
    BOOST_TEST(model::strengthAngleFactor(g, 0.2) == std::cos(0.958 * (0.2 - 0.932)), boost::test_tools::tolerance(1e-12));
    BOOST_TEST(model::strengthAngleFactor(g, 3.0) == model::kStrengthFloor);
}

BOOST_AUTO_TEST_CASE(the_torque_never_exceeds_the_bound) {
    auto sys = test::makeSystem(profileConfig(HumanProfile::Young));
    const auto& pa = actuation(*sys);
    const int n = pa.numCoordinates();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uq(-1.5, 2.5), uu(-12, 12), ukp(0, 3000), ukd(0, 300), uff(-500, 500);
    SimTK::Vector st = pa.makeInitialState();
    std::vector<double> q(n), u(n), c(model::PhysiologicalActuation::kFields * n);
    double t = 0, worst = -1;
    for (int k = 0; k < 400; ++k) {
        for (int i = 0; i < n; ++i) {
            q[i] = uq(rng);
            u[i] = uu(rng);
            double* ci = &c[model::PhysiologicalActuation::kFields * i];
            ci[0] = uq(rng); ci[1] = uu(rng); ci[2] = ukp(rng); ci[3] = ukd(rng); ci[4] = uff(rng); ci[5] = 1e4;
        }
        pa.update(t, q.data(), u.data(), c.data(), st);
        for (int probe = 0; probe < 5; ++probe) {
            const double tp = t + 0.0005 * probe;
            for (int i = 0; i < n; ++i) {
                const double qi = uq(rng), ui = uu(rng);
                const double tau = pa.torque(st, i, tp, qi, ui);
                const auto [Tp, Tn] = pa.bounds(i, qi, ui);
                BOOST_TEST_REQUIRE(tau <= Tp);
                BOOST_TEST_REQUIRE(tau >= -Tn);
                worst = std::max(worst, std::max(tau / Tp, -tau / Tn));
            }
        }
        t += 0.002;
    }
    // Random commands this large saturate: the test reached the bounds, it did not only sit inside.
    BOOST_TEST(worst > 0.95);
}

BOOST_AUTO_TEST_CASE(activation_is_the_closed_form_first_order_response) {
    auto sys = test::makeSystem(profileConfig(HumanProfile::Young));
    const auto& pa = actuation(*sys);
    const auto& p = pa.getProfile();
    const int n = pa.numCoordinates(), hip = sys->findCoordinate("hip_flexion_l");
    std::vector<double> q(n, 0.0), u(n, 0.0), c(model::PhysiologicalActuation::kFields * n, 0.0);
    SimTK::Vector st = pa.makeInitialState();
    pa.update(0.0, q.data(), u.data(), c.data(), st);  // rest: no excitation
    BOOST_TEST(pa.activations(st, hip, 0.0).first == 0.0);
    // A feedforward of half the bound, held: the excitation reaches the joint after the reflex
    // delay, then activation rises with tau_on towards 0.5 and the negative side stays off.
    const double T = pa.bounds(hip, 0.0, 0.0).first;
    c[model::PhysiologicalActuation::kFields * hip + 4] = 0.5 * T;
    const double h = sys->getConfig().integrator.control_interval;
    const int D = pa.getDelaySteps();
    BOOST_TEST(D == static_cast<int>(std::lround(p.reflex_delay / h)));
    double t = 0;
    for (int k = 1; k <= D + 1; ++k) {  // set before update 1, it arrives at update 1 + D
        t = k * h;
        pa.update(t, q.data(), u.data(), c.data(), st);
    }
    const double t0 = t;
    for (double dt : {0.0, 0.0005, 0.001, 0.0015}) {
        const double expected = 0.5 * (1 - std::exp(-dt / p.activation_time));
        BOOST_TEST(pa.activations(st, hip, t0 + dt).first == expected, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(pa.activations(st, hip, t0 + dt).second == 0.0);
    }
    for (int k = 1; k <= 40; ++k) pa.update(t0 + k * h, q.data(), u.data(), c.data(), st);
    BOOST_TEST(pa.activations(st, hip, t0 + 40 * h).first == 0.5 * (1 - std::exp(-40 * h / p.activation_time)),
               boost::test_tools::tolerance(1e-9));
    // Released: it falls with tau_off.
    c[model::PhysiologicalActuation::kFields * hip + 4] = 0.0;
    const double a0 = pa.activations(st, hip, t0 + 40 * h).first;
    double tr = t0 + 40 * h;
    for (int k = 1; k <= D + 1; ++k) pa.update(tr + k * h, q.data(), u.data(), c.data(), st);
    tr += (D + 1) * h;
    const double aRel = pa.activations(st, hip, tr).first;  // it rose until the release arrived
    BOOST_TEST(aRel > a0);
    for (double dt : {0.001, 0.002})
        BOOST_TEST(pa.activations(st, hip, tr + dt).first == aRel * std::exp(-dt / p.deactivation_time),
                   boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(a_command_step_reaches_the_joint_after_the_reflex_delay) {
    auto sys = test::makeSystem(profileConfig(HumanProfile::Young));
    const auto& pa = actuation(*sys);
    const int n = pa.numCoordinates(), knee = sys->findCoordinate("knee_flexion_l");
    const double h = sys->getConfig().integrator.control_interval;
    std::vector<double> q(n, 0.3), u(n, 0.0), c(model::PhysiologicalActuation::kFields * n, 0.0);
    for (int i = 0; i < n; ++i) {  // hold q = 0.3 with a PD servo
        c[model::PhysiologicalActuation::kFields * i] = 0.3;
        c[model::PhysiologicalActuation::kFields * i + 2] = 200;
        c[model::PhysiologicalActuation::kFields * i + 3] = 10;
    }
    SimTK::Vector st = pa.makeInitialState();
    pa.update(0.0, q.data(), u.data(), c.data(), st);
    const double tau0 = pa.torque(st, knee, 0.001, 0.3, 0.0);
    BOOST_TEST(tau0 == 0.0, boost::test_tools::tolerance(1e-12));
    c[model::PhysiologicalActuation::kFields * knee] = 0.5;  // step the target at t = h
    int firstChange = -1;
    for (int k = 1; k <= 40 && firstChange < 0; ++k) {
        pa.update(k * h, q.data(), u.data(), c.data(), st);
        if (std::abs(pa.torque(st, knee, k * h + 0.5 * h, 0.3, 0.0)) > 1e-9) firstChange = k;
    }
    // Set at update 1, it acts from update 1 + D on: the reflex delay, not before.
    BOOST_TEST(firstChange == 1 + pa.getDelaySteps());
    BOOST_TEST(pa.getDelaySteps() * h == 0.030, boost::test_tools::tolerance(1e-12));
    // A displacement of the joint itself is resisted at once (intrinsic stiffness).
    BOOST_TEST(pa.torque(st, knee, 40 * h, 0.35, 0.0) < pa.torque(st, knee, 40 * h, 0.30, 0.0));
}

BOOST_AUTO_TEST_CASE(older_is_weaker_and_slower_as_published) {
    auto young = test::makeSystem(profileConfig(HumanProfile::Young));
    auto older = test::makeSystem(profileConfig(HumanProfile::Older));
    const auto& y = actuation(*young).getProfile();
    const auto& o = actuation(*older).getProfile();
    auto ratio = [&](const char* name, bool positive) {
        const int i = young->findCoordinate(name);
        return positive ? o.joints[i].positive.peak / y.joints[i].positive.peak
                        : o.joints[i].negative.peak / y.joints[i].negative.peak;
    };
    // Anderson's over-65 men against 18-25: hip flexion and extension about -11 %, knee extension -16 %.
    BOOST_TEST(ratio("hip_flexion_l", true) == 0.101 / 0.113, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(ratio("hip_flexion_l", false) == 0.144 / 0.161, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(ratio("knee_flexion_l", false) == 0.137 / 0.163, boost::test_tools::tolerance(1e-12));
    // Hip abduction (the negative direction of adduction) -34 %.
    BOOST_TEST(ratio("hip_adduction_r", false) == 0.66, boost::test_tools::tolerance(1e-12));
    // Slower torque rise (25-35 % lower rate) and a longer reflex delay.
    BOOST_TEST(y.activation_time / o.activation_time >= 0.65);
    BOOST_TEST(y.activation_time / o.activation_time <= 0.75);
    BOOST_TEST(o.reflex_delay > y.reflex_delay);
}

BOOST_AUTO_TEST_CASE(snapshots_branch_with_the_reflex_history) {
    auto sys = test::makeSystem(profileConfig(HumanProfile::Young, model::ExoVariant::Sagittal));
    model::Simulation sim(*sys);
    SimTK::State s0 = sys->makeDefaultState();
    sim.initialize(s0);
    std::vector<model::JointCommand> cmd(model::HumanExoSystem::kNumActuated);
    std::vector<double> q0(model::HumanExoSystem::kNumActuated);
    sys->getCoordinateValues(s0, q0.data());
    const auto gains = controllers::defaultPdGains();
    for (int i = 0; i < model::HumanExoSystem::kNumActuated; ++i) cmd[i] = {q0[i], 0, gains.kp[i], gains.kd[i], 0, 1e4};
    // The commands through the one control step, as every rollout sets them.
    struct HeldCommands : controllers::HumanController {
        const std::vector<model::JointCommand>& held;
        explicit HeldCommands(const std::vector<model::JointCommand>& c) : held(c) {}
        void reset(const model::HumanExoSystem&, const SimTK::State&) override {}
        void compute(const model::HumanExoSystem&, const SimTK::State&, std::vector<model::JointCommand>& out) override {
            out = held;
        }
    } person(cmd);
    controllers::ControlStep step(sim, person);
    auto run = [&](int steps, int varyAt) {
        for (int k = 0; k < steps; ++k) {
            if (k == varyAt) cmd[0].q_target += 0.2;
            BOOST_REQUIRE(!step.advance().diverged);
        }
    };
    run(30, -1);
    const model::Snapshot snap = sim.saveSnapshot();
    const auto cmdAtSnap = cmd;
    const int n = model::HumanExoSystem::kNumActuated;
    auto branch = [&](bool forgetHistory) {
        sim.restoreSnapshot(snap);
        if (forgetHistory) {  // what a State without the reflex history would do
            SimTK::State s = sim.getState();
            sys->restartPhysiology(s);
            sim.initialize(s);
        }
        cmd = cmdAtSnap;
        run(40, 5);
        std::vector<double> q(n);
        sys->getCoordinateValues(sim.getState(), q.data());
        return q;
    };
    run(40, 5);  // the unbroken run
    std::vector<double> unbroken(n);
    sys->getCoordinateValues(sim.getState(), unbroken.data());
    const auto a = branch(false), b = branch(false), forgot = branch(true);
    double fromUnbroken = 0, fromForgot = 0;
    for (int i = 0; i < n; ++i) {
        BOOST_TEST(a[i] == b[i]);  // two branches from one snapshot: bit for bit
        fromUnbroken = std::max(fromUnbroken, std::abs(a[i] - unbroken[i]));
        fromForgot = std::max(fromForgot, std::abs(a[i] - forgot[i]));
    }
    // The branch continues the unbroken run (to rounding: restoring re-realizes the state), and
    // the history it carries matters: without it the same 80 ms come out otherwise.
    BOOST_TEST(fromUnbroken < 1e-12);
    BOOST_TEST(fromForgot > 1e-5);
}

BOOST_AUTO_TEST_CASE(profile_config_is_read_strictly) {
    model::ModelConfig c;
    const toml::table root = parseTomlText("[model.human]\nprofile = \"older\"\nsex = \"female\"\nheight = 1.6\n", "t.toml");
    StrictTable top(root, "t.toml", "");
    auto m = top.getTable("model");
    model::readModelConfig(*m, c);
    BOOST_TEST((c.human.profile == HumanProfile::Older));
    BOOST_TEST(c.human.sex == "female");
    BOOST_TEST(c.human.height == 1.6);
    for (const char* bad : {"[model.human]\nprofile = \"old\"\n", "[model.human]\nsex = \"x\"\n",
                            "[model.human]\nheight = 0.2\n", "[model.human]\nmass = 70\n"}) {
        model::ModelConfig d;
        const toml::table r = parseTomlText(bad, "bad.toml");
        StrictTable t(r, "bad.toml", "");
        auto mm = t.getTable("model");
        BOOST_CHECK_THROW(model::readModelConfig(*mm, d), InputError);
    }
    // A female older person of 1.6 m: the strength scale follows.
    auto sys = test::makeSystem(c);
    BOOST_TEST(actuation(*sys).getProfile().height == 1.6);
    BOOST_TEST(actuation(*sys).getProfile().sex == "female");
}
