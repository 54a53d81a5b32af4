// Unit and regression: the pieces of IntegratorKind::ImplicitDampingEuler (model/velocity_damping.h).
// The composite-rigid-body mass matrix against Simbody's calcM; the linearized damping against
// Simbody's own forces differentiated numerically; and the step against a tight reference, where
// semi-explicit Euler at the same step fails.
#define BOOST_TEST_MODULE implicit_damping
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "controllers/pd_gains.h"
#include "controllers/pd_hold_controller.h"
#include "model/velocity_damping.h"
#include "tests/model/test_helpers.h"

using namespace exoguard;
using namespace exoguard::model;

namespace {

// A pose away from every symmetry: each coordinate inside its range, the pelvis tilted and
// turned; speeds nonzero.
void setScrambledState(const HumanExoSystem& sys, SimTK::State& s, double pelvisHeight, const SimTK::Vec3& v_pelvis,
                       double speedScale) {
    std::array<double, 23> q{}, u{};
    for (int i = 0; i < 23; ++i) {
        const auto& c = sys.getCoordinates()[i];
        q[i] = c.range_low + (c.range_high - c.range_low) * (0.3 + 0.4 * (0.5 + 0.5 * std::sin(1.7 * i + 0.3)));
        u[i] = speedScale * std::cos(0.9 * i + 0.2);
    }
    const SimTK::Rotation R(SimTK::BodyRotationSequence, 0.1, SimTK::XAxis, 0.4, SimTK::YAxis, -0.05, SimTK::ZAxis);
    sys.setHumanState(s, SimTK::Transform(R, SimTK::Vec3(0.2, pelvisHeight, -0.1)),
                      SimTK::SpatialVec(SimTK::Vec3(0.1, -0.2, 0.05) * speedScale, v_pelvis), q.data(), u.data());
}

// Every applied force as generalized forces: mobility forces plus J^T of the body forces.
Eigen::VectorXd appliedGeneralizedForces(const HumanExoSystem& sys, const SimTK::State& s) {
    sys.getSystem().realize(s, SimTK::Stage::Dynamics);
    SimTK::Vector f;
    sys.getMatter().multiplyBySystemJacobianTranspose(s, sys.getSystem().getRigidBodyForces(s, SimTK::Stage::Dynamics), f);
    f += sys.getSystem().getMobilityForces(s, SimTK::Stage::Dynamics);
    Eigen::VectorXd out(f.size());
    for (int i = 0; i < f.size(); ++i) out[i] = f[i];
    return out;
}

// -d f / d u by central differences of Simbody's forces.
Eigen::MatrixXd numericalDamping(const HumanExoSystem& sys, const SimTK::State& s0, double eps) {
    const int n = s0.getNU();
    Eigen::MatrixXd K(n, n);
    SimTK::State s = s0;
    for (int j = 0; j < n; ++j) {
        s.updU()[j] = s0.getU()[j] + eps;
        const Eigen::VectorXd fp = appliedGeneralizedForces(sys, s);
        s.updU()[j] = s0.getU()[j] - eps;
        const Eigen::VectorXd fm = appliedGeneralizedForces(sys, s);
        s.updU()[j] = s0.getU()[j];
        K.col(j) = -(fp - fm) / (2 * eps);
    }
    return K;
}

void setPdCommands(const HumanExoSystem& sys, SimTK::State& s) {
    const auto gains = controllers::defaultPdGains();
    std::vector<JointCommand> commands(23);
    for (int i = 0; i < 23; ++i) commands[i] = {0.05 * i, 0.1, gains.kp[i], gains.kd[i], 0.0, i == 5 ? 1e-3 : gains.tau_max[i]};
    sys.setJointCommands(s, commands);  // coordinate 5's servo saturates: its kd must drop out
}

// Linearizes `s` (commands set) and checks K against -df/du of Simbody's forces to `tolerance` of
// its largest entry; returns the linearization and that entry.
std::pair<VelocityDamping, double> checkLinearization(const HumanExoSystem& sys, SimTK::State& s, double tolerance) {
    setPdCommands(sys, s);
    sys.getSystem().realize(s, SimTK::Stage::Velocity);
    VelocityDamping lin;
    sys.linearizeDamping(s, lin);
    Eigen::MatrixXd K;
    TreeHinges tree;
    calcTreeHinges(sys.getMatter(), s, tree);
    calcDampingMatrix(sys.getMatter(), s, tree, lin, K);
    const Eigen::MatrixXd Kfd = numericalDamping(sys, s, 1e-6);
    const double err = (K - Kfd).cwiseAbs().maxCoeff(), scale = Kfd.cwiseAbs().maxCoeff();
    BOOST_TEST_INFO("max |K - K_fd| " << err << " of max |K_fd| " << scale);

    BOOST_CHECK_LT(err, tolerance * scale);
    return {lin, scale};
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_composite_body_mass_matrix_equals_simbodys) {
    for (ExoVariant v : {ExoVariant::None, ExoVariant::Sagittal, ExoVariant::SagittalFrontal}) {
        auto sys = test::makeSystem(test::withExo(v));
        SimTK::State s = sys->makeDefaultState();
        setScrambledState(*sys, s, 1.3, SimTK::Vec3(0.4, 0.1, -0.3), 1.0);
        sys->getSystem().realize(s, SimTK::Stage::Position);
        SimTK::Matrix Ms;
        sys->getMatter().calcM(s, Ms);
        Eigen::MatrixXd M;
        TreeHinges tree;
        calcTreeHinges(sys->getMatter(), s, tree);
        calcMassMatrix(sys->getMatter(), s, tree, M);
        BOOST_REQUIRE_EQUAL(M.rows(), Ms.nrow());
        double worst = 0, largest = 0;
        for (int i = 0; i < Ms.nrow(); ++i)
            for (int j = 0; j < Ms.ncol(); ++j) {
                worst = std::max(worst, std::abs(M(i, j) - Ms(i, j)));
                largest = std::max(largest, std::abs(Ms(i, j)));
            }
        BOOST_TEST_INFO("exo " << toString(v) << ": nu " << M.rows() << ", largest |M_ij| " << largest << ", worst diff "
                               << worst);
        BOOST_CHECK_LT(worst, 1e-12 * largest);
        BOOST_CHECK_GT(largest, 50.0);  // the whole body's mass is in it
    }
}

// Standing with the feet at rest (friction in its viscous range, no slip): every term of the
// linearization is exact there, so K must equal -df/du of Simbody's forces.
BOOST_AUTO_TEST_CASE(the_damping_linearization_matches_simbodys_forces_with_the_feet_at_rest) {
    auto sys = test::makeSystem(test::withExo(ExoVariant::Sagittal));
    SimTK::State s = sys->makeDefaultState();  // standing, spheres pressed into the ground
    const auto [lin, scale] = checkLinearization(*sys, s, 1e-5);
    BOOST_CHECK_EQUAL(lin.stations.size(), 8u);  // every sphere carries weight
    BOOST_CHECK_EQUAL(lin.mobilities.size(), 23u);
    BOOST_CHECK_GT(scale, 1e3);  // the friction and the servos are in it
}

// The young person's joints (model/physiological_actuation.h): the linearization takes the whole
// torque's slope in u (intrinsic damping, force-velocity curves, the saturated bound), so standing
// with the commands of setPdCommands (several joints saturated) it matches Simbody's forces too.
// Where Anderson's eccentric curve makes strength fall with speed the slope is negative damping,
// which the linearization leaves explicit (as the friction's Stribeck slope), so a moving state
// is not compared entry by entry.
BOOST_AUTO_TEST_CASE(the_damping_linearization_matches_the_young_persons_forces) {
    ModelConfig c = test::withExo(ExoVariant::Sagittal);
    c.human.profile = HumanProfile::Young;
    auto sys = test::makeSystem(c);
    SimTK::State s = sys->makeDefaultState();
    const auto [lin, scale] = checkLinearization(*sys, s, 1e-5);
    BOOST_CHECK_EQUAL(lin.mobilities.size(), 23u);
    BOOST_CHECK_GT(scale, 1e3);
}

// Sliding at 0.5 m/s, past the transition velocity, without contact dissipation (so the friction
// does not depend on the normal speed, the one coupling the linearization leaves explicit): the
// saturated friction's block g (I - t t^T) must match too, and the joints' terms with it.
BOOST_AUTO_TEST_CASE(the_damping_linearization_matches_simbodys_forces_while_sliding) {
    ModelConfig c = test::withExo(ExoVariant::None);
    c.contact.dissipation = 0;
    auto sys = test::makeSystem(c);
    SimTK::State s = sys->makeDefaultState();
    const SimTK::Transform X_GP = sys->getPelvis().getBodyTransform(s);
    std::array<double, 23> q{}, u{};
    sys->getCoordinateValues(s, q.data());
    sys->setHumanState(s, X_GP, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0.4, 0, 0.3)), q.data(), u.data());
    const auto [lin, scale] = checkLinearization(*sys, s, 1e-5);
    BOOST_CHECK_EQUAL(lin.stations.size(), 8u);
    BOOST_CHECK_GT(scale, 1e3);
}

