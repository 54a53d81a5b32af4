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

/// A looping clip smoothed by a truncated Fourier series per signal (pelvis x after removing the
/// mean walking speed; pelvis orientation as body-fixed Z-X-Y angles; the 23 coordinates): the
/// periodic analogue of the low-pass filtering of marker data before inverse dynamics that
/// Winter (2009, ch. 3: 6 Hz for walking) recommends. Derivatives by central differences of the
/// smooth series, so accelerations carry no frame-rate noise.
class SmoothClip {
public:
    /// @param harmonics  kept harmonics of the cycle frequency (8 on a 1.27 s cycle: 6.3 Hz)
    SmoothClip(const ReferenceMotion& clip, int harmonics = 8);
    ReferencePose pose(double t) const;  ///< with velocities
    /// udot of the model's mobilities at t (pelvis: angular then linear acceleration in G).
    void calcUDot(const HumanExoSystem& system, double t, SimTK::State& scratch, SimTK::Vector& udot) const;
    double getPeriod() const { return m_period; }

private:
    struct Series {
        double mean = 0;
        std::vector<double> a, b;  // cos, sin coefficients of harmonics 1..N
        double eval(double w, double t) const;
    };
    std::vector<Series> m_q;         // 23 coordinates
    std::array<Series, 3> m_angles;  // pelvis body-fixed Z, X, Y angles
    std::array<Series, 3> m_pos;     // pelvis x (detrended), y, z
    double m_period = 0, m_speedX = 0;
};

/// Net joint moments of a kinematic motion with no measured ground forces (the reference clip):
///  1. residual wrench at the pelvis with no contact, from q, u and udot of the smoothed clip;
///  2. its force is given to the feet in contact (a foot is in contact when its lowest contact
///     sphere is within `contact_tolerance` of that foot's lowest point over the cycle; in double
///     support split linearly in time from heel strike to the other foot's toe-off), applied at
///     each foot's centre of pressure (the mean of its spheres near the ground);
///  3. inverse dynamics again with those foot forces: the joint moments, and the moment left at
///     the pelvis (reported; it is what the GRF estimate could not explain).
/// `system` must have no exo; its contact, limits and damping are ignored (net moments).
/// Inverse dynamics of one simulated state: the generalized forces the 23 joints must supply for
/// the accelerations `udot`, beyond every force the model itself applies at `state` (gravity,
/// contact, damping, limits, exo torques, pushes) except the joint servos. For a motion produced
/// by the model this gives back the servo torques that drove it. The exo's constraints are not
/// included: use a model without an exo. @returns 23 values [N m].
std::array<double, HumanExoSystem::kNumActuated> calcJointMomentsOfSimulatedState(const HumanExoSystem& system,
                                                                                  const SimTK::State& state,
                                                                                  const SimTK::Vector& udot);

/// Samples at times `times` (within one or more cycles).
std::vector<InverseDynamicsSample> calcClipInverseDynamics(const HumanExoSystem& system, const SmoothClip& clip,
                                                           const std::vector<double>& times,
                                                           double contact_tolerance = 0.02);

}  // namespace exoguard::model
