#pragma once
/// @file stability_region.h
/// Stability regions (issue 9): the set of pushes (direction θ, magnitude |F|) after which a walker
/// survives, summarised per direction by the largest magnitude survived [Kumar et al. 2020, Fig. 5].
///
/// Directions follow docs/notation.md: θ = 0 forward (+x of G), θ = +π/2 to the person's left (−z of
/// G), F_G = |F| (cos θ, 0, −sin θ). Radians and newtons in memory; degrees only in files and figures.
///
/// The simulations are the caller's: it passes a SurvivalFunction (typically branching a simulation
/// from one saved walking state, pushing, and reporting whether the walker is still up). Every
/// direction is searched independently of the others, so the caller may distribute directions
/// (threads through RegionSearchOptions::run_tasks, or MPI ranks through
/// RegionSearchOptions::direction_indices and mergeRegions) and gets the same numbers bit for bit.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "validation/report.h"

namespace exoguard::validation {

/// Whether the walker survives a push of @p magnitude_N (N, >= 0) in direction @p direction_rad
/// (rad, docs/notation.md). Must be deterministic for the region to be reproducible.
using SurvivalFunction = std::function<bool(double direction_rad, double magnitude_N)>;

/// Runs every task once, in any order and on any threads; returns when all have finished. Tasks
/// write disjoint results, so the order does not change them. An exception from a task should be
/// rethrown by the runner (the serial default does).
using TaskRunner = std::function<void(std::vector<std::function<void()>>& tasks)>;

/// One evaluation of a SurvivalFunction.
struct SurvivalQuery {
  double direction_rad = 0;  ///< rad
  double magnitude_N = 0;    ///< N
  bool survived = false;
};

/// What the search assumes of the lower end of the magnitude interval.
enum class LowerBound {
  Assumed,  ///< survival at lo is assumed and not evaluated (lo = 0: the unpushed walker walks on)
  Checked,  ///< lo is evaluated first; if the walker falls there the search stops with 0 N
};

/// The search along one direction.
struct DirectionSearch {
  double direction_rad = 0;
  /// Largest magnitude known to survive (N): hi if hi survives; else the largest surviving bisection
  /// point (or lo), within resolution below the first failure found; 0 if LowerBound::Checked and lo fails.
  double max_survived_N = 0;
  /// Smallest magnitude known to fail (N); +inf if none failed (hi survived).
  double min_failed_N = 0;
  int evaluations = 0;                 ///< calls of the SurvivalFunction
  std::vector<SurvivalQuery> queries;  ///< every evaluation, in call order (evaluations long)
};

/// Largest magnitude survived along @p direction_rad, by bisection on [lo_N, hi_N], assuming that
/// survival is monotone in magnitude (survive at F ⇒ survive at every F' < F).
///
/// Order of evaluations: lo (only if LowerBound::Checked; a fall there returns 0 N), then hi (if the
/// walker survives hi, returns hi after that one evaluation), then midpoints of the bracket
/// [largest survived, smallest failed] until it is no wider than @p resolution_N. Without the check of
/// lo that is 1 + ceil(log2((hi − lo)/resolution)) evaluations. If survival is not monotone the result
/// is still a magnitude that survived, next to one that failed, but not necessarily the largest one.
/// The true threshold t (survive iff F < t, lo < t <= hi) satisfies t − resolution <= result < t.
///
/// @param lo_N, hi_N  magnitudes (N), 0 <= lo_N < hi_N, finite
/// @param resolution_N  width (N) of the final bracket, > 0
/// @throws InputError on an empty function or bad bounds (the message names the value and the range).
DirectionSearch searchDirection(const SurvivalFunction& survives, double direction_rad, double lo_N, double hi_N,
                                double resolution_N, LowerBound lower_bound = LowerBound::Assumed);

/// The first failure on a ladder of magnitudes: lo + step, lo + 2 step, ... (the last rung clipped to
/// hi) until the walker falls, then bisection between the last rung survived and the first failed one
/// down to @p resolution_N. Unlike searchDirection it does not assume monotone survival above the first
/// failure: every magnitude it tried below the result survived, and the result does not depend on hi
/// unless every rung survives (then hi, as searchDirection's censored case). It can step over a failing
/// interval narrower than @p step_N. ceil((t − lo)/step) + ceil(log2(step/resolution)) evaluations for a
/// threshold t (one fewer bisection when the step is a power-of-two multiple of the resolution).
/// @param step_N  rung spacing (N), > 0, finite
/// @throws InputError as searchDirection, and on a bad step.
DirectionSearch searchDirectionLadder(const SurvivalFunction& survives, double direction_rad, double lo_N, double hi_N,
                                      double step_N, double resolution_N, LowerBound lower_bound = LowerBound::Assumed);

/// searchDirection's max_survived_N; adds its number of evaluations to @p *evaluations if given.
double findMaxSurvivedMagnitude(const SurvivalFunction& survives, double direction_rad, double lo_N, double hi_N,
                                double resolution_N, int* evaluations = nullptr,
                                LowerBound lower_bound = LowerBound::Assumed);

/// Stability region: per direction (increasing), the largest magnitude survived.
struct StabilityRegion {
  std::vector<double> directions_rad;  ///< n, increasing, in [−π, π)
  std::vector<double> max_survived_N;  ///< n, N
  std::vector<int> evaluations_by_direction;  ///< n, calls of the SurvivalFunction per direction
  int evaluations = 0;                 ///< sum of evaluations_by_direction
  /// The largest magnitude the search tried (N), 0 if unknown. A direction whose max_survived_N reached
  /// it is censored: the walker survived every push tried, its boundary lies beyond, and the area is a
  /// lower bound. mergeRegions requires the parts to agree on it.
  double max_magnitude_N = 0;
  /// Whether direction @p i is censored (max_magnitude_N > 0 and max_survived_N[i] >= it).
  bool isCensored(std::size_t i) const { return max_magnitude_N > 0 && max_survived_N.at(i) >= max_magnitude_N; }
  /// The number of censored directions.
  int countCensoredDirections() const;
  /// calcRegionArea(directions_rad, max_survived_N), N². For a part holding only some directions it is
  /// the polygon through those points; mergeRegions recomputes it for the whole.
  double area_N2 = 0;
};

/// Options of computeStabilityRegion.
struct RegionSearchOptions {
  double min_magnitude_N = 0;  ///< lo of every search (N), >= 0
  LowerBound lower_bound = LowerBound::Assumed;
  /// Which of the n directions to search (indices into makeRegionDirections(n)); empty = all. A
  /// distributed run gives each rank a disjoint subset and merges the parts with mergeRegions.
  std::vector<int> direction_indices;
  TaskRunner run_tasks;  ///< empty = the directions one after another on this thread
  /// > 0: searchDirectionLadder with this rung spacing (N); 0: searchDirection (bisection on [lo, max]).
  double ladder_step_N = 0;
};

/// The i-th of @p n_directions evenly spaced directions: −π + 2π i / n (rad). 0 <= i < n.
double getRegionDirection(int index, int n_directions);
/// All n: −π (inclusive) to π (exclusive), step 2π/n. @throws InputError if n_directions < 1.
std::vector<double> makeRegionDirections(int n_directions);

/// Searches each direction (searchDirection, or searchDirectionLadder when options.ladder_step_N > 0,
/// on [options.min_magnitude_N, max_magnitude_N]) and
/// assembles the region. Same function and arguments ⇒ the same region, bit for bit, whatever
/// options.run_tasks does.
/// @param n_directions  >= 1 (the area needs >= 3)
/// @throws InputError on bad arguments; what the SurvivalFunction throws propagates.
StabilityRegion computeStabilityRegion(const SurvivalFunction& survives, int n_directions, double max_magnitude_N,
                                       double resolution_N, const RegionSearchOptions& options = {});

/// Joins parts that hold disjoint sets of directions (e.g. one per MPI rank) into one region: sorted by
/// direction, evaluations summed, the area recomputed. @throws InputError if a direction occurs twice
/// or a part's vectors differ in length.
StabilityRegion mergeRegions(const std::vector<StabilityRegion>& parts);

/// Area (N²) of the polygon whose vertices are the boundary points (r_i, θ_i), in order of θ and closed
/// from the last back to the first: A = ½ Σ r_i r_{i+1} sin(θ_{i+1} − θ_i) (the shoelace formula in
/// polar form; the closing gap is θ_0 + 2π − θ_{n−1}). Exact for that polygon; it is not the area under
/// a smooth boundary curve, which it underestimates for a convex one (a circle of radius r sampled at N
/// directions gives N/2 r² sin(2π/N) < π r²). Fewer than 3 points give 0.
/// @param directions_rad  strictly increasing, spanning less than 2π
/// @param radii  same length, >= 0 (N)
/// @throws InputError on different lengths, non-increasing directions, a span >= 2π or a bad radius.
double calcRegionArea(const std::vector<double>& directions_rad, const std::vector<double>& radii);

/// Evaluations of an exhaustive grid that resolves the same region: every multiple of
/// @p resolution_N in (0, max_magnitude_N] (ceil(max/resolution) of them, the last one clipped to max)
/// in each of @p n_directions directions, for the report's comparison with bisection
/// (1 + ceil(log2(max/resolution)) per direction).
/// @throws InputError if n_directions < 1, max_magnitude_N <= 0 or resolution_N <= 0.
long long exhaustiveGridEvaluations(int n_directions, double max_magnitude_N, double resolution_N);

/// The region as columns, one row per direction: direction_deg, max_survived_N, evaluations and
/// censored (1 or 0). What writeRegionCsv writes and the validation report's region tables hold.
struct RegionColumns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  ///< one vector per name
};
/// @throws InputError if the region's vectors differ in length.
RegionColumns makeRegionColumns(const StabilityRegion& region);

