// Time stepping of a HumanExoSystem at the control interval (2 ms), with fixed sub-steps,
// pushes, divergence detection and snapshots to branch from.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "model/human_exo_system.h"
#include "model/push.h"
#include "model/semi_explicit_euler_stepper.h"

namespace exoguard::model {

/// Result of one control step.
enum class StepStatus {
    Ok,
    Diverged,  ///< the integrator failed or the state became non-finite: the run is over
};

/// A saved simulation state (continuous and discrete variables, time) to restore and branch from.
struct Snapshot {
    SimTK::State state;
};

class Simulation {
public:
    explicit Simulation(const HumanExoSystem& system);

    /// Starts from `state` (time and all variables); resets the integrator.
    void initialize(const SimTK::State& state);
    /// Advances one control interval. Commands, exo torques and pushes set before the call are
    /// held during it. After Diverged, call initialize() before stepping again.
    StepStatus step();

    /// The current state, realized through Stage::Velocity.
    const SimTK::State& getState() const;
    /// The current state, writable for discrete variables (commands, exo torques) only.
    SimTK::State& updCommandState();
    double getTime() const;
    long long getStepCount() const { return m_steps; }
    const std::string& getDivergenceMessage() const { return m_divergence; }

    void setPushes(std::vector<Push> pushes) { m_pushes = std::move(pushes); }
    const std::vector<Push>& getPushes() const { return m_pushes; }
    /// An extra pelvis wrench (torque, force) in G added to the pushes, held until changed: the
    /// fading "virtual assistant" of a training curriculum. Zero unless set; initialize() clears it.
    void setPelvisAssist(const SimTK::SpatialVec& wrench_G) { m_assist = wrench_G; }

    Snapshot saveSnapshot() const;
    void restoreSnapshot(const Snapshot& snapshot);

    const HumanExoSystem& getModel() const { return m_model; }
    double getControlInterval() const { return m_dt; }

private:
    const HumanExoSystem& m_model;
    // Exactly one of the two: the lean stepper for the fixed-step semi-explicit Euler (the
    // default), a Simbody integrator for the error-controlled kinds.
    std::unique_ptr<SemiExplicitEulerStepper> m_stepper;
    std::unique_ptr<SimTK::Integrator> m_integrator;
    std::vector<Push> m_pushes;
    SimTK::SpatialVec m_assist{SimTK::Vec3(0), SimTK::Vec3(0)};
    double m_dt;
    long long m_steps = 0;
    std::string m_divergence;
};

}  // namespace exoguard::model
