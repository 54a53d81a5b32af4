// When has the person fallen?
#pragma once

#include <string>

#include <Simbody.h>

#include "model/human_exo_system.h"

namespace exoguard::model {

struct FallStatus {
    bool fell = false;
    std::string reason;  ///< "pelvis below 0.60 m" / "forearm_l touched the ground"
};

/// A fall: the pelvis below `min_pelvis_height`, or (if enabled) any body but the feet at or
/// below the ground (its joint or distal end). State at Stage::Position.
FallStatus checkFall(const HumanExoSystem& system, const SimTK::State& state);

}  // namespace exoguard::model
