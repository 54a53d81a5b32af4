#pragma once
/// @file gait_events.h
/// Gait events from foot contact, stride segmentation and time normalisation.
///
/// Contact comes from the first signal a foot has: the vertical ground reaction force
/// (F_GFoot.y, with hysteresis: contact starts above `force_on` and ends below `force_off`, both as
/// fractions of body weight; event times are interpolated linearly between samples), else the
/// contact flag (event at the first sample of the new state), else the lower of heel and toe
/// height (contact while below `height_on`). Contact or flight phases shorter than
/// `min_phase_duration` are merged away (flicker at touch-down), and then flight phases shorter than
/// `min_swing_duration` (a foot that lifts and lands again without stepping).

#include <Eigen/Core>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "validation/gait_trial.h"

namespace exoguard::validation {

/// Options of event detection and stride segmentation.
struct GaitEventOptions {
  double force_on = 0.05;             ///< contact starts when F_y > force_on · m g (1); default 0.05, (0, 1)
  double force_off = 0.03;            ///< contact ends when F_y < force_off · m g (1); default 0.03, <= force_on
  double height_on = 0.02;            ///< m; contact while min(heel, toe) height < height_on (no force, no flag)
  double min_phase_duration = 0.05;   ///< s; contact or flight phases shorter than this are merged; default 0.05
  /// s; a flight shorter than this is not a swing, and the contacts on either side are one stance;
  /// default 0.2, >= min_phase_duration. Walking swings last 0.35-0.45 s, quick recovery steps
  /// about 0.25 s; the walkers' pre-swing stutters and re-plants last 0.03-0.16 s.
  double min_swing_duration = 0.2;
  double min_stride_duration = 0.4;   ///< s; strides outside [min, max] are discarded
  double max_stride_duration = 3.0;   ///< s
};

enum class ContactSource { Force, Flag, FootHeight, None };
const char* getContactSourceName(ContactSource source);

/// Heel strikes and toe-offs of one foot (s), sorted.
struct FootEvents {
  ContactSource source = ContactSource::None;
  std::vector<double> heel_strike;  ///< s
  std::vector<double> toe_off;      ///< s
};

/// @throws InputError if @p options are out of range.
FootEvents detectFootEvents(const GaitTrial& trial, Side side, const GaitEventOptions& options = {});

/// One stride of one leg: heel strike to the next heel strike of the same foot.
struct Stride {
  Side side = Side::Right;
  double t_heel_strike = 0;       ///< s
  double t_toe_off = 0;           ///< s, the one toe-off of this foot inside the stride
  double t_next_heel_strike = 0;  ///< s
  double getDuration() const { return t_next_heel_strike - t_heel_strike; }
  /// Stance phase as percent of the stride.
  double getStancePercent() const { return 100.0 * (t_toe_off - t_heel_strike) / getDuration(); }
};

/// Complete strides of one foot: consecutive heel strikes with exactly one toe-off between them and
/// a duration inside the options' bounds.
std::vector<Stride> segmentStrides(const FootEvents& events, Side side, const GaitEventOptions& options = {});

constexpr int kCyclePoints = 101;  ///< 0, 1, ..., 100 % of the stride

/// Resamples x(t) at t_hs + (k / (n-1)) (t_next_hs - t_hs), k = 0..n-1, by linear interpolation.
/// @pre t uniform and the stride inside [t(0), t(end)].
Eigen::VectorXd normalizeStride(const Eigen::VectorXd& t, const Eigen::VectorXd& x, const Stride& stride,
                                int num_points = kCyclePoints);

/// Mean and sample SD (n - 1; 0 for one stride) of a signal over strides, on the 101-point cycle.
struct CycleCurve {
  Eigen::VectorXd mean;  ///< (101)
  Eigen::VectorXd sd;    ///< (101); empty when there is no SD (e.g. Winter's moments)
  /// (101) 1 where `sd` is not a measured SD but a floor put in by a transcriber (Winter's GRF in
  /// swing, see reference_data/*.meta.json); empty when every SD is measured.
  Eigen::VectorXd sd_is_floor;
  int num_strides = 0;
};

/// Cycle names of the signals analyzeGaitCycles normalises: joint angles (rad, model signs)
/// "hip_flexion", "knee_flexion", "ankle_dorsiflexion"; generalized forces per kg (N·m/kg, model signs)
/// "hip_flexion_moment", "knee_flexion_moment", "ankle_dorsiflexion_moment"; vertical and fore-aft GRF per
/// kg (N/kg) "grf_y", "grf_x".
const std::vector<std::string>& getCycleSignalNames();

/// Strides and cycle curves of one leg. `curves` has only the signals the trial recorded.
struct LegCycles {
  Side side = Side::Right;
  FootEvents events;
  std::vector<Stride> strides;
  std::map<std::string, CycleCurve> curves;
  /// Per stride, per signal: the normalised curve (101), for loops of single strides.
  std::vector<std::map<std::string, Eigen::VectorXd>> per_stride;
};

struct GaitCycleAnalysis {
  std::array<LegCycles, 2> legs;  ///< indexed by toIndex(Side)
  const LegCycles& getLeg(Side s) const { return legs[toIndex(s)]; }
};

/// Events, strides and per-leg mean/SD cycles of a checked trial.
GaitCycleAnalysis analyzeGaitCycles(const GaitTrial& trial, const GaitEventOptions& options = {});

/// Linear interpolation of x(t) at t_query on a uniform grid (clamped at the ends).
double interpolateUniform(const Eigen::VectorXd& t, const Eigen::VectorXd& x, double t_query);

}  // namespace exoguard::validation
