// Simbody's semi-explicit Euler step (SemiExplicitEulerIntegrator, fixed step), operation for
// operation, without the Position realization that Simbody's version repeats in every sub-step.
// Optionally (IntegratorKind::ImplicitDampingEuler) with the velocity update taken linearly
// implicit in the system's stiff damping terms (velocity_damping.h); then it is no longer Simbody's.
#pragma once

#include <string>

#include <Simbody.h>

#include "model/velocity_damping.h"

namespace exoguard::model {

/// Fixed-step semi-explicit Euler on a SimTK::System:
///   u1 = u0 + h udot(t0, q0, u0);  q1 = q0 + h N(q0) u1;  project q1 onto the position
///   constraints, then u1 onto the velocity constraints (LocalOnly, at the constraint tolerance).
///
/// Why not SimTK::SemiExplicitEulerIntegrator: its step sets the new time before it computes
/// N(q0) u1, and setting the time invalidates every stage, so each sub-step realizes Stage::Position
/// of the old q a second time. Here the new time is set after N(q0) u1, so the old q's
/// kinematics, still valid, are used. Everything else is the same arithmetic in the same order,
/// so the trajectories are bitwise the same (test `the_lean_stepper_matches_simbodys_integrator`);
/// it is 1.1-1.2x faster per step (bench/README.md, "The lean stepper").
///
/// Limits: no event triggers and no time-advanced events (checked at initialize: ExoGuard's
/// systems have neither, pushes and commands are held over the control interval by the caller);
/// no time-dependent prescribed motion (ExoGuard has no SimTK::Motion; with one, u would be
/// prescribed at the old time where Simbody prescribes it at the new).
class SemiExplicitEulerStepper {
public:
    /// `substep` [s] > 0; `constraint_tolerance` > 0, as Integrator::setConstraintTolerance.
    SemiExplicitEulerStepper(const SimTK::System& system, double substep, double constraint_tolerance);
    /// The same step with the velocity update taken linearly implicit in the damping that
    /// `damping` linearizes: (M + h G^T Gamma G)(u1 - u0) = h M udot0 (velocity_damping.h).
    /// Not Simbody's operation any more; `matter` must be the system's matter subsystem.
    SemiExplicitEulerStepper(const SimTK::System& system, double substep, double constraint_tolerance,
                             const VelocityDampingSource& damping, const SimTK::SimbodyMatterSubsystem& matter);

    /// As Integrator::initialize: copies `state`, realizes it, projects it onto the constraints
    /// (forced, full Newton) and realizes Stage::Acceleration. Throws std::runtime_error if the
    /// projection fails or the system has events this stepper does not handle.
    void initialize(const SimTK::State& state);

    /// Takes fixed sub-steps until time t_end (the last one shortened or stretched to land on it,
    /// as Simbody's stepTo). Returns false, with the reason in getFailure(), if a projection
    /// failed (Simbody's fixed-step integrator accepts such a step silently); the state is then
    /// left where the failed projection put it. Simbody's own exceptions propagate.
    bool stepTo(double t_end);

    const SimTK::State& getState() const { return m_state; }
    /// Writable for discrete variables (commands, forces held over the step) between steps.
    SimTK::State& updState() { return m_state; }
    double getTime() const { return m_state.getTime(); }
    const std::string& getFailure() const { return m_failure; }
    long long getSubstepCount() const { return m_substeps; }

private:
    bool takeSubstep(double t1);

    const SimTK::System& m_system;
    double m_h;
    double m_tolerance;
    SimTK::State m_state;
    SimTK::Vector m_qdot;  // N(q0) u1, kept to avoid an allocation per sub-step
    std::string m_failure;
    long long m_substeps = 0;
    const VelocityDampingSource* m_damping = nullptr;  // null: Simbody's explicit velocity update
    const SimTK::SimbodyMatterSubsystem* m_matter = nullptr;
    VelocityDamping m_linearized;
    ImplicitDampingSolver m_solver;
};

}  // namespace exoguard::model
