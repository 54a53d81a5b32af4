#pragma once
/// @file thresholds.h
/// Pass/fail thresholds (validation/thresholds.toml) and the Check they produce.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace exoguard::validation {

/// One threshold of thresholds.toml.
struct Threshold {
  std::string name;
  std::optional<double> min;     ///< value >= min passes
  std::optional<double> max;     ///< value <= max passes
  std::optional<bool> required;  ///< yes/no checks: value (1 = yes) must equal it
  std::string unit;              ///< unit of the value, e.g. "deg", "%", "cm", "1"
  std::string reason;
};

/// One evaluated check, as it appears in metrics.json and the report.
struct Check {
  std::string name;         ///< unique, e.g. "joint_angles.right.hip_pearson_r"
  std::string threshold;    ///< name of its Threshold
  double value = 0;         ///< in `unit`; NaN when it could not be computed (fails)
  std::optional<double> min, max;
  std::optional<bool> required;
  std::string unit;
  bool pass = false;
  std::string description;  ///< one line: what is compared
  std::string reason;       ///< the threshold's reason
  /// ">=", "<=", "within" or "==".
  std::string getComparison() const;
  /// Human-readable threshold, e.g. ">= 0.95", "[-25, 25]", "== yes".
  std::string formatThreshold() const;
};

/// The thresholds the suites use; the file must define exactly these, with these units.
struct ThresholdSpec {
  std::string name;
  std::string unit;
  bool is_boolean;
};
const std::vector<ThresholdSpec>& getThresholdSpecs();

class Thresholds {
 public:
  /// validation/thresholds.toml under EXOGUARD_SOURCE_DIR.
  static std::filesystem::path getDefaultPath();
  /// Parses strictly. @throws InputError naming the file, the line, the table and the key.
  static Thresholds load(const std::filesystem::path& path);
  static Thresholds parse(const std::string& text, const std::string& source);

  /// @throws InternalError if @p name is not a known threshold (a bug in a suite).
  const Threshold& get(const std::string& name) const;
  /// A numeric check of @p value against threshold @p threshold (NaN fails).
  Check makeCheck(const std::string& name, const std::string& threshold, double value,
                  const std::string& description) const;
  /// A yes/no check.
  Check makeBoolCheck(const std::string& name, const std::string& threshold, bool value,
                      const std::string& description) const;
  const std::string& getSource() const { return m_source; }

 private:
  std::map<std::string, Threshold> m_thresholds;
  std::string m_source;
};

}  // namespace exoguard::validation
