#include "validation/trial_summary.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <set>

#include "validation/errors.h"
#include "validation/report.h"

namespace exoguard::validation {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string thresholdText(const nlohmann::json& t) {
  if (t.is_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < t.size(); ++i) s += (i ? ", " : "") + thresholdText(t[i]);
    return s + "]";
  }
  if (t.is_number()) return fmt::format("{:g}", t.get<double>());
  if (t.is_boolean()) return t.get<bool>() ? "true" : "false";
  if (t.is_string()) return t.get<std::string>();
  return "";
}

double medianOf(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string numberText(double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v) : "nan"; }

nlohmann::ordered_json numberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

// Writes through a temporary file so that a reader never sees half a summary.
void writeAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    if (!f) throw InputError(fmt::format("{}: cannot be written", tmp.string()));
  }
  std::filesystem::rename(tmp, path);
}

// One table: a row per check, with its pass count over the trials and the spread of its value.
std::string formatHtml(const TrialSummary& s, const std::vector<std::string>& links) {
  const int n = static_cast<int>(s.trial_labels.size());
  std::string h = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>ExoGuard validation: trials</title>\n"
                  "<style>body{font-family:sans-serif;max-width:70em;margin:auto}td,th{padding:2px 8px}"
                  "td.n{text-align:right}.pass{color:#070}.fail{color:#b00}</style></head><body>\n";
  h += fmt::format("<h1>Validation over {} trials <span class=\"{}\">{}</span></h1>\n", n, s.passed ? "pass" : "fail",
                   s.passed ? "PASS" : "FAIL");
  h += fmt::format("<p>{} of {} trials passed every check. Trials:", s.trials_all_passed, n);
  for (int k = 0; k < n; ++k)
    h += links.empty() ? " " + escapeHtml(s.trial_labels[k])
                       : fmt::format(" <a href=\"{}\">{}</a>", escapeHtml(links[k]), escapeHtml(s.trial_labels[k]));
  h += "</p>\n";
  if (s.baseline)
    h += fmt::format("<p>Beside the spread: the same checks on {}{}.</p>\n", escapeHtml(s.baseline->label),
                     s.baseline->link.empty() ? std::string()
                                              : fmt::format(" (<a href=\"{}\">its report</a>)", escapeHtml(s.baseline->link)));
  h += "<table>\n<tr><th>check</th><th>passed</th><th>min</th><th>median</th><th>max</th><th>threshold</th>";
  if (s.baseline) h += "<th>" + escapeHtml(s.baseline->label) + "</th>";
  h += "</tr>\n";
  for (const CheckSpread& c : s.checks) {
    const bool all = c.trials_evaluated == n && c.trials_passed == n;
    h += fmt::format("<tr><td>{}</td><td class=\"n {}\">{}/{}</td><td class=\"n\">{:.4g}</td><td class=\"n\">{:.4g}</td>"
                     "<td class=\"n\">{:.4g}</td><td>{} {} {}</td>",
                     escapeHtml(c.name), all ? "pass" : "fail", c.trials_passed, n, c.min, c.median, c.max,
                     escapeHtml(c.comparison), escapeHtml(c.threshold), escapeHtml(c.unit == "1" ? "" : c.unit));
    if (s.baseline) {
      const BaselineCheck* b = s.baseline->find(c.name);
      h += !b ? std::string("<td>-</td>")
              : fmt::format("<td class=\"n {}\">{:.4g} {}</td>", b->pass ? "pass" : "fail", b->value,
                            b->pass ? "PASS" : "FAIL");
    }
    h += "</tr>\n";
  }
  return h + "</table>\n</body></html>\n";
}

}  // namespace

