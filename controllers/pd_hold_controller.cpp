#include "controllers/pd_hold_controller.h"

namespace exoguard::controllers {

PdHoldController::PdHoldController(PdGains gains, std::array<double, kNumActuated> pose, BalanceGains balance)
    : m_gains(gains), m_pose(pose), m_balance(balance) {}

void PdHoldController::reset(const model::HumanExoSystem& system, const SimTK::State& state) {
    const PelvisTilt tilt = calcPelvisTilt(system, state);
    m_pitch0 = tilt.pitch;
    m_roll0 = tilt.roll;
}

void PdHoldController::compute(const model::HumanExoSystem& system, const SimTK::State& state,
                               std::vector<model::JointCommand>& commands) {
    commands.resize(kNumActuated);
    for (int i = 0; i < kNumActuated; ++i)
        commands[i] = {m_pose[i], 0.0, m_gains.kp[i], m_gains.kd[i], 0.0, m_gains.tau_max[i]};
    addAnkleBalance(system, state, m_balance, m_pitch0, m_roll0, commands);
}

BalanceGains defaultBalanceGains(model::HumanProfile profile) {
    BalanceGains g;
    if (profile != model::HumanProfile::Paper) g.c_tilt = 400;
    return g;
}

PelvisTilt calcPelvisTilt(const model::HumanExoSystem& system, const SimTK::State& state) {
    const SimTK::Rotation& R_GP = system.getPelvis().getBodyRotation(state);
    const SimTK::Vec3 up = R_GP.y();  // the pelvis's up axis in G
    const SimTK::Vec3 w = system.getPelvis().getBodyAngularVelocity(state);
    // Small-angle tilt of the up axis: leaning back moves it to -x (rotation about +z).
    return {std::atan2(-up[0], up[1]), std::atan2(up[2], up[1]), w[2], w[0]};
}

void addAnkleBalance(const model::HumanExoSystem& system, const SimTK::State& state, const BalanceGains& g,
                     double pitch0, double roll0, std::vector<model::JointCommand>& commands) {
    const PelvisTilt tilt = calcPelvisTilt(system, state);
    // A forward lean (pitch < 0) needs plantarflexion (dorsiflexion torque < 0) on both ankles.
    const double pitchTorque = g.k_tilt * (tilt.pitch - pitch0) + g.c_tilt * tilt.pitch_rate;
    // A lean to the right (roll > 0) needs the right foot to invert (about +x) and the left to
    // evert (its inversion axis is -x), so that both shanks are pushed to the left.
    const double rollTorque = g.k_tilt * (tilt.roll - roll0) + g.c_tilt * tilt.roll_rate;
    static const int df_l = 4, inv_l = 5, df_r = 10, inv_r = 11;
    commands[df_l].tau_ff += 0.5 * pitchTorque;
    commands[df_r].tau_ff += 0.5 * pitchTorque;
    commands[inv_r].tau_ff += 0.5 * rollTorque;
    commands[inv_l].tau_ff -= 0.5 * rollTorque;
}

}  // namespace exoguard::controllers
