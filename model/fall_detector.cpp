#include "model/fall_detector.h"

#include <fmt/format.h>

namespace exoguard::model {

FallStatus checkFall(const HumanExoSystem& system, const SimTK::State& s) {
    const FallConfig& c = system.getConfig().fall;
    const double h = system.getPelvis().getBodyOriginLocation(s)[1];
    if (h < c.min_pelvis_height)
        return {true, fmt::format("pelvis at {:.3f} m, below {:.2f} m", h, c.min_pelvis_height)};
    if (c.non_foot_contact && system.calcLowestNonFootHeight(s) <= 0.0)
        return {true, "a body other than the feet touched the ground"};
    return {};
}

}  // namespace exoguard::model
