#include "model/semi_explicit_euler_stepper.h"

#include <stdexcept>

#include <fmt/format.h>

using SimTK::ProjectOptions; using SimTK::ProjectResults; using SimTK::Stage; using SimTK::State;
using SimTK::Vector;

namespace exoguard::model {

namespace {

// The options Simbody's integrators project with during a step (IntegratorRep's
// localProjectQAndQErrEstNoThrow): near the current point only, no exception, at the tolerance.
ProjectOptions stepProjectOptions(double tolerance) {
    ProjectOptions o;
    o.setRequiredAccuracy(tolerance);
    o.setOption(ProjectOptions::LocalOnly);
    o.setOption(ProjectOptions::DontThrow);
    return o;
}

}  // namespace

SemiExplicitEulerStepper::SemiExplicitEulerStepper(const SimTK::System& system, double substep,
                                                   double constraint_tolerance)
    : m_system(system), m_h(substep), m_tolerance(constraint_tolerance) {
    if (!(substep > 0))
        throw std::invalid_argument(fmt::format("SemiExplicitEulerStepper: substep {} s, expected > 0", substep));
    if (!(constraint_tolerance > 0))
        throw std::invalid_argument(fmt::format("SemiExplicitEulerStepper: constraint tolerance {}, expected > 0",
                                                constraint_tolerance));
}

SemiExplicitEulerStepper::SemiExplicitEulerStepper(const SimTK::System& system, double substep,
                                                   double constraint_tolerance, const VelocityDampingSource& damping,
                                                   const SimTK::SimbodyMatterSubsystem& matter)
    : SemiExplicitEulerStepper(system, substep, constraint_tolerance) {
    m_damping = &damping;
    m_matter = &matter;
}

void SemiExplicitEulerStepper::initialize(const State& state) {
    // As IntegratorRep::initialize: model, instance, then a forced full-Newton projection.
    m_state = state;
    m_system.realizeModel(m_state);
    m_system.realize(m_state, Stage::Instance);
    if (m_system.hasTimeAdvancedEvents() || m_state.getNEventTriggers() > 0)
        throw std::runtime_error(fmt::format("SemiExplicitEulerStepper: the system has {} event triggers{}; this "
                                             "stepper does not localize events (use a SimTK::Integrator)",
                                             m_state.getNEventTriggers(),
                                             m_system.hasTimeAdvancedEvents() ? " and time-advanced events" : ""));
    ProjectOptions o;
    o.setRequiredAccuracy(m_tolerance);
    o.setOption(ProjectOptions::ForceProjection);
    o.setOption(ProjectOptions::ForceFullNewton);
    ProjectResults r;
    Vector none;
    m_system.realize(m_state, Stage::Time);
    m_system.prescribeQ(m_state);
    m_system.realize(m_state, Stage::Position);
    m_system.projectQ(m_state, none, o, r);  // throws if it fails, as Simbody's initialize
    m_system.prescribeU(m_state);
    m_system.realize(m_state, Stage::Velocity);
    r.clear();
    m_system.projectU(m_state, none, o, r);
    m_system.realize(m_state, Stage::Acceleration);
    m_qdot.resize(m_state.getNQ());
    m_failure.clear();
}

bool SemiExplicitEulerStepper::stepTo(double t_end) {
    // Simbody's takeOneStep choice of the sub-step's end, so the times (and h = t1 - t0) match.
    while (m_state.getTime() < t_end) {
        const double t0 = m_state.getTime();
        double t1;
        if (t_end < t0 + 0.95 * m_h) t1 = t_end;
        else if (t_end > t0 + 1.001 * m_h) t1 = t0 + m_h;
        else t1 = t_end;
        if (!takeSubstep(t1)) return false;
    }
    return true;
}

bool SemiExplicitEulerStepper::takeSubstep(double t1) {
    State& s = m_state;
    // Derivatives at the start (a no-op unless commands or forces were changed since).
    m_system.realize(s, Stage::Acceleration);
    s.autoUpdateDiscreteVariables();
    const double h = t1 - s.getTime();

    // First-order variables first; q's kinematics stay valid (u changes invalidate Velocity only).
    const Vector z1 = s.getZ() + h * s.getZDot();
    Vector u1;
    if (!m_damping) {
        u1 = s.getU() + h * s.getUDot();
    } else {
        Vector du = h * s.getUDot();
        m_damping->linearizeDamping(s, m_linearized);
        m_solver.apply(*m_matter, s, h, m_linearized, du);
        u1 = s.getU() + du;
    }
    s.updZ() = z1;
    s.updU() = u1;
    m_system.prescribeU(s);
    m_system.multiplyByN(s, s.getU(), m_qdot);  // N(q0) u1, on the still-valid old kinematics
    const Vector q1 = s.getQ() + h * m_qdot;
    s.updQ() = q1;
    s.updTime() = t1;
    m_system.realize(s, Stage::Time);
    m_system.prescribeQ(s);
    m_system.realize(s, Stage::Position);
    m_system.prescribeU(s);

    const ProjectOptions o = stepProjectOptions(m_tolerance);
    ProjectResults r;
    Vector none;
    m_system.projectQ(s, none, o, r);
    if (r.getExitStatus() != ProjectResults::Succeeded) {
        m_failure = fmt::format("position projection failed at t = {:.6f} s (tolerance {:g})", t1, m_tolerance);
        return false;
    }
    m_system.prescribeU(s);
    m_system.realize(s, Stage::Velocity);
    r.clear();
    m_system.projectU(s, none, o, r);
    if (r.getExitStatus() != ProjectResults::Succeeded) {
        m_failure = fmt::format("velocity projection failed at t = {:.6f} s (tolerance {:g})", t1, m_tolerance);
        return false;
    }
    ++m_substeps;
    return true;
}

}  // namespace exoguard::model
