#include <cmath>
#include <stdexcept>

#include "bench/engines.h"

namespace exoguard::bench {

BenchSetup makeBenchSetup(const MotionSpec& motion) {
    BenchSetup s;
    s.human = model::loadHumanDescription(model::defaultHumanDescriptionPath());
    s.motion = motion;
    s.gains = controllers::defaultPdGains();
    // The start pose is ExoGuard's default standing state (ankles leaned until the COM is above
    // the middle of the spheres); the peers start with the spheres just touching the ground.
    model::ModelConfig cfg;
    model::HumanExoSystem sys(s.human, cfg);
    const SimTK::State st = sys.makeDefaultState();
    s.X_GP0 = sys.getPelvis().getBodyTransform(st);
    s.X_GP0.updP()[1] += s.contact_penetration;
    sys.getCoordinateValues(st, s.q0.data());
    const char* sides[2] = {"_l", "_r"};
    for (int k = 0; k < 2; ++k) {
        s.idx_knee[k] = sys.findCoordinate(std::string("knee_flexion") + sides[k]);
        s.idx_hip_flex[k] = sys.findCoordinate(std::string("hip_flexion") + sides[k]);
        s.idx_ankle_df[k] = sys.findCoordinate(std::string("ankle_dorsiflexion") + sides[k]);
        s.idx_ankle_inv[k] = sys.findCoordinate(std::string("ankle_inversion") + sides[k]);
        if (s.idx_knee[k] < 0 || s.idx_hip_flex[k] < 0 || s.idx_ankle_df[k] < 0 || s.idx_ankle_inv[k] < 0)
            throw std::runtime_error("peer bench: the model lacks a knee, hip or ankle coordinate of docs/notation.md");
    }
    return s;
}

void calcTargets(const BenchSetup& setup, double t, Array23& q, Array23& u) {
    const double w = 2 * M_PI * setup.motion.squat_frequency;
    const double a = setup.motion.knee_amplitude;
    const double depth = 0.5 * (1 - std::cos(w * t)), rate = 0.5 * w * std::sin(w * t);  // 0..1
    q = setup.q0;
    u.fill(0.0);
    for (int k = 0; k < 2; ++k) {
        q[setup.idx_knee[k]] += a * depth;
        u[setup.idx_knee[k]] = a * rate;
        q[setup.idx_hip_flex[k]] += 0.5 * a * depth;
        u[setup.idx_hip_flex[k]] = 0.5 * a * rate;
        q[setup.idx_ankle_df[k]] += 0.5 * a * depth;
        u[setup.idx_ankle_df[k]] = 0.5 * a * rate;
    }
}

void calcTilt(const SimTK::Vec3& up, double& pitch, double& roll) {
    pitch = std::atan2(-up[0], up[1]);
    roll = std::atan2(up[2], up[1]);
}

void addBalance(const BenchSetup& s, const SimTK::Vec3& up, const SimTK::Vec3& w, double pitch0, double roll0,
                Array23& ff) {
    double pitch, roll;
    calcTilt(up, pitch, roll);
    const double k = s.motion.balance_k_tilt, c = s.motion.balance_c_tilt;
    const double pitchTorque = k * (pitch - pitch0) + c * w[2];
    const double rollTorque = k * (roll - roll0) + c * w[0];
    ff[s.idx_ankle_df[0]] += 0.5 * pitchTorque;
    ff[s.idx_ankle_df[1]] += 0.5 * pitchTorque;
    ff[s.idx_ankle_inv[1]] += 0.5 * rollTorque;   // right foot inverts about +x
    ff[s.idx_ankle_inv[0]] -= 0.5 * rollTorque;   // left foot's inversion axis is -x
}

}  // namespace exoguard::bench