std::vector<CheckOutcome> readCheckOutcomes(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: cannot be read (expected a validation report's metrics.json)", file.string()));
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not JSON ({})", file.string(), e.what()));
  }
  if (!j.is_object() || !j.contains("checks") || !j["checks"].is_array())
    throw InputError(fmt::format("{}: no \"checks\" array (expected a validation report's metrics.json)", file.string()));
  std::vector<CheckOutcome> out;
  for (std::size_t i = 0; i < j["checks"].size(); ++i) {
    const nlohmann::json& c = j["checks"][i];
    const std::string where = fmt::format("{}: checks[{}]", file.string(), i);
    if (!c.is_object() || !c.contains("name") || !c["name"].is_string())
      throw InputError(where + ": expected an object with a string \"name\"");
    if (!c.contains("pass") || !c["pass"].is_boolean())
      throw InputError(fmt::format("{} ({}): \"pass\" must be true or false", where, c["name"].get<std::string>()));
    if (!c.contains("value") || !(c["value"].is_number() || c["value"].is_null()))
      throw InputError(fmt::format("{} ({}): \"value\" must be a number or null", where, c["name"].get<std::string>()));
    CheckOutcome o;
    o.name = c["name"].get<std::string>();
    o.pass = c["pass"].get<bool>();
    o.value = c["value"].is_null() ? kNaN : c["value"].get<double>();
    if (c.contains("unit") && c["unit"].is_string()) o.unit = c["unit"].get<std::string>();
    if (c.contains("comparison") && c["comparison"].is_string()) o.comparison = c["comparison"].get<std::string>();
    if (c.contains("threshold")) o.threshold = thresholdText(c["threshold"]);
    out.push_back(std::move(o));
  }
  return out;
}

Baseline makeBaseline(const std::string& label, const std::string& link, const std::vector<CheckOutcome>& outcomes) {
  Baseline b;
  b.label = label;
  b.link = link;
  for (const CheckOutcome& o : outcomes)
    if (!b.checks.emplace(o.name, BaselineCheck{o.value, o.pass}).second)
      throw InputError(fmt::format("baseline '{}': check '{}' appears twice", label, o.name));
  return b;
}

TrialSummary summarizeTrials(const std::vector<std::string>& labels,
                             const std::vector<std::vector<CheckOutcome>>& trials) {
  if (labels.size() != trials.size())
    throw InputError(fmt::format("trial summary: {} labels for {} trials", labels.size(), trials.size()));
  if (trials.empty()) throw InputError("trial summary: no trials");
  TrialSummary s;
  s.trial_labels = labels;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<double>> values;
  for (std::size_t k = 0; k < trials.size(); ++k) {
    std::set<std::string> seen;
    bool all = true;
    for (const CheckOutcome& o : trials[k]) {
      if (!seen.insert(o.name).second)
        throw InputError(fmt::format("trial summary: check '{}' appears twice in trial '{}'", o.name, labels[k]));
      auto it = index.find(o.name);
      if (it == index.end()) {
        it = index.emplace(o.name, s.checks.size()).first;
        CheckSpread c;
        c.name = o.name;
        c.unit = o.unit;
        c.comparison = o.comparison;
        c.threshold = o.threshold;
        s.checks.push_back(c);
        values.emplace_back();
      }
      CheckSpread& c = s.checks[it->second];
      ++c.trials_evaluated;
      if (o.pass) ++c.trials_passed;
      else all = false;
      if (std::isfinite(o.value)) values[it->second].push_back(o.value);
    }
    if (all && !trials[k].empty()) ++s.trials_all_passed;
  }
  const int n = static_cast<int>(trials.size());
  s.passed = !s.checks.empty();
  for (std::size_t i = 0; i < s.checks.size(); ++i) {
    CheckSpread& c = s.checks[i];
    const std::vector<double>& v = values[i];
    c.min = v.empty() ? kNaN : *std::min_element(v.begin(), v.end());
    c.max = v.empty() ? kNaN : *std::max_element(v.begin(), v.end());
    c.median = medianOf(v);
    if (c.trials_evaluated != n || c.trials_passed != n) s.passed = false;
  }
  // A trial with a check the others lack: that check has trials_evaluated < n, so passed is false.
  return s;
}

