#pragma once
/// @file winter_reference.h
/// Winter (1991) normal-cadence reference, loaded from reference_data/winter1991_normal_cadence.csv
/// (written by reference_data/convert.py; see its .meta.json for sources, units and signs).

#include <Eigen/Core>

#include <filesystem>
#include <map>
#include <string>

#include "validation/gait_events.h"

namespace exoguard::validation {

/// The folder of the shipped reference tables: EXOGUARD_SOURCE_DIR/reference_data.
std::filesystem::path getDefaultReferenceDataDir();

/// Winter's curves on the 101-point cycle (linear interpolation of the 51 rows at 2 %), right leg,
/// heel strike at 0 %, in the MODEL's sign conventions: angles in rad (flexion/dorsiflexion +),
/// moments as generalized forces per kg (N·m/kg, flexor/dorsiflexor +), GRF on the foot in N/kg (G).
/// Keys as getCycleSignalNames(). Moments have no SD (empty `sd`).
struct WinterReference {
  std::map<std::string, CycleCurve> curves;
  std::string citation;        ///< from the metadata file
  std::string table_file;      ///< path of the CSV read
  double stride_duration = 0;  ///< s (1.1396)
  double walking_speed = 0;    ///< m/s (1.325)
  double toe_off_pct = 0;      ///< first 2 % row where the vertical GRF is zero, minus 2 (%)
  const CycleCurve& getCurve(const std::string& name) const;
  /// The same curves for the left leg: shifted by 50 % of the cycle.
  WinterReference shiftedByHalfCycle() const;
};

/// Reads the table and its metadata (same stem, .meta.json). The suspect ankle moment
/// (ankle_moment_suspect = 1) is replaced by linear interpolation of its neighbours.
/// @throws InputError naming the file, the column or the row.
WinterReference loadWinterReference(const std::filesystem::path& csv_path);

/// Shifts a 101-point periodic curve by @p shift_pct percent of the cycle (positive = later):
/// y(p) = x(p - shift), with the 100 % point equal to the 0 % point.
Eigen::VectorXd shiftCycle(const Eigen::VectorXd& x, double shift_pct);

}  // namespace exoguard::validation