// In the air, every coordinate past a bound and moving (alternately above and below, as the joint
// force test of test_dynamics.cpp): the limit stops' dissipation, the joint damping and the
// servos' rate gains must match too.
BOOST_AUTO_TEST_CASE(the_damping_linearization_matches_simbodys_forces_past_the_joint_limits) {
    ModelConfig c = test::withExo(ExoVariant::None);
    c.contact.enabled = false;
    auto sys = test::makeSystem(c);
    SimTK::State s = sys->makeDefaultState();
    std::array<double, 23> q{}, u{};
    for (int i = 0; i < 23; ++i) {
        const auto& h = sys->getCoordinates()[i];
        q[i] = i % 2 ? h.range_high + 0.05 + 0.01 * i : h.range_low - 0.04 - 0.01 * i;
        u[i] = 0.3 * std::sin(1.0 + i);
    }
    sys->setHumanState(s, SimTK::Transform(SimTK::Vec3(0, 2, 0)), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)),
                       q.data(), u.data());
    const auto [lin, scale] = checkLinearization(*sys, s, 1e-6);
    BOOST_CHECK(lin.stations.empty());
    BOOST_CHECK_GT(scale, 10.0);
}

// Standing under PD with a 100 N push (the bench's accuracy trial, bench/README.md), against
// RK-Merson at 1e-8. ImplicitDampingEuler at 2 ms must stay within 5 mm and converge at first
// order (1 ms: at most 0.7x the 2 ms error); semi-explicit Euler at 2 ms, the negative control,
// must not (it diverges here: the friction and the ankle damping are beyond its stability limit).
BOOST_AUTO_TEST_CASE(implicit_damping_euler_follows_a_tight_reference_at_2ms_where_semi_explicit_euler_fails) {
    auto run = [](IntegratorConfig ic, std::vector<SimTK::Vec3>& path) {
        ModelConfig c = test::withExo(ExoVariant::Sagittal);
        c.integrator = ic;
        auto sys = test::makeSystem(c);
        const SimTK::State s0 = sys->makeDefaultState();
        std::array<double, 23> pose{};
        sys->getCoordinateValues(s0, pose.data());
        controllers::PdHoldController ctrl(controllers::defaultPdGains(), pose);
        Simulation sim(*sys);
        sim.initialize(s0);
        sim.setPushes({Push{100.0, 0.0, 0.3, 0.2}});
        ctrl.reset(*sys, sim.getState());
        std::vector<JointCommand> commands;
        path.clear();
        for (int k = 0; k < 500; ++k) {  // 1 s
            ctrl.compute(*sys, sim.getState(), commands);
            sys->setJointCommands(sim.updCommandState(), commands);
            if (sim.step() != StepStatus::Ok) return false;
            path.push_back(sys->getPelvis().getBodyOriginLocation(sim.getState()));
        }
        return true;
    };
    auto maxError = [](const std::vector<SimTK::Vec3>& a, const std::vector<SimTK::Vec3>& b) {
        double e = 0;
        for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) e = std::max(e, (a[k] - b[k]).norm());
        return e;
    };
    IntegratorConfig tight;
    tight.kind = IntegratorKind::RungeKuttaMerson;
    tight.accuracy = 1e-8;
    tight.constraint_tolerance = 1e-10;
    std::vector<SimTK::Vec3> ref, p2, p1, pe;
    BOOST_REQUIRE(run(tight, ref));
    BOOST_REQUIRE_GT((ref.back() - ref.front()).norm(), 0.005);  // the push moved the pelvis
    IntegratorConfig implicit2;
    implicit2.kind = IntegratorKind::ImplicitDampingEuler;
    implicit2.substep = 0.002;
    IntegratorConfig implicit1 = implicit2;
    implicit1.substep = 0.001;
    IntegratorConfig explicit2;
    explicit2.substep = 0.002;
    BOOST_REQUIRE(run(implicit2, p2));
    BOOST_REQUIRE(run(implicit1, p1));
    const bool explicitOk = run(explicit2, pe);
    const double e2 = maxError(p2, ref), e1 = maxError(p1, ref);
    const double ee = explicitOk ? maxError(pe, ref) : INFINITY;
    BOOST_TEST_INFO("max pelvis error: implicit 2 ms " << e2 << " m, 1 ms " << e1 << " m; semi-explicit 2 ms "
                                                       << (explicitOk ? std::to_string(ee) + " m" : "diverged"));
    BOOST_CHECK_LT(e2, 5e-3);
    BOOST_CHECK_LT(e1, 0.7 * e2);
    BOOST_CHECK_GT(ee, 0.1);
}