void writeTrialSummary(const TrialSummary& s, const std::filesystem::path& dir, std::ostream& out,
                       const std::vector<std::string>& report_links, const std::filesystem::path& shown_dir) {
  if (!report_links.empty() && report_links.size() != s.trial_labels.size())
    throw InputError(fmt::format("trial summary: {} report links for {} trials", report_links.size(),
                                 s.trial_labels.size()));
  std::filesystem::create_directories(dir);
  const int n = static_cast<int>(s.trial_labels.size());
  nlohmann::ordered_json j;
  j["trials"] = s.trial_labels;
  j["num_trials"] = n;
  j["trials_all_passed"] = s.trials_all_passed;
  j["passed"] = s.passed;
  j["checks"] = nlohmann::ordered_json::array();
  if (s.baseline) j["baseline_label"] = s.baseline->label;
  std::string csv = "name,unit,comparison,threshold,trials_evaluated,trials_passed,min,median,max";
  csv += s.baseline ? ",baseline_value,baseline_pass\n" : "\n";
  for (const CheckSpread& c : s.checks) {
    nlohmann::ordered_json jc = {{"name", c.name},
                                 {"unit", c.unit},
                                 {"comparison", c.comparison},
                                 {"threshold", c.threshold},
                                 {"trials_evaluated", c.trials_evaluated},
                                 {"trials_passed", c.trials_passed},
                                 {"min", numberOrNull(c.min)},
                                 {"median", numberOrNull(c.median)},
                                 {"max", numberOrNull(c.max)}};
    // Thresholds like "[-25, 25]" hold a comma: quote them.
    csv += fmt::format("{},{},{},\"{}\",{},{},{},{},{}", c.name, c.unit, c.comparison, c.threshold,
                       c.trials_evaluated, c.trials_passed, numberText(c.min), numberText(c.median),
                       numberText(c.max));
    if (s.baseline) {
      if (const BaselineCheck* b = s.baseline->find(c.name)) {
        jc["baseline"] = {{"value", numberOrNull(b->value)}, {"pass", b->pass}};
        csv += fmt::format(",{},{}", numberText(b->value), b->pass ? "true" : "false");
      } else {
        jc["baseline"] = nullptr;
        csv += ",,";
      }
    }
    csv += "\n";
    j["checks"].push_back(jc);
  }
  writeAtomically(dir / "trials_summary.json", j.dump(2) + "\n");
  writeAtomically(dir / "trials_summary.csv", csv);
  writeAtomically(dir / "trials_summary.html", formatHtml(s, report_links));

  out << fmt::format("\nOver {} trials ({}):\n", n, fmt::join(s.trial_labels, ", "));
  out << fmt::format("{:<46} {:>7} {:>10} {:>10} {:>10}  {:<22}", "check", "passed", "min", "median", "max",
                     "threshold");
  if (s.baseline) out << "  " << s.baseline->label;
  out << '\n';
  for (const CheckSpread& c : s.checks) {
    const std::string passed = c.trials_evaluated == n ? fmt::format("{}/{}", c.trials_passed, n)
                                                       : fmt::format("{}/{}*", c.trials_passed, c.trials_evaluated);
    const std::string unit = c.unit == "1" ? "" : " " + c.unit;  // "1": dimensionless
    out << fmt::format("{:<46} {:>7} {:>10.4g} {:>10.4g} {:>10.4g}  {:<22}", c.name, passed, c.min, c.median, c.max,
                       c.comparison + " " + c.threshold + unit);
    if (s.baseline) {
      const BaselineCheck* b = s.baseline->find(c.name);
      out << (!b ? std::string("  -") : fmt::format("  {:>10.4g} {}", b->value, b->pass ? "PASS" : "FAIL"));
    }
    out << '\n';
  }
  if (std::any_of(s.checks.begin(), s.checks.end(), [n](const CheckSpread& c) { return c.trials_evaluated != n; }))
    out << "* evaluated in fewer trials than were run (a trial's report lacks the check)\n";
  out << fmt::format("{}: {} of {} trials passed every check; summary {}\n", s.passed ? "PASS" : "FAIL",
                     s.trials_all_passed, n, ((shown_dir.empty() ? dir : shown_dir) / "trials_summary.json").string());
}

}  // namespace exoguard::validation
