// One 2 ms control step: the spine that every rollout, training episode, fall data set, predictor
// score, stability region and stride map is made of. Nothing else advances a Simulation.
//
// In order, each step:
//   1. the human controller writes the 23 joint servo commands from the current state;
//   2. the device writes the exo torques: an ExoController from the delayed sensor reading, or a
//      torque vector held by the caller (a recovery policy's action), or nothing at all;
//   3. the simulation advances one control interval with its pushes (and assist wrench) held;
//   4. the device sensors read the new state (their delay line advances);
//   5. the fall and divergence check.
// Deterministic: the same state, controllers and held inputs give the same step bit for bit.
#pragma once

#include <string>
#include <vector>

#include "controllers/exo_controller.h"
#include "controllers/human_controller.h"
#include "model/fall_detector.h"
#include "model/sensors.h"
#include "model/simulation.h"

namespace exoguard::controllers {

/// What one control step ended in.
struct StepReport {
    bool diverged = false;       ///< the simulation failed; the state is the one before the step
    std::string divergence;      ///< the simulation's message when diverged
    model::FallStatus fall;      ///< the fall check on the state after the step (not run if diverged)
    bool ended() const { return diverged || fall.fell; }
};

/// Advances a Simulation one control interval at a time with a human controller and, optionally, a
/// device and its sensors. It owns none of them: the caller (a scene, an environment) does, so
/// that snapshots of the simulation, the sensors and the controllers can be taken together.
class ControlStep {
public:
    ControlStep(model::Simulation& sim, HumanController& human);

    /// The device sensors the step updates after every step (nullptr: none). An ExoController
    /// reads their delayed reading, so a device needs them.
    void setSensors(model::DeviceSensors* sensors) { m_sensors = sensors; }
    /// An ExoController that sets the exo torques from the delayed sensors each step.
    void setDevice(ExoController* device);
    /// Exo torques held at these values (one per actuator) until changed; replaces a device.
    void holdExoTorques(const std::vector<double>& torques);
    /// Neither a device nor held torques: the step leaves the exo torques in the state untouched.
    void releaseExo();

    /// Starts from the simulation's current state: resets the sensors to it and, when
    /// `controllers` is true, the human controller and the device.
    void reset(bool controllers = true);

    /// One control step (see the file comment).
    const StepReport& advance();

    const StepReport& getLastReport() const { return m_report; }
    /// The exo torques the model applied in the last step, after its torque limit [N m]; empty
    /// when the step did not write them.
    const std::vector<double>& getAppliedExoTorques() const { return m_applied; }
    /// Steps advanced since construction or the last reset().
    long long getStepCount() const { return m_steps; }

    model::Simulation& getSimulation() { return m_sim; }
    const model::Simulation& getSimulation() const { return m_sim; }
    const model::DeviceSensors* getSensors() const { return m_sensors; }
    HumanController& getHumanController() { return m_human; }

private:
    enum class ExoMode { kNone, kDevice, kHeld };

    model::Simulation& m_sim;
    HumanController& m_human;
    model::DeviceSensors* m_sensors = nullptr;
    ExoController* m_device = nullptr;
    ExoMode m_exoMode = ExoMode::kNone;
    std::vector<model::JointCommand> m_commands;
    std::vector<double> m_exoTorques;  ///< asked of the model this step
    std::vector<double> m_applied;     ///< what it applied
    StepReport m_report;
    long long m_steps = 0;
};

}  // namespace exoguard::controllers