// Rollouts branch from saved states (training, fall data, stability regions): on either fixed-step
// kind, two runs restored from one snapshot must agree bit for bit (the implicit step keeps no
// history between steps: it linearizes the state it is given).
BOOST_AUTO_TEST_CASE(runs_restored_from_one_snapshot_agree_bit_for_bit_on_both_fixed_step_kinds) {
    for (IntegratorKind kind : {IntegratorKind::SemiExplicitEuler, IntegratorKind::ImplicitDampingEuler}) {
        ModelConfig c = test::withExo(ExoVariant::Sagittal);
        c.integrator.kind = kind;
        c.integrator.substep = kind == IntegratorKind::ImplicitDampingEuler ? 0.002 : 0.0005;
        auto sys = test::makeSystem(c);
        const SimTK::State s0 = sys->makeDefaultState();
        std::array<double, 23> pose{};
        sys->getCoordinateValues(s0, pose.data());
        pose[0] = 0.4;  // the legs swing and the feet slide: contact and damping at work
        pose[6] = -0.3;
        controllers::PdHoldController ctrl(controllers::defaultPdGains(), pose);
        Simulation sim(*sys);
        sim.initialize(s0);
        sim.setPushes({Push{400.0, 0.5, 0.1, 0.05}});
        ctrl.reset(*sys, sim.getState());
        std::vector<JointCommand> commands;
        auto advance = [&](int n) {
            for (int k = 0; k < n; ++k) {
                ctrl.compute(*sys, sim.getState(), commands);
                sys->setJointCommands(sim.updCommandState(), commands);
                BOOST_REQUIRE(sim.step() == StepStatus::Ok);
            }
            return sim.getState().getY();
        };
        advance(60);
        const Snapshot snap = sim.saveSnapshot();
        sim.restoreSnapshot(snap);
        const SimTK::Vector a = advance(150);
        sim.restoreSnapshot(snap);
        const SimTK::Vector b = advance(150);
        BOOST_TEST_INFO(toString(kind) << ": max |a - b| " << SimTK::max(SimTK::abs(a - b)));
        BOOST_CHECK(SimTK::max(SimTK::abs(a - b)) == 0.0);
        BOOST_CHECK_GT(SimTK::max(SimTK::abs(a - snap.state.getY())), 0.01);  // it moved
    }
}
