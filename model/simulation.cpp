#include "model/simulation.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

using SimTK::AbstractValue; using SimTK::Body; using SimTK::CPodes; using SimTK::CPodesIntegrator;
using SimTK::ConstrainedBodyIndex; using SimTK::Constraint; using SimTK::DiscreteVariableIndex;
using SimTK::Force; using SimTK::GeneralForceSubsystem; using SimTK::Inertia; using SimTK::Infinity;
using SimTK::Integrator; using SimTK::MassProperties; using SimTK::Mat33; using SimTK::MobilizedBody;
using SimTK::MobilizedBodyIndex; using SimTK::MobilizerQIndex; using SimTK::MobilizerUIndex;
using SimTK::MultibodySystem; using SimTK::NaN; using SimTK::Pi; using SimTK::Real; using SimTK::Rotation;
using SimTK::RungeKuttaMersonIntegrator; using SimTK::SemiExplicitEulerIntegrator;
using SimTK::SimbodyMatterSubsystem; using SimTK::SmoothSphereHalfSpaceForce; using SimTK::SpatialVec;
using SimTK::Stage; using SimTK::State; using SimTK::Transform; using SimTK::UnitVec3; using SimTK::Value;
using SimTK::Vec3; using SimTK::Vector; using SimTK::Vector_; using SimTK::XAxis; using SimTK::YAxis;
using SimTK::ZAxis;

namespace exoguard::model {

namespace {

std::unique_ptr<Integrator> makeIntegrator(const MultibodySystem& system, const IntegratorConfig& c) {
    std::unique_ptr<Integrator> integ;
    switch (c.kind) {
        case IntegratorKind::SemiExplicitEuler:
            integ = std::make_unique<SemiExplicitEulerIntegrator>(system, c.substep);
            break;
        case IntegratorKind::ImplicitDampingEuler:  // Simbody has no such integrator
            throw std::logic_error("makeIntegrator: implicit_damping_euler is stepped by SemiExplicitEulerStepper");
        case IntegratorKind::RungeKuttaMerson:
            integ = std::make_unique<RungeKuttaMersonIntegrator>(system);
            integ->setAccuracy(c.accuracy);
            break;
        case IntegratorKind::CPodes:
            integ = std::make_unique<CPodesIntegrator>(system, CPodes::BDF, CPodes::Newton);
            integ->setAccuracy(c.accuracy);
            break;
    }
    integ->setConstraintTolerance(c.constraint_tolerance);
    integ->setAllowInterpolation(false);   // commands are held over the interval: step exactly
    integ->setReturnEveryInternalStep(false);
    integ->setProjectInterpolatedStates(false);
    return integ;
}

bool finite(const Vector& v) {
    for (int i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

}  // namespace

Simulation::Simulation(const HumanExoSystem& model)
    : m_model(model), m_dt(model.getConfig().integrator.control_interval) {
    const IntegratorConfig& c = model.getConfig().integrator;
    if (c.kind == IntegratorKind::SemiExplicitEuler)
        // Fixed sub-steps: 4 x 0.5 ms per 2 ms control step was stable with the light foot
        // where a single 2 ms step blew up (DEPENDENCY_NOTES). Simbody's own integrator gives the
        // same trajectory, bit for bit, but realizes each sub-step's kinematics twice.
        m_stepper = std::make_unique<SemiExplicitEulerStepper>(model.getSystem(), c.substep, c.constraint_tolerance);
    else if (c.kind == IntegratorKind::ImplicitDampingEuler)
        m_stepper = std::make_unique<SemiExplicitEulerStepper>(model.getSystem(), c.substep, c.constraint_tolerance,
                                                               model, model.getMatter());
    else
        m_integrator = makeIntegrator(model.getSystem(), c);
}

void Simulation::initialize(const State& state) {
    if (m_stepper) m_stepper->initialize(state);
    else m_integrator->initialize(state);
    m_divergence.clear();
    m_assist = SpatialVec(Vec3(0), Vec3(0));  // a new run starts without the last run's assistant
}

StepStatus Simulation::step() {
    if (!m_divergence.empty()) return StepStatus::Diverged;
    const double t0 = getTime(), t1 = t0 + m_dt;
    m_model.setPelvisWrench(updCommandState(), m_assist + SpatialVec(Vec3(0), calcAveragePushForce(m_pushes, t0, t1)));
    try {
        if (m_stepper) {
            if (!m_stepper->stepTo(t1)) {
                m_divergence = "integrator failed: " + m_stepper->getFailure();
                return StepStatus::Diverged;
            }
        } else {
            // Step until exactly t1 (report time); events are not used.
            while (m_integrator->getTime() < t1 - 1e-12) {
                Integrator::SuccessfulStepStatus st = m_integrator->stepTo(t1);
                if (st == Integrator::EndOfSimulation) {
                    m_divergence = fmt::format("integrator stopped at t = {:.4f} s: {}", m_integrator->getTime(),
                                               m_integrator->getTerminationReasonString(m_integrator->getTerminationReason()));
                    return StepStatus::Diverged;
                }
            }
        }
        // The integrator leaves its state realized after a clean step. Under wild random actions a
        // Release build of Simbody once returned one whose Velocity-stage cache was stale (the first
        // rollout of a fresh `train walk` threw reading the COM velocity); realizing here costs
        // nothing when it is current and turns such a step into a reported divergence otherwise.
        m_model.getSystem().realize(getState(), Stage::Velocity);
    } catch (const std::exception& e) {
        m_divergence = fmt::format("integrator failed at t = {:.4f} s: {}", t0, e.what());
        return StepStatus::Diverged;
    }
    const State& after = getState();
    if (!finite(after.getQ()) || !finite(after.getU())) {
        m_divergence = fmt::format("state became non-finite at t = {:.4f} s", t1);
        return StepStatus::Diverged;
    }
    // A finite state can have blown up all the same: the explicit step at 2 ms threw the pelvis
    // 7.9 km below the floor in 14 ms, which the fall detector then called a fall. No part of a
    // person moves at kMaxSpeed m/s or turns at kMaxSpeed rad/s (80 turns a second).
    constexpr double kMaxSpeed = 500.0;
    const Vector& u = after.getU();
    for (int i = 0; i < u.size(); ++i)
        if (std::abs(u[i]) > kMaxSpeed) {
            m_divergence = fmt::format("the integration blew up at t = {:.4f} s: generalized speed {} is {:.3g} "
                                       "(beyond {} m/s or rad/s); a smaller --substep or implicit_damping_euler "
                                       "integrates it",
                                       t1, i, u[i], kMaxSpeed);
            return StepStatus::Diverged;
        }
    ++m_steps;
    return StepStatus::Ok;
}

const State& Simulation::getState() const { return m_stepper ? m_stepper->getState() : m_integrator->getState(); }
State& Simulation::updCommandState() { return m_stepper ? m_stepper->updState() : m_integrator->updAdvancedState(); }
double Simulation::getTime() const { return getState().getTime(); }

Snapshot Simulation::saveSnapshot() const { return Snapshot{getState()}; }

void Simulation::restoreSnapshot(const Snapshot& snapshot) { initialize(snapshot.state); }

}  // namespace exoguard::model
