// One rollout: the loop every experiment is made of. It repeats the one control step
// (controllers/control_step.h) for a duration, keeps what validation and learning need, and calls
// an optional monitor after every step, as Drake's Simulator::set_monitor does, which may end it.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "controllers/control_step.h"
#include "controllers/exo_controller.h"
#include "controllers/human_controller.h"
#include "model/push.h"
#include "model/sensors.h"
#include "model/simulation.h"

namespace exoguard::controllers {

struct RolloutOptions {
    double duration = 10.0;            ///< [s] of simulated time
    std::vector<model::Push> pushes;
    bool stop_on_fall = true;
    bool record = true;                ///< keep every step (costs foot-force evaluations)
    model::SensorConfig sensors;
    /// false: keep the controllers' internal state (delay lines) when branching from a snapshot
    /// taken with the same controllers mid-run.
    bool reset_controllers = true;
    /// false: no device sensors are read (a rollout without a device that needs no reading);
    /// ignored when there is a device.
    bool read_sensors = true;
};

/// What a monitor tells the rollout after a step.
enum class MonitorVerdict { kContinue, kStop };

/// Called after every control step that did not diverge (before the rollout acts on a fall), with
/// the step (its simulation, sensors, step count) and its report.
using RolloutMonitor = std::function<MonitorVerdict(const ControlStep& step, const StepReport& report)>;

/// What the recorder keeps of one control step (after it), in G and SI.
struct RecordedStep {
    double t = 0;
    std::array<double, 23> q{}, u{}, tau{};  ///< coordinates, speeds, servo torques
    std::array<double, 23> tau_passive{};    ///< the joints' damping, limit and spring torques
    std::vector<double> exo_tau;             ///< applied exo torques
    SimTK::Vec3 p_GP{0}, p_GCom{0}, v_GCom{0};
    SimTK::Rotation R_GP;                    ///< pelvis orientation
    SimTK::Vec3 v_GP{0};                     ///< pelvis origin velocity
    std::array<SimTK::Vec3, 2> F_foot{SimTK::Vec3(0), SimTK::Vec3(0)};  ///< GRF on left, right foot
    std::array<SimTK::Vec3, 2> p_heel{SimTK::Vec3(0), SimTK::Vec3(0)};  ///< heel sphere centres
    std::array<SimTK::Vec3, 2> p_toe{SimTK::Vec3(0), SimTK::Vec3(0)};
    double constraint_violation = 0;
};

struct RolloutResult {
    bool fell = false;
    double fall_time = -1;             ///< [s], -1 if no fall
    std::string fall_reason;
    bool diverged = false;
    std::string divergence;
    double sim_seconds = 0, wall_seconds = 0;
    double max_constraint_violation = 0;  ///< [m]
    double max_exo_torque = 0;            ///< largest |applied exo torque| [N m]
    bool stopped_by_monitor = false;
    long long control_steps = 0;          ///< steps advanced without divergence
    std::vector<double> com_velocity_change;  ///< per push: |v_com(end) - v_com(start)| [m/s]
    std::vector<RecordedStep> steps;
};

/// Runs from the simulation's current state for options.duration (or until a fall/divergence).
/// Deterministic: the same state, controllers and options give the same result bit for bit.
RolloutResult runRollout(model::Simulation& sim, HumanController& human, ExoController* exo,
                         const RolloutOptions& options, const RolloutMonitor& monitor = {});

}  // namespace exoguard::controllers
