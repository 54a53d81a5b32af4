// PD servo gains for the 23 actuated coordinates.
#pragma once

#include <array>
#include <string>

#include "model/human_exo_system.h"

namespace exoguard {
class StrictTable;
}

namespace exoguard::controllers {

constexpr int kNumActuated = model::HumanExoSystem::kNumActuated;

/// Gains per coordinate, in the order of docs/notation.md.
struct PdGains {
    std::array<double, kNumActuated> kp{};       ///< [N m/rad]
    std::array<double, kNumActuated> kd{};       ///< [N m s/rad]
    std::array<double, kNumActuated> tau_max{};  ///< [N m]
};

/// ExoGuard's default gains. DeepMimic's humanoid gains (hip/knee 500, ankle 400, chest 1000,
/// shoulder 400, elbow 300; kd = kp/10) scaled by the mass ratio 76.7/45 kg ~ 1.7, then kd capped
/// where the explicit 0.5 ms sub-step would go unstable: stability of semi-explicit Euler needs
/// h (kd + damping) / I < 2, and the foot about its inversion axis has I ~ 0.0026 kg m^2 (kd <= 2),
/// about dorsiflexion I ~ 0.012 kg m^2, the arm about its long axis I ~ 0.006 kg m^2.
/// Torque limits follow DeepMimic's TorqueLim scaled by 1.7.
PdGains defaultPdGains();

/// Reads [pd] overrides: keys `kp`, `kd`, `tau_max`, each a table of coordinate name -> value.
void readPdGains(StrictTable& table, const model::HumanExoSystem& system, PdGains& gains);

}  // namespace exoguard::controllers
