#pragma once
/// @file gait_trial.h
/// The input of every gait suite: a fixed-rate time series of one walking trial (simulated,
/// retargeted or measured). Frames and signs as docs/notation.md: G is ground, x forward, y up,
/// z to the right; coordinates by the model's names, in radians, with the model's anatomical signs.
///
/// Every field but `time` and `body_mass` is optional: an empty matrix or map means "not recorded",
/// and the suites that need it say so in the report instead of failing.

#include <Eigen/Core>

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace exoguard::validation {

enum class Side { Left = 0, Right = 1 };
constexpr std::array<Side, 2> kSides{Side::Left, Side::Right};
/// "l" or "r": the suffix of the model's coordinate names.
const char* getSideSuffix(Side side);
/// "left" or "right".
const char* getSideName(Side side);
inline Side getOtherSide(Side side) { return side == Side::Left ? Side::Right : Side::Left; }
inline int toIndex(Side side) { return static_cast<int>(side); }

/// The model's 23 actuated coordinate names, in order (docs/notation.md).
const std::vector<std::string>& getCoordinateNames();

/// Signals of one foot, each (3 x n) in G or (n) — empty when not recorded.
struct FootSignals {
  Eigen::Matrix3Xd p_GHeel;  ///< heel point from G's origin, in G (3 x n, m); also the foot-placement point
  Eigen::Matrix3Xd p_GToe;   ///< toe point from G's origin, in G (3 x n, m)
  Eigen::Matrix3Xd F_GFoot;  ///< force of the ground on the foot, in G (3 x n, N); y is the vertical GRF
  Eigen::VectorXd contact;   ///< 1 = foot in contact, 0 = not (n); used when F_GFoot is absent
};

/// One walking trial. n samples at a fixed rate.
struct GaitTrial {
  std::string name;                      ///< free text shown in the report ("retargeted DeepMimic clip")
  double body_mass = 0;                  ///< kg, > 0 (moments are compared per kg)
  Eigen::VectorXd time;                  ///< s (n), strictly increasing, uniform step
  std::map<std::string, Eigen::VectorXd> q;    ///< coordinate name -> angle (rad, model signs) (n)
  std::map<std::string, Eigen::VectorXd> tau;  ///< coordinate name -> generalized force (N·m, + in the
                                               ///< + coordinate direction, e.g. flexor +) (n)
  std::array<FootSignals, 2> feet;       ///< indexed by toIndex(Side)
  Eigen::Matrix3Xd p_GPelvis;            ///< pelvis origin, in G (3 x n, m)
  Eigen::Matrix3Xd v_GPelvis;            ///< its velocity in G (3 x n, m/s)
  Eigen::Matrix3Xd p_GCom;               ///< whole-body centre of mass, in G (3 x n, m)
  Eigen::Matrix3Xd v_GCom;               ///< its velocity in G (3 x n, m/s)
  Eigen::Matrix3Xd F_GPelvisResidual;    ///< inverse-dynamics residual force on the pelvis, in G (3 x n, N)
  Eigen::Matrix3Xd M_GPelvisResidual;    ///< residual moment on the pelvis about its origin, in G (3 x n, N·m)
  Eigen::Matrix3Xd F_GPush;              ///< external push applied to the pelvis, in G (3 x n, N); zero = none

  int getNumSamples() const { return static_cast<int>(time.size()); }
  double getTimeStep() const { return time.size() > 1 ? (time(time.size() - 1) - time(0)) / (time.size() - 1) : 0; }
  FootSignals& updFoot(Side s) { return feet[toIndex(s)]; }
  const FootSignals& getFoot(Side s) const { return feet[toIndex(s)]; }
};

/// Checks sizes, finiteness, the fixed rate (steps within 1e-6 relative), the mass and the
/// coordinate names. @p source names the trial in messages (a file path or "retargeted clip").
/// @param rowLines  the file line of each sample (CsvTable::getRowLines), so that a message about
///                  a sample names its line; empty: samples are named by index only.
/// @throws InputError naming the source, the field, the value and what was expected.
void checkGaitTrial(const GaitTrial& trial, const std::string& source, const std::vector<int>& rowLines = {});

/// CSV form: `# name = ...` and `# body_mass = ...` (kg) lines, then one column per signal:
///   time; <coordinate> (rad); tau_<coordinate> (N·m);
///   p_GHeel_<l|r>_<x|y|z>, p_GToe_<l|r>_<x|y|z> (m); F_GFoot_<l|r>_<x|y|z> (N); contact_<l|r> (0/1);
///   p_GPelvis_<x|y|z>, p_GCom_<x|y|z> (m); v_GPelvis_<x|y|z>, v_GCom_<x|y|z> (m/s);
///   F_GPelvisResidual_<x|y|z> (N); M_GPelvisResidual_<x|y|z> (N·m); F_GPush_<x|y|z> (N).
/// Columns whose names start with `x_` are ignored (user extras); any other unknown column is an
/// error, as is a vector with only some of its three components.
/// @throws InputError naming the file, line or column.
GaitTrial readGaitTrialCsv(const std::filesystem::path& path);
/// Writes every recorded signal of @p trial in the form readGaitTrialCsv reads.
void writeGaitTrialCsv(const GaitTrial& trial, const std::filesystem::path& path);

}  // namespace exoguard::validation
