#pragma once
/// @file moore2015.h
/// Loader of the Moore, Hnat & van den Bogert (2015) treadmill trial into a GaitTrial, for fitting
/// foot-placement references. Source format: reference_data/sources/README.md, "moore2015".

#include <filesystem>

#include "validation/gait_trial.h"

namespace exoguard::validation {

/// The raw data folder: EXOGUARD_SOURCE_DIR/reference_data/sources/moore2015.
std::filesystem::path getDefaultMoore2015Dir();

/// Reads `Moore2013_UnpertPre_data.csv` (100 Hz) and `Moore2013_SubjectInfo.csv` (mass) from @p dir.
/// Mapping (the source's x forward, y up, z right are G's axes):
///   LeftFoot_* / RightFoot_* (a foot marker ~0.11 m above the floor) -> feet[].p_GHeel (the foot-placement
///   point; there is no separate heel or toe marker), LeftGRF_* / RightGRF_* -> feet[].F_GFoot,
///   COM_* -> p_GCom, v_GCom = central differences of p_GCom (one-sided at the ends).
/// Sagittal joint angles (rad) and moments (N·m), both legs:
///   <Side>HipFlexionAngle, <Side>KneeFlexionAngle -> hip_flexion, knee_flexion (flexion +, as the model);
///   <Side>AnklePlantarFlexionAngle θ -> ankle_dorsiflexion = −(θ + π/2) (the source's angle is
///   plantarflexion + with a −90° offset: it is largest just after toe-off and smallest in late stance);
///   <Side>HipFlexionMoment, <Side>KneeFlexionMoment -> tau_hip_flexion, tau_knee_flexion (flexor +, as the
///   model); <Side>AnklePlantarFlexionMoment -> tau_ankle_dorsiflexion = −moment.
/// The ankle mapping is inferred from the curve shapes against Winter's (peak plantarflexion after
/// toe-off, peak dorsiflexion in late stance, plantarflexor moment in stance), not from a document.
/// @throws InputError naming the file and column.
GaitTrial readMoore2015Trial(const std::filesystem::path& dir);

/// Central-difference derivative of a (3 x n) uniformly sampled signal (one-sided at the ends).
Eigen::Matrix3Xd calcDerivative(const Eigen::Matrix3Xd& p, double dt);

}  // namespace exoguard::validation