/// Writes makeRegionColumns with metadata lines `# area_N2 = ...`, `# evaluations = ...`,
/// `# max_magnitude_N = ...` and `# censored_directions = ...`. Creates parent folders.
/// @throws InputError if it cannot.
void writeRegionCsv(const std::filesystem::path& path, const StabilityRegion& region);

/// {"area_N2", "evaluations", "max_magnitude_N", "censored_directions", "max_survived_N_by_direction":
/// [{"direction_deg", "max_survived_N", "evaluations", "censored"}, ...]}.
nlohmann::ordered_json regionToJson(const StabilityRegion& region);

/// Writes regionToJson to @p path (indented). Creates parent folders. @throws InputError if it cannot.
void writeRegionJson(const std::filesystem::path& path, const StabilityRegion& region);

/// A region with the name shown in a figure's legend.
struct NamedRegion {
  std::string name;  ///< legend text, e.g. "no exo", "learned controller"
  StabilityRegion region;
};

/// Polar figure of one or several regions (closed polygons), for a report Section or renderFigure:
/// 0° (forward) points up and angles grow counter-clockwise, so +90° (left) is on the left; radius in N.
/// One data block `$region_<k>` (columns direction_deg, max_survived_N, first point repeated at the end)
/// per region. @param stem  [a-z0-9_]+ @throws InputError on a bad stem, no regions or an empty one.
Figure makeStabilityRegionFigure(const std::vector<NamedRegion>& regions, const std::string& stem,
                                 const std::string& title);

/// renderFigure of makeStabilityRegionFigure into @p dir (<stem>.gp, .png, .svg). @p gnuplot: the
/// executable; "" = the one CMake found, else "gnuplot". @return "" or the error text (the script is
/// written even when gnuplot is absent).
std::string writeStabilityRegionFigure(const std::vector<NamedRegion>& regions, const std::filesystem::path& dir,
                                       const std::string& stem, const std::string& title,
                                       const std::string& gnuplot = "");

}  // namespace exoguard::validation
