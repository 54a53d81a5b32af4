#pragma once
/// @file subject_scaling.h
/// Scaling the human description to a subject (issue 10, `exoguard scale`), and writing a
/// description back to TOML so that `--model FILE` loads it like the shipped one.
///
/// Scaling: each body gets a length factor; its COM offset, inertia box, contact spheres and the
/// locations of its children's joints (in its frame) are multiplied by that factor. Masses are all
/// multiplied by body_mass / the description's total mass, so segment mass fractions are kept.
/// Joint axes, limits, damping and stiffness are unchanged.

#include <Eigen/Core>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "model/model_description.h"
#include "validation/gait_events.h"
#include "identification/marker_ik.h"

namespace exoguard::validation {

struct ScalingFactors {
  /// Length factor per body name; bodies not listed get `other`.
  std::map<std::string, double> segment;
  double other = 1.0;     ///< > 0
  double body_mass = 0;   ///< kg; 0 keeps the description's masses, else > 0
};

/// @throws InputError for a factor <= 0, a body name not in @p base, or a negative mass.
model::HumanDescription scaleHumanDescription(const model::HumanDescription& base, const ScalingFactors& factors,
                                              const std::string& name);

/// Standing height of the description at its zero pose: from the lowest point of the contact spheres
/// (radius @p sphere_radius) to the highest point of any body's inertia box (m).
double calcDescriptionHeight(const model::HumanDescription& human, double sphere_radius = 0.03);

/// Writes @p human in the format loadHumanDescription reads (round trip exact to 1e-12 relative),
/// with @p header lines as TOML comments. @throws InputError if the file cannot be written.
void writeHumanDescription(const model::HumanDescription& human, const std::filesystem::path& path,
                           const std::string& header);

// ---- 2-D marker trials (Winter 2009, Table A.1) ------------------------------------------------

/// Marker trajectories of a 2-D trial, x forward and y up in G (m), at a fixed rate.
struct MarkerTrial {
  std::string file;                        ///< where it was read from
  std::vector<std::string> names;          ///< marker names
  Eigen::VectorXd time;                    ///< s (n), uniform
  std::vector<Eigen::Matrix2Xd> positions; ///< per marker (2 x n); NaN = missing
  int getNumFrames() const { return static_cast<int>(time.size()); }
  int findMarker(const std::string& name) const;  ///< index or -1
};

/// Reads a CSV with columns `frame`, `time_s` and `<marker>_x_m`, `<marker>_y_m` pairs (the format of
/// reference_data/winter2009_tableA1/tableA1_markers.csv). @throws InputError naming the file, the
/// line or column: a column of neither form, an unpaired coordinate, non-uniform time, < 4 frames.
MarkerTrial readMarkerCsv(const std::filesystem::path& path);

/// Zero-lag low-pass filter of every marker coordinate: a 2nd-order Butterworth run forwards and
/// backwards (4th-order response, Winter 2009 §3.4), the ends padded by odd reflection.
/// @p cutoff_hz in (0, Nyquist); 0 leaves the trial unfiltered. @throws InputError otherwise.
void lowPassFilterMarkers(MarkerTrial& trial, double cutoff_hz);

/// The sagittal 8-marker set of Winter's Table A.1 on one side of the model (markers `rib_cage`,
/// `hip`, `knee`, `ankle`, `heel`, `toe` required; `fibula`, `mt5` used when present):
///  - hip, knee, ankle markers are taken as the joint centres: the thigh length is the median
///    hip-knee distance, the shank length the median knee-ankle distance (both legs scaled alike);
///  - the foot's length factor is the median heel-toe distance over the model foot's length (its
///    inertia box), and the foot frame's forward axis is the heel-toe line (dorsiflexion 0 = that
///    line perpendicular to the shank);
///  - the rib-cage marker sits on the pelvis straight above the hip centre, at the median rib-hip
///    distance, so the pelvis pitch is Winter's trunk line and hip flexion is thigh-to-trunk as his;
///  - fibula and mt5 are placed at their median positions in the shank and foot frames;
///  - the other segments get one factor that gives the scaled model the subject's @p height;
///  - masses scale with @p body_mass.
struct SagittalSubject {
  ScalingFactors factors;
  model::HumanDescription human;           ///< the scaled description
  std::vector<ModelMarker> markers;        ///< on the scaled model, in the trial's marker order
  double thigh_length = 0, shank_length = 0, foot_length = 0, trunk_marker_height = 0;  ///< m, measured
  double model_height = 0;                 ///< m, of the scaled description
};

/// @param side  "r" or "l": the leg the markers are on.
/// @throws InputError for a missing marker, a mass or height <= 0, an impossible height.
SagittalSubject fitSagittalMarkerSet(const model::HumanDescription& base, const MarkerTrial& trial, double body_mass,
                                     double height, const std::string& side, const std::string& name);

/// Heel strikes and toe-offs from the heel and toe markers' forward speed (central differences):
/// heel strike when the heel marker's speed falls below `fraction` of the mean walking speed (the
/// slope of the rib-cage — else the hip — marker's x over the trial), toe-off when the toe marker's
/// speed rises above it after a heel strike; times interpolated linearly between frames.
FootEvents detectMarkerGaitEvents(const MarkerTrial& trial, const std::string& heel, const std::string& toe,
                                  double fraction = 0.3);

}  // namespace exoguard::validation
