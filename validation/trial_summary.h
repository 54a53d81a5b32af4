#pragma once
/// @file trial_summary.h
/// The spread of the validation checks over several trials of one gait, e.g. a walking policy
/// started at several phases of its clip (`exoguard validate --policy DIR --trials N`). One trial is
/// one deterministic rollout: a policy whose checkpoints land in one of two gait modes passes or
/// fails a check depending on where its trial starts, so a single report is not a stable measure.
///
/// Each trial is a report of its own (report.h); this reads their metrics.json back, so the summary
/// can be made of any set of reports, and writes
///   DIR/trials_summary.json  {"trials": [...], "checks": [{name, trials_evaluated, trials_passed,
///                            min, median, max, ...}], "trials_all_passed": k, "passed": bool}
///   DIR/trials_summary.csv   one row per check (with a baseline: its value and pass as the last columns)
///   DIR/trials_summary.html  the same table, linked to each trial's report
/// and prints a table.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "validation/report.h"

namespace exoguard::validation {

/// One check of one report, as its metrics.json gives it.
struct CheckOutcome {
  std::string name;
  double value = 0;           ///< NaN when the report has null (no value could be computed)
  bool pass = false;
  std::string unit;
  std::string comparison;     ///< ">=", "<=", "within", "=="
  std::string threshold;      ///< the threshold as text, e.g. "0.95" or "[-25, 25]"
};

/// The checks of a report's metrics.json, in its order.
/// @throws InputError naming the file when it is missing, not JSON, or has no "checks" array of
/// objects with a string "name", a boolean "pass" and a number or null "value".
std::vector<CheckOutcome> readCheckOutcomes(const std::filesystem::path& metrics_json);

/// One check over the trials.
struct CheckSpread {
  std::string name, unit, comparison, threshold;
  int trials_evaluated = 0;   ///< trials whose report has this check
  int trials_passed = 0;      ///< of those, the ones where it passed
  double min = 0, median = 0, max = 0;  ///< over the evaluated trials' finite values; NaN if none
};

struct TrialSummary {
  std::vector<std::string> trial_labels;
  std::vector<CheckSpread> checks;  ///< in order of first appearance over the trials
  int trials_all_passed = 0;        ///< trials whose every check passed
  /// Every check passed in every trial, and every trial has every check (a check missing from a
  /// trial, e.g. because it fell before enough strides, counts against it).
  bool passed = false;
  /// Shown beside the spread (e.g. the clip the policy imitates); changes no count and no result.
  std::optional<Baseline> baseline;
};

/// The baseline of @p outcomes (one report's checks, e.g. readCheckOutcomes of the clip's report).
Baseline makeBaseline(const std::string& label, const std::string& link, const std::vector<CheckOutcome>& outcomes);

/// @p trials[k] is the outcome of the trial labelled @p labels[k] (equal sizes, at least one).
/// @throws InputError on unequal sizes, no trials, or a check name twice in one trial.
TrialSummary summarizeTrials(const std::vector<std::string>& labels,
                             const std::vector<std::vector<CheckOutcome>>& trials);

/// Writes trials_summary.json, .csv and .html into @p out_dir (each to a temporary file first,
/// then renamed) and prints the table to @p out. @p report_links: empty, or for each trial the
/// path of its index.html relative to @p out_dir, for the HTML table.
/// @throws InputError if report_links is neither empty nor one per trial.
/// @p shown_dir: where out_dir will be (named in the printed line); empty: out_dir.
void writeTrialSummary(const TrialSummary& summary, const std::filesystem::path& out_dir, std::ostream& out,
                       const std::vector<std::string>& report_links = {}, const std::filesystem::path& shown_dir = {});

}  // namespace exoguard::validation
