// The peer benchmark's engines: the same 29-DoF human (model/data/kima_human.toml), the same
// contact spheres and the same PD-driven stand-and-squat motion in Simbody (ExoGuard's
// HumanExoSystem), DART 6.12 and MuJoCo 2.2.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "controllers/pd_gains.h"
#include "model/human_exo_system.h"
#include "model/model_config.h"
#include "model/model_description.h"

namespace exoguard::bench {

constexpr int kNumActuated = model::HumanExoSystem::kNumActuated;
using Array23 = std::array<double, kNumActuated>;

/// The motion every engine runs: joint PD towards the standing pose plus a slow squat (knee,
/// hip flexion and ankle dorsiflexion targets on a raised-cosine at `squat_frequency`), and
/// ExoGuard's ankle balance term on the pelvis tilt (controllers/pd_hold_controller.h).
struct MotionSpec {
    double duration = 10.0;            ///< simulated seconds per run [s]
    double control_interval = 0.002;   ///< [s]
    double squat_frequency = 0.5;      ///< [Hz]
    double knee_amplitude = 0.6;       ///< peak knee flexion added to the pose [rad]; hip flexion
                                       ///< and ankle dorsiflexion get half of it (trunk stays upright)
    double balance_k_tilt = 4000;      ///< ankle balance stiffness on pelvis pitch/roll [N m/rad]
    double balance_c_tilt = 400;       ///< ankle balance damping [N m s/rad]; PdHoldController's 150
                                       ///< let DART's model fall (300..600 stood in all three engines)
};

/// Everything the engines share: the description, the start pose, the gains and the targets.
struct BenchSetup {
    model::HumanDescription human;
    MotionSpec motion;
    controllers::PdGains gains;
    model::ExoConfig exo;              ///< geometry and masses of the exo (variant decided per run)
    // Start pose from ExoGuard's default standing state (ankle lean, feet flat).
    SimTK::Transform X_GP0;            ///< pelvis pose with the spheres just touching the ground
    Array23 q0{};                      ///< the 23 coordinates [rad]
    double contact_penetration = 0.0023;  ///< Simbody's static penetration, subtracted for Simbody [m]
    int idx_knee[2], idx_hip_flex[2], idx_ankle_df[2], idx_ankle_inv[2];
};

BenchSetup makeBenchSetup(const MotionSpec& motion);

/// PD targets (positions and rates) at time t.
void calcTargets(const BenchSetup& setup, double t, Array23& q_target, Array23& u_target);

/// Ankle balance feed-forward from the pelvis up axis and angular velocity in G, as
/// controllers::addAnkleBalance, added onto tau_ff (23 values).
void addBalance(const BenchSetup& setup, const SimTK::Vec3& up_G, const SimTK::Vec3& w_GP_G, double pitch0,
                double roll0, Array23& tau_ff);
/// Pitch and roll of the pelvis from its up axis (G): as controllers::calcPelvisTilt.
void calcTilt(const SimTK::Vec3& up_G, double& pitch, double& roll);

/// One engine with one model, reset and stepped at the control interval.
class Engine {
public:
    virtual ~Engine() = default;
    virtual std::string name() const = 0;
    /// Back to the start pose, time 0 (not timed).
    virtual void reset() = 0;
    /// Controller (PD targets, balance) and one control interval of simulation; false once the
    /// state is not finite or the engine failed.
    virtual bool step() = 0;
    virtual double pelvisHeight() const = 0;  ///< pelvis origin height above the ground [m]
    virtual double time() const = 0;
    /// Largest error of the exo attachment constraints now [m]; 0 without an exo.
    virtual double exoConstraintError() const = 0;
    /// Engine-specific description of the model and integration (for the README/json).
    virtual std::string describe() const = 0;
};

struct SimbodyOptions {
    model::ExoVariant variant = model::ExoVariant::None;
    model::PelvisAnchor anchor = model::ExoConfig{}.anchor;  ///< the model's default unless --anchor
    model::IntegratorConfig integrator;  ///< ExoGuard's defaults unless changed
};

std::unique_ptr<Engine> makeSimbodyEngine(const BenchSetup& setup, const SimbodyOptions& options);
std::unique_ptr<Engine> makeDartEngine(const BenchSetup& setup, bool withExo);
std::unique_ptr<Engine> makeMujocoEngine(const BenchSetup& setup, bool withExo);

/// The MJCF text the MuJoCo engine loads (for inspection: --write-mjcf).
std::string makeMjcf(const BenchSetup& setup, bool withExo);

}  // namespace exoguard::bench
