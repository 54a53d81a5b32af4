#include "validation/thresholds.h"

#include <optional>

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "config/strict_toml.h"
#include "validation/errors.h"

namespace exoguard::validation {

const std::vector<ThresholdSpec>& getThresholdSpecs() {
  static const std::vector<ThresholdSpec> s{
      {"min_strides_per_leg", "1", false},         {"hip_angle_pearson_r", "1", false},
      {"hip_angle_rmse_offset_removed", "deg", false}, {"hip_angle_range_error", "%", false},
      {"knee_angle_pearson_r", "1", false},        {"knee_angle_rmse", "deg", false},
      {"ankle_angle_pearson_r", "1", false},       {"hip_moment_range_error", "%", false},
      {"hip_loop_direction_matches", "1", true},   {"foot_placement_error_wang", "cm", false},
      {"foot_placement_error_hof", "cm", false},
      {"grf_vertical_pearson_r", "1", false},      {"grf_vertical_peak_error", "%", false},
      {"grf_fore_aft_pearson_r", "1", false},      {"step_time_asymmetry", "%", false},
      {"experiment_inputs_available", "1", true},  {"paper_finding_reproduced", "1", true},
      {"device_region_area_gain", "%", false},     {"push_timing_area_difference", "%", false},
      {"device_region_area_gain_ci_low", "%", false}, {"older_gain_difference", "%", false},
      {"device_hip_torque_peak", "N*m", false},    {"hip_torque_profile_change", "%", false},
      {"region_boundary_within_search", "1", true},
  };
  return s;
}

std::string Check::getComparison() const {
  if (required) return "==";
  if (min && max) return "within";
  return min ? ">=" : "<=";
}

std::string Check::formatThreshold() const {
  if (required) return *required ? "== yes" : "== no";
  if (min && max) return fmt::format("[{:g}, {:g}]", *min, *max);
  return min ? fmt::format(">= {:g}", *min) : fmt::format("<= {:g}", *max);
}

std::filesystem::path Thresholds::getDefaultPath() {
  return std::filesystem::path(EXOGUARD_SOURCE_DIR) / "validation" / "thresholds.toml";
}

Thresholds Thresholds::load(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the thresholds file", path.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path.string());
}

Thresholds Thresholds::parse(const std::string& text, const std::string& source) {
  const toml::table root = parseTomlText(text, source);
  Thresholds t;
  t.m_source = source;
  std::map<std::string, const ThresholdSpec*> specs;
  for (const auto& s : getThresholdSpecs()) specs[s.name] = &s;
  StrictTable top(root, source, "");
  for (const auto& [key, node] : root) {
    const std::string name(key.str());
    const auto it = specs.find(name);
    if (it == specs.end())
      throw InputError(fmt::format("{}: unknown threshold [{}]: expected one a suite uses (getThresholdSpecs() in "
                                   "validation/thresholds.cpp)",
                                   top.where(name), name));
    std::optional<StrictTable> tab = top.getTable(name);  // InputError unless a table
    StrictTable& r = *tab;
    const std::string at = top.where(name);
    Threshold th;
    th.name = name;
    if (r.has("min")) th.min = r.requireDouble("min");
    if (r.has("max")) th.max = r.requireDouble("max");
    if (r.has("required")) th.required = r.getBool("required", false);
    th.unit = r.getString("unit", "");
    th.reason = r.getString("reason", "");
    r.finish({"min", "max", "required", "unit", "reason"});
    const ThresholdSpec& spec = *it->second;
    if (th.reason.empty())
      throw InputError(fmt::format("{}: no reason: expected one (every threshold says why)", at));
    if (th.unit != spec.unit)
      throw InputError(fmt::format("{}.unit = '{}': expected '{}' (the unit the check reports in)", at, th.unit, spec.unit));
    if (spec.is_boolean && (!th.required || th.min || th.max))
      throw InputError(fmt::format("{}: a yes/no check: expected 'required' and no min/max", at));
    if (!spec.is_boolean && (th.required || (!th.min && !th.max)))
      throw InputError(fmt::format("{}: a numeric check: expected min and/or max and no 'required'", at));
    if (th.min && th.max && !(*th.min <= *th.max))
      throw InputError(fmt::format("{}: min = {}, max = {}: expected min <= max", at, *th.min, *th.max));
    t.m_thresholds[name] = th;
  }
  for (const auto& s : getThresholdSpecs())
    if (!t.m_thresholds.count(s.name))
      throw InputError(fmt::format("{}: threshold [{}] is missing: expected it (unit '{}')", source, s.name, s.unit));
  return t;
}

const Threshold& Thresholds::get(const std::string& name) const {
  const auto it = m_thresholds.find(name);
  if (it == m_thresholds.end()) throw InternalError("no threshold '" + name + "' (add it to getThresholdSpecs())");
  return it->second;
}

Check Thresholds::makeCheck(const std::string& name, const std::string& threshold, double value,
                            const std::string& description) const {
  const Threshold& th = get(threshold);
  EXOGUARD_VALIDATION_DEMAND(!th.required);
  Check c;
  c.name = name;
  c.threshold = threshold;
  c.value = value;
  c.min = th.min;
  c.max = th.max;
  c.unit = th.unit;
  c.description = description;
  c.reason = th.reason;
  c.pass = std::isfinite(value) && (!th.min || value >= *th.min) && (!th.max || value <= *th.max);
  return c;
}

Check Thresholds::makeBoolCheck(const std::string& name, const std::string& threshold, bool value,
                                const std::string& description) const {
  const Threshold& th = get(threshold);
  EXOGUARD_VALIDATION_DEMAND(th.required.has_value());
  Check c;
  c.name = name;
  c.threshold = threshold;
  c.value = value ? 1.0 : 0.0;
  c.required = th.required;
  c.unit = th.unit;
  c.description = description;
  c.reason = th.reason;
  c.pass = value == *th.required;
  return c;
}

}  // namespace exoguard::validation
