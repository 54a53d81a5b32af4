#pragma once
/// @file report.h
/// Suites, their results, and the validation run that writes the report:
///   DIR/index.html          one section per comparison: figure, numbers, pass/fail, citation
///   DIR/figures/*.png|.svg  gnuplot (pngcairo and svg terminals); the .gp scripts stay beside them
///   DIR/metrics.json        {"checks": [{name, value, threshold, comparison, unit, pass, ...}], ...}
///                           (with a Baseline: each check's "baseline": {value, pass} and "baseline_label")
///   DIR/<files of suites>   e.g. curves/gait_cycle.csv
/// and prints a summary table. Exit code: 0 every check passes, 1 any fails, 2 bad input.
///
/// Adding a suite: derive from Suite, give it a unique getName() (the `--suite NAME`), build its
/// inputs in the constructor (a GaitTrial, a policy rollout, ...) and return Sections from run():
/// Checks come from Thresholds::makeCheck against a threshold listed in thresholds.toml (add the
/// threshold there and in getThresholdSpecs()). Throw InputError for bad input.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "validation/thresholds.h"

namespace exoguard::validation {

/// An informational number (no threshold), shown in the report and metrics.json.
struct Metric {
  std::string name;  ///< unique, e.g. "hip_loop.right.net_work"
  double value = 0;
  std::string unit;
  std::string description;
};

/// A named table of columns, inlined into a gnuplot script as a datablock `$name`.
struct DataBlock {
  std::string name;                          ///< gnuplot datablock name, [A-Za-z_][A-Za-z0-9_]*
  std::vector<std::string> columns;          ///< written as a comment header
  std::vector<std::vector<double>> values;   ///< column-major, equal lengths; NaN is a gap
};

/// A figure: gnuplot commands (no `set terminal` / `set output`) drawing from the data blocks.
/// Rendered to DIR/figures/<stem>.png and .svg.
struct Figure {
  std::string stem;     ///< file name without extension, [a-z0-9_]+
  std::string title;
  std::string caption;  ///< plain text under the figure
  std::vector<DataBlock> data;
  std::string gnuplot;  ///< e.g. "plot $hip using 1:2 with lines title 'simulated'"
};

/// Recorded motions a section shows in the 3-D viewer (validation/viewer/README.md) side by side on
/// one clock, e.g. the same push with and without the device. The report links
/// `<folder>/viewer.html?motion=<stem>.js,...`; whoever writes the report writes the files
/// (`exoguard validate`: cli/motion_viewer.h), since a suite's library draws no web pages.
struct SectionMotion {
  struct File {
    std::string stem;  ///< file name without extension, [a-z0-9_]+
    std::string json;  ///< the motion, format exoguard_motion_bodies (controllers/motion_bodies.h)
  };
  std::string folder;   ///< relative to the report, [a-z0-9_]+, e.g. "viewer_stability"
  std::string caption;  ///< plain text: what the motions are, in order (the viewer places them side by side)
  std::vector<File> files;
};

/// One comparison of the report.
struct Section {
  std::string id;        ///< HTML anchor, unique
  std::string title;
  std::string citation;  ///< of the reference it compares against (plain text)
  std::vector<std::string> paragraphs;  ///< plain text
  std::vector<Figure> figures;
  std::vector<Check> checks;
  std::vector<Metric> metrics;
  std::vector<std::string> skipped;     ///< checks that could not be evaluated, with the reason
  std::vector<SectionMotion> motions;   ///< linked "watch in 3-D"
};

/// A CSV file a suite writes, relative to the output folder.
struct OutputTable {
  std::filesystem::path relative_path;  ///< e.g. "curves/gait_cycle.csv"
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  ///< column-major
};

struct SuiteResult {
  std::vector<Section> sections;
  std::vector<OutputTable> tables;
};

class Suite {
 public:
  virtual ~Suite() = default;
  /// Unique name, the argument of `--suite`.
  virtual std::string getName() const = 0;
  /// One line for the report's table of contents.
  virtual std::string getDescription() const = 0;
  /// @throws InputError on bad input (the run exits 2).
  virtual SuiteResult run(const Thresholds& thresholds) const = 0;
};

/// Another report's outcome of the same checks, shown beside this one's: for a walking policy, the
/// clip it imitates, so that a reader sees which failures the reference itself has. Informational:
/// it changes no check and no exit code.
struct BaselineCheck {
  double value = 0;  ///< NaN when the baseline could not compute it
  bool pass = false;
};
struct Baseline {
  std::string label;  ///< column heading, e.g. "the clip"
  std::string link;   ///< its report's index.html, relative to this report's directory ("" = none)
  std::map<std::string, BaselineCheck> checks;  ///< by check name; a check it lacks shows "-"
  /// The baseline's outcome of the check @p name, or nullptr if it lacks it.
  const BaselineCheck* find(const std::string& name) const {
    const auto it = checks.find(name);
    return it == checks.end() ? nullptr : &it->second;
  }
};

struct ValidateOptions {
  std::filesystem::path out_dir = "validation_report";  ///< created if missing
  /// Where out_dir will be once the report is whole (a command writes into a temporary folder and
  /// renames it): messages name paths under it. Empty: out_dir itself.
  std::filesystem::path shown_dir;
  std::vector<std::string> suites;                      ///< names to run; empty = all
  std::filesystem::path thresholds_file = Thresholds::getDefaultPath();
  std::string title = "ExoGuard validation";
  std::string motion;                                   ///< what was validated (file, policy, clip)
  /// A page showing the motion in 3-D (validation/viewer/), relative to out_dir and written there by
  /// the caller: linked beside the motion. Empty: none.
  std::string motion_viewer;
  bool make_figures = true;                             ///< run gnuplot
  std::string gnuplot = "";                             ///< executable; empty = the one CMake found, else "gnuplot"
  std::optional<Baseline> baseline;                     ///< a column beside the checks (Baseline)
  bool progress = true;  ///< a line on `err` as each suite starts and ends (suite k of N, its time, the elapsed)
  /// Writes a section's motions and the viewer into the folder given (out_dir / motion.folder,
  /// created), returning whether the viewer is there to link. Unset: motions are not shown.
  std::function<bool(const std::filesystem::path& dir, const SectionMotion& motion)> write_motion;
};

/// `path` (under o.out_dir, or o.out_dir itself) as it will be named once the report is in
/// o.shown_dir.
std::filesystem::path shownPath(const ValidateOptions& o, const std::filesystem::path& path);

/// Runs the selected suites and writes the report. Prints the summary table to @p out and errors to
/// @p err. @return 0 if every evaluated check passes, 1 if any fails, 2 on bad input (InputError:
/// unknown suite name, bad thresholds file, bad motion data...). Other exceptions propagate.
int runValidation(const ValidateOptions& options, const std::vector<std::shared_ptr<const Suite>>& suites,
                  std::ostream& out, std::ostream& err);

/// Writes a figure's script to @p dir/<stem>.gp and renders PNG and SVG. @return "" or the error text.
std::string renderFigure(const Figure& figure, const std::filesystem::path& dir, const std::string& gnuplot);

/// HTML-escapes text.
std::string escapeHtml(const std::string& text);

}  // namespace exoguard::validation
