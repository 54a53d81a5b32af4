#include "validation/thresholds.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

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
      {"experiment_inputs_available", "1", true},  {"paper_finding_reproduced", "1", true},
      {"device_region_area_gain", "%", false},     {"push_timing_area_difference", "%", false},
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
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}: line {}: {}", source, e.source().begin.line, e.description()));
  }
  Thresholds t;
  t.m_source = source;
  std::map<std::string, const ThresholdSpec*> specs;
  for (const auto& s : getThresholdSpecs()) specs[s.name] = &s;
  for (const auto& [key, node] : root) {
    const std::string name(key.str());
    const int line = static_cast<int>(node.source().begin.line);
    const auto it = specs.find(name);
    if (it == specs.end())
      throw InputError(fmt::format("{}: line {}: unknown threshold [{}] (no suite uses it; known: see "
                                   "getThresholdSpecs() in validation/thresholds.cpp)",
                                   source, line, name));
    const toml::table* tab = node.as_table();
    if (!tab) throw InputError(fmt::format("{}: line {}: '{}' must be a table [{}]", source, line, name, name));
    Threshold th;
    th.name = name;
    for (const auto& [k, v] : *tab) {
      const std::string kk(k.str());
      const int kl = static_cast<int>(v.source().begin.line);
      auto num = [&]() {
        if (auto d = v.value<double>()) return *d;
        throw InputError(fmt::format("{}: line {}: [{}].{} must be a number", source, kl, name, kk));
      };
      if (kk == "min") th.min = num();
      else if (kk == "max") th.max = num();
      else if (kk == "required") {
        if (!v.is_boolean())
          throw InputError(fmt::format("{}: line {}: [{}].required must be true or false", source, kl, name));
        th.required = v.value<bool>();
      } else if (kk == "unit" || kk == "reason") {
        if (!v.is_string())
          throw InputError(fmt::format("{}: line {}: [{}].{} must be a string", source, kl, name, kk));
        (kk == "unit" ? th.unit : th.reason) = *v.value<std::string>();
      } else {
        throw InputError(fmt::format("{}: line {}: [{}]: unknown key '{}' (expected min, max, required, unit, reason)",
                                     source, kl, name, kk));
      }
    }
    const ThresholdSpec& spec = *it->second;
    if (th.reason.empty())
      throw InputError(fmt::format("{}: line {}: [{}] has no reason (every threshold says why)", source, line, name));
    if (th.unit != spec.unit)
      throw InputError(fmt::format("{}: line {}: [{}].unit is '{}', expected '{}' (the unit the check reports in)",
                                   source, line, name, th.unit, spec.unit));
    if (spec.is_boolean && (!th.required || th.min || th.max))
      throw InputError(fmt::format("{}: line {}: [{}] is a yes/no check: give 'required' and no min/max", source,
                                   line, name));
    if (!spec.is_boolean && (th.required || (!th.min && !th.max)))
      throw InputError(fmt::format("{}: line {}: [{}] is numeric: give min and/or max and no 'required'", source,
                                   line, name));
    if (th.min && th.max && !(*th.min <= *th.max))
      throw InputError(fmt::format("{}: line {}: [{}]: min {} > max {}", source, line, name, *th.min, *th.max));
    t.m_thresholds[name] = th;
  }
  for (const auto& s : getThresholdSpecs())
    if (!t.m_thresholds.count(s.name))
      throw InputError(fmt::format("{}: threshold [{}] is missing (unit '{}')", source, s.name, s.unit));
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
