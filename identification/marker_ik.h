#pragma once
/// @file marker_ik.h
/// Sagittal-plane inverse kinematics from 2-D markers (issue 10, `exoguard scale`): frame by
/// frame, the pose of the human model that brings its markers closest to the measured ones,
///   min_x  Σ_m w_m |p_G,m(x) − p̂_m|²  (x, y components of G only),  lower <= x <= upper,
/// solved by Ipopt (validation/bounded_optimizer.h; gradient by central finite differences of the
/// Simbody forward kinematics). The unknowns are the pelvis's forward and vertical position and its
/// pitch (rotation about G's z), and the chosen coordinates (hip, knee, ankle flexion of one leg by
/// default); their bounds are the model's joint limits. Every other coordinate is held at zero.
/// Each frame starts from the previous frame's solution (the first from @p first_guess).

#include <Eigen/Core>

#include <string>
#include <vector>

#include <Simbody.h>

#include "model/human_exo_system.h"

namespace exoguard::validation {

/// A marker fixed on a body of the model.
struct ModelMarker {
  std::string name;
  std::string body;          ///< a human body name
  SimTK::Vec3 p_BM{0};       ///< marker from the body origin, in the body frame (m)
  double weight = 1.0;       ///< >= 0
};

/// A pose of the sagittal IK: pelvis planar pose plus the chosen coordinates.
struct SagittalPose {
  double x = 0;              ///< pelvis origin, forward (m, G)
  double y = 0;              ///< pelvis origin, up (m, G)
  double pitch = 0;          ///< pelvis rotation about G's z (rad; + tilts the pelvis backward-up at the front)
  std::vector<double> q;     ///< the options' coordinates, in their order (rad)
};

struct SagittalIkOptions {
  std::vector<std::string> coordinates{"hip_flexion_r", "knee_flexion_r", "ankle_dorsiflexion_r"};
  double pitch_bound = 1.5;       ///< |pitch| <= this (rad), (0, π)
  double tolerance = 1e-10;       ///< Ipopt tol
  int max_iterations = 200;       ///< per frame
};

/// One solved frame.
struct IkFrame {
  SagittalPose pose;
  double rms_error = 0;           ///< sqrt(Σ w |e|² / Σ w) over the markers present (m)
  double max_error = 0;           ///< largest marker distance (m)
  bool converged = false;
  int iterations = 0;
};

/// Marker positions (x, y in G) of the model at @p pose.
/// @throws InputError for an unknown body or coordinate.
std::vector<Eigen::Vector2d> calcSagittalMarkerPositions(const model::HumanExoSystem& system,
                                                         const std::vector<ModelMarker>& markers,
                                                         const SagittalPose& pose,
                                                         const SagittalIkOptions& options = {});

/// Solves every frame. @p frames[k][m]: measured position of marker m (x, y in G, m); a NaN
/// component marks the marker missing in that frame. @throws InputError for unknown bodies or
/// coordinates, a frame with the wrong number of markers, or fewer markers present than unknowns / 2.
std::vector<IkFrame> solveSagittalIk(const model::HumanExoSystem& system, const std::vector<ModelMarker>& markers,
                                     const std::vector<std::vector<Eigen::Vector2d>>& frames,
                                     const SagittalPose& first_guess, const SagittalIkOptions& options = {});

}  // namespace exoguard::validation
