// Standing: joint PD towards a fixed pose plus an ankle balance term on the pelvis tilt.
#pragma once

#include <array>

#include "controllers/human_controller.h"
#include "controllers/pd_gains.h"

namespace exoguard::controllers {

/// Joint PD alone does not keep the model upright on compliant feet (the whole-body sway mode is
/// nearly undamped; DEPENDENCY_NOTES): this adds ankle torques proportional to the pelvis pitch
/// and roll and their rates, an "ankle strategy" [Winter 1995, Gait Posture 3:193].
struct BalanceGains {
    double k_tilt = 4000;  ///< [N m/rad]; 800 (DEPENDENCY_NOTES) let this model tip over in 2 s
    double c_tilt = 150;   ///< [N m s/rad]; 10 s standing drifts 1.8 mm with these
};

/// The balance gains for a person: the defaults for `paper`; for young and older c_tilt = 400,
/// because their reflex delay and activation (about 45 ms before a command is torque) cost the
/// balance loop its damping: with 150 the young person sways with a growing amplitude and falls
/// after 9 s; with 400 both physiological profiles stand 20 s (exoguard simulate --controller stand
/// --duration 20 --human-profile young|older).
BalanceGains defaultBalanceGains(model::HumanProfile profile);

class PdHoldController : public HumanController {
public:
    PdHoldController(PdGains gains, std::array<double, kNumActuated> pose, BalanceGains balance = {});
    /// Takes the pelvis tilt of `state` as the balance reference.
    void reset(const model::HumanExoSystem& system, const SimTK::State& state) override;
    void compute(const model::HumanExoSystem& system, const SimTK::State& state,
                 std::vector<model::JointCommand>& commands) override;

private:
    PdGains m_gains;
    std::array<double, kNumActuated> m_pose;
    BalanceGains m_balance;
    double m_pitch0 = 0, m_roll0 = 0;
};

/// Pelvis pitch (about +z of G, backward lean +) and roll (about +x, lean to the right +) and
/// their rates, from the pelvis orientation [rad, rad/s].
struct PelvisTilt {
    double pitch, roll, pitch_rate, roll_rate;
};
PelvisTilt calcPelvisTilt(const model::HumanExoSystem& system, const SimTK::State& state);

/// Ankle torques that push the body back upright, added to the ankle servos' feedforward.
/// `pitch0`, `roll0`: the tilt to hold [rad].
void addAnkleBalance(const model::HumanExoSystem& system, const SimTK::State& state, const BalanceGains& gains,
                     double pitch0, double roll0, std::vector<model::JointCommand>& commands);

}  // namespace exoguard::controllers
