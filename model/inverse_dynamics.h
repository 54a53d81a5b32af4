// Inverse dynamics of a human motion (Simbody), for comparing joint moments with Winter's.
#pragma once

#include <array>
#include <vector>

#include <Simbody.h>

#include "model/human_exo_system.h"
#include "model/reference_motion.h"

namespace exoguard::model {

struct InverseDynamicsSample {
    std::array<double, HumanExoSystem::kNumActuated> tau{};  ///< net joint moments [N m], + in + coordinate
    SimTK::Vec3 F_GPelvisResidual{0};  ///< force the pelvis would still need, in G [N]
    SimTK::Vec3 M_GPelvisResidual{0};  ///< moment about the pelvis origin, in G [N m]
    std::array<SimTK::Vec3, 2> F_GFoot{SimTK::Vec3(0), SimTK::Vec3(0)};  ///< estimated GRF on each foot
    std::array<SimTK::Vec3, 2> p_GCop{SimTK::Vec3(0), SimTK::Vec3(0)};   ///< where it acts
    std::array<bool, 2> contact{false, false};
};

/// Net joint moments of a kinematic motion with no measured ground forces (the reference clip):
///  1. residual wrench at the pelvis with no contact, from q, u and udot (udot by central
///     differences of the poses at interval dt, looping);
///  2. its force is given to the feet in contact (a foot is in contact when a contact sphere is
///     within `contact_tolerance` of the ground; in double support split linearly in time from
///     heel strike to the other foot's toe-off), applied at each foot's centre of pressure (the
///     mean of its touching spheres);
///  3. inverse dynamics again with those foot forces: the joint moments, and the moment left at
///     the pelvis (reported; it is what the GRF estimate could not explain).
/// `system` must have no exo; its contact, limits and damping are ignored (net moments).
std::vector<InverseDynamicsSample> calcClipInverseDynamics(const HumanExoSystem& system,
                                                           const std::vector<ReferencePose>& poses, double dt,
                                                           double contact_tolerance = 0.01);

}  // namespace exoguard::model
