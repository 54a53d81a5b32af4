// Configuration of the simulated system around the human: exoskeleton, contact, joint limits,
// integration and fall detection. Plain structs with defaults; each field: unit, default, bounds.
#pragma once

#include <array>
#include <map>
#include <string>

#include "model/human_profile.h"

namespace exoguard {
class StrictTable;
}

namespace exoguard::model {

/// Which exoskeleton the person wears.
enum class ExoVariant {
    None,             ///< the human alone
    Sagittal,         ///< hip flexion/extension actuators (2)
    SagittalFrontal,  ///< plus hip abduction/adduction actuators (4)
};
const char* toString(ExoVariant v);
/// "none" | "sagittal" | "sagittal+frontal"; otherwise InputError naming `what`.
ExoVariant parseExoVariant(const std::string& text, const std::string& what);
int exoActuatorCount(ExoVariant v);

/// How the exo's pelvis frame is held to the pelvis. Both are a rigid attachment; they differ in how
/// Simbody enforces it.
enum class PelvisAnchor {
    WeldConstraint,  ///< a free body held by a Simbody Weld constraint (6 equations)
    RigidMount,      ///< a Weld mobilizer child of the pelvis (no equations: exact, and about 2x faster)
};

const char* toString(PelvisAnchor a);
/// "weld_constraint" | "rigid_mount"; otherwise InputError naming `what`.
PelvisAnchor parsePelvisAnchor(const std::string& text, const std::string& what);

struct ExoConfig {
    ExoVariant variant = ExoVariant::None;
    // The rigid mount since session 16: the same walk (60 s unpushed: speed, cadence and step
    // lengths within 1 %) at 2.1-2.2x the speed of the weld constraint (bench/README.md, "The
    // default anchor and constraint tolerance"). Policies shipped before it were trained and scored
    // on the weld constraint.
    PelvisAnchor anchor = PelvisAnchor::RigidMount;
    double frame_mass = 3.0;          ///< pelvis frame + actuators [kg], (0, 20]
    std::array<double, 3> p_PFrameCom{-0.12, 0.0, 0.0};  ///< frame COM from pelvis origin, in P [m]
    std::array<double, 3> frame_box{0.10, 0.15, 0.40};   ///< frame inertia box [m]
    double link_mass = 0.6;           ///< each thigh link + cuff [kg], (0, 5]
    double cuff_distance = 0.20;      ///< cuff point below the hip centre on the thigh [m], [0.05, 0.4]
    double link_lateral_offset = 0.07;///< link COM lateral to the thigh axis [m]
    double torque_limit = 30.0;       ///< hard actuator limit [N m], (0, 200]
};

/// SmoothSphereHalfSpaceForce parameters (DEPENDENCY_NOTES: stable on this machine).
struct ContactConfig {
    bool enabled = true;              ///< false: no ground contact (inverse dynamics of a clip)
    double stiffness = 1e7;           ///< E [Pa], [1e5, 1e9]
    double dissipation = 0.5;         ///< c [s/m], [0, 10]
    double static_friction = 0.8;     ///< mu_s [-], [0, 2]
    double dynamic_friction = 0.8;    ///< mu_d [-], [0, 2]
    double viscous_friction = 0.0;    ///< mu_v [s/m], [0, 10]
    double transition_velocity = 0.1; ///< v_t [m/s], [1e-4, 1]
    double sphere_radius = 0.03;      ///< [m], [0.005, 0.1]
};

/// Compliant joint limits, Simbody's MobilityLinearStop law f = -k x (1 + d qdot) past a bound
/// (applied by HumanExoSystem's joint force element since session 17).
struct JointLimitConfig {
    bool enabled = true;
    bool joint_damping = true;        ///< the description's joint damping (false: for energy tests)
    double stiffness = 300.0;         ///< k [N m/rad], [0, 1e5]
    double dissipation = 1.0;         ///< d [s/rad], [0, 100]
};

/// SemiExplicitEuler: Simbody's fixed-step scheme (ExoGuard's lean stepper), the default.
/// ImplicitDampingEuler: the same with the contact friction and dissipation and the joint damping
/// taken linearly implicit in the velocity update (model/velocity_damping.h): a different
/// simulation, for longer sub-steps (bench/README.md, "Implicit damping").
enum class IntegratorKind { SemiExplicitEuler, ImplicitDampingEuler, RungeKuttaMerson, CPodes };
const char* toString(IntegratorKind k);
/// The kind named by toString's text; InputError naming `what` otherwise.
IntegratorKind parseIntegratorKind(const std::string& text, const std::string& what);

struct IntegratorConfig {
    IntegratorKind kind = IntegratorKind::SemiExplicitEuler;
    double control_interval = 0.002;  ///< controllers run every [s] (the paper's 2 ms), [1e-4, 0.05]
    double substep = 0.0005;          ///< fixed integration step [s] for fixed-step kinds; divides
                                      ///< control_interval
    double accuracy = 1e-3;           ///< error-controlled kinds [-]
    // [m or rad]. 1e-6 since session 16 (was 1e-8): a micrometre at the cuffs, which are straps on
    // soft tissue, for 13 % more walking-environment steps per second; standing is no faster
    // (bench/README.md, "The default anchor and constraint tolerance").
    double constraint_tolerance = 1e-6;
};

struct FallConfig {
    double min_pelvis_height = 0.6;   ///< below this the person has fallen [m]; standing 0.91
    bool non_foot_contact = true;     ///< a body other than the feet touching the ground is a fall
};

struct ModelConfig {
    std::string human_file;           ///< empty: the shipped kima port
    HumanProfileConfig human;         ///< [model.human]: the person's profile (model/human_profile.h)
    ExoConfig exo;
    ContactConfig contact;
    JointLimitConfig limits;
    IntegratorConfig integrator;
    FallConfig fall;
};

/// Reads the [model] section of a config (keys: human_file, [human], [exo], [contact], [limits],
/// [integrator], [fall]) over `config`; unknown keys and out-of-range values are InputErrors
/// naming the file, line and key. human_file is taken as written.
void readModelConfig(StrictTable& table, ModelConfig& config);

/// Reads the [model] table of the TOML file `path` over `config` (readModelConfig), as
/// `--model-config` and `exoguard tune`'s model_tuned.toml use it. A relative human_file is
/// resolved against the file's directory, as OpenSim resolves a model's geometry paths, so the
/// file can move with what it names. The file may hold nothing but [model].
/// @throws InputError for a missing file, a syntax error, no [model] table or any bad key.
void readModelConfigFile(const std::string& path, ModelConfig& config);

/// Sets a numeric parameter by its path ("contact.stiffness", "exo.torque_limit", ...).
/// @throws InputError for an unknown path or a value out of range.
void setModelParameter(ModelConfig& config, const std::string& path, double value);
/// Every numeric parameter setModelParameter takes, by path, with its value in `config`.
std::map<std::string, double> getModelParameters(const ModelConfig& config);
/// Checks every field against its bounds (InputError naming the field).
void validate(const ModelConfig& config);

}  // namespace exoguard::model
