// External pushes on the pelvis, parallel to the ground.
#pragma once

#include <string>
#include <vector>

#include <Simbody.h>

namespace exoguard::model {

/// A horizontal force on the pelvis COM. Direction 0 deg = forward (+x of G), +90 deg = to the
/// person's left (-z of G): F_G = magnitude (cos d, 0, -sin d).
struct Push {
    double magnitude = 0;   ///< [N], >= 0
    double direction = 0;   ///< [rad]
    double start = 0;       ///< [s]
    double duration = 0;    ///< [s], > 0
    SimTK::Vec3 forceInGround() const;
    double impulse() const { return magnitude * duration; }
};

/// The force that, held constant over [t0, t1], gives the same impulse as the pushes active in
/// that interval (exact impulse whatever the push timing against the control grid).
SimTK::Vec3 calcAveragePushForce(const std::vector<Push>& pushes, double t0, double t1);

/// Parses "magnitude=N,direction=DEG,start=S,duration=S" (any order; all four required).
/// @throws InputError naming the item, the value and the expected range.
Push parsePush(const std::string& spec);

}  // namespace exoguard::model
