// Who the simulated person is: the paper's ideal joint servos, or a physiological person (young or
// older) whose joint torques are bounded by human strength, follow the command through activation
// dynamics and feed back proprioception a reflex delay old (model/README.md, "Human profiles").
#pragma once

#include <string>
#include <vector>

namespace exoguard::model {

enum class HumanProfile {
    Paper,  ///< the ideal servo of Kumar et al. 2020 (DeepMimic's PD, instant, clamped at tau_max)
    Young,  ///< strength of men aged 18-25 (Anderson et al. 2007), 15/60 ms activation, 30 ms reflex
    Older,  ///< strength of men over 65, slower torque rise, 40 ms reflex
};
const char* toString(HumanProfile p);
/// "paper" | "young" | "older"; otherwise InputError naming `what`.
HumanProfile parseHumanProfile(const std::string& text, const std::string& what);

/// [model.human]: which person, and the body data the strength scales with.
struct HumanProfileConfig {
    HumanProfile profile = HumanProfile::Young;  ///< every new run's person
    std::string sex = "male";                    ///< Anderson's table: "male" | "female"
    double height = 0;  ///< [m] for the strength scale m g h, [0.5, 2.5]; 0: the model's own stature
};

/// One torque generator: the largest torque a joint's muscles give in one direction, as a function
/// of joint angle and angular velocity (Anderson, Madigan & Nussbaum 2007):
///   T(theta, omega) = peak * A(theta) * V(omega_c),  A = cos(c2 (theta - c3)),
///   V = (2 c4 c5 + w (c5 - 3 c4)) / (2 c4 c5 + w (2 c5 - 4 c4)) for w = omega_c >= 0 (concentric),
///   V = (2 c4 c5 - w (c5 - 3 c4)) / (2 c4 c5 - w (2 c5 - 4 c4)) (1 - c6 w) for w < 0 (eccentric),
/// with omega_c the joint's angular velocity in the generator's direction. A and V are each kept
/// at or above kStrengthFloor (smoothly), so that no reachable state leaves a joint without torque,
/// and V at or below kEccentricCap.
struct TorqueGenerator {
    double peak = 0;            ///< [N m], c1 m g h
    double c2 = 0, c3 = 0;      ///< angle curve [-], [rad]; c2 = 0: angle-independent
    double c4 = 1, c5 = 2, c6 = 0;  ///< velocities of 75 % and 50 % torque [rad/s], eccentric slope [s/rad]
    std::string source;         ///< "Anderson 2007 hip,flexion 18-25 male" or "rule 0.05 m g h ..."
};
/// Smallest share of the peak the angle and velocity factors give (each).
constexpr double kStrengthFloor = 0.05;
/// Largest velocity factor: the eccentric curve, linear in speed without end, stops at 1.5 times
/// isometric (Hill-type muscle models put the eccentric plateau at 1.4-1.8; OpenSim's
/// DeGrooteFregly2016Muscle at 1.8). In vivo voluntary eccentric torque is rarely above isometric.
constexpr double kEccentricCap = 1.5;

double strengthAngleFactor(const TorqueGenerator& g, double theta);
double strengthVelocityFactor(const TorqueGenerator& g, double omega_c);
/// T(theta, omega_c) [N m], > 0.
double strengthBound(const TorqueGenerator& g, double theta, double omega_c);

/// A coordinate's two generators: `positive` bounds torque in the coordinate's positive direction
/// (its concentric velocity is +u), `negative` in the other (concentric velocity -u).
struct JointStrength {
    TorqueGenerator positive, negative;
};

/// A physiological profile, resolved for one body.
struct NeuromuscularProfile {
    HumanProfile profile = HumanProfile::Young;
    std::string sex, age_group;
    double mass = 0, height = 0;          ///< [kg], [m] of the strength scale
    double activation_time = 0.015;       ///< [s] first-order time constant while activation rises
    double deactivation_time = 0.060;     ///< [s] while it falls
    double reflex_delay = 0.030;          ///< [s] age of the proprioception the feedback acts on
    double intrinsic_stiffness_fraction = 0.5;  ///< share of the servo's kp acting at once [-], [0, 1]
    double intrinsic_damping_fraction = 1.0;    ///< share of its kd acting at once [-], [0, 1]
    std::vector<JointStrength> joints;    ///< one per actuated coordinate, in the model's order
};

/// model/data/human_profiles.toml under the data root.
std::string defaultHumanProfilesPath();

/// Resolves `profile` (not Paper) for the coordinates `coordinates` (names, in the model's order)
/// of a body of `mass` [kg] and `height` [m], from the profiles file and Anderson's table it names.
/// @throws InputError for a missing or malformed file, a coordinate without a generator, an
///         unknown sex, or a Paper profile.
NeuromuscularProfile loadNeuromuscularProfile(HumanProfile profile, const std::string& sex, double mass,
                                              double height, const std::vector<std::string>& coordinates,
                                              const std::string& path = defaultHumanProfilesPath());

}  // namespace exoguard::model
