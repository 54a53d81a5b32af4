#include "experiments/stability_region.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <set>
#include <system_error>
#include <tuple>

#include "validation/csv_table.h"
#include "validation/errors.h"

#ifndef EXOGUARD_GNUPLOT
#define EXOGUARD_GNUPLOT "gnuplot"
#endif

namespace exoguard::validation {

namespace {

constexpr double kTwoPi = 2 * M_PI;

double toDeg(double rad) { return rad * 180.0 / M_PI; }

void checkSearchArguments(const SurvivalFunction& survives, double direction_rad, double lo_N, double hi_N,
                          double resolution_N) {
  if (!survives) throw InputError("stability region: the survival function is empty (hint: pass a callable)");
  if (!std::isfinite(direction_rad))
    throw InputError(fmt::format("stability region: direction_rad = {}, expected a finite angle in rad", direction_rad));
  if (!std::isfinite(lo_N) || lo_N < 0)
    throw InputError(fmt::format("stability region: lowest magnitude = {} N, expected finite and >= 0 N", lo_N));
  if (!std::isfinite(hi_N) || hi_N <= lo_N)
    throw InputError(fmt::format(
        "stability region: largest magnitude = {} N, expected finite and > the lowest magnitude {} N", hi_N, lo_N));
  if (!std::isfinite(resolution_N) || resolution_N <= 0)
    throw InputError(fmt::format(
        "stability region: resolution = {} N, expected finite and > 0 N (hint: e.g. 10 N)", resolution_N));
}

void checkRegionShape(const StabilityRegion& r, const std::string& what) {
  const std::size_t n = r.directions_rad.size();
  if (r.max_survived_N.size() != n || r.evaluations_by_direction.size() != n)
    throw InputError(fmt::format(
        "{}: directions_rad has {} entries but max_survived_N has {} and evaluations_by_direction {} (expected equal)",
        what, n, r.max_survived_N.size(), r.evaluations_by_direction.size()));
}

std::string gnuplotString(const std::string& s) {  // single-quoted gnuplot string
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("''") : std::string(1, c);
  return o + "'";
}

// One direction's search in progress: every evaluation of the survival function is recorded.
struct SearchRecord {
  const SurvivalFunction& survives;
  DirectionSearch& search;
  bool operator()(double magnitude_N) const {
    const bool ok = survives(search.direction_rad, magnitude_N);
    search.queries.push_back({search.direction_rad, magnitude_N, ok});
    ++search.evaluations;
    return ok;
  }
};

// Halves the bracket [a, b] (a survived or is assumed to, b failed) until it is no wider than the
// resolution, and stores the ends as the search's result.
void bisectBracket(const SearchRecord& evaluate, double a, double b, double resolution_N) {
  while (b - a > resolution_N) {
    const double m = a + 0.5 * (b - a);
    if (!(m > a && m < b)) break;  // the bracket cannot shrink further in double precision
    if (evaluate(m))
      a = m;
    else
      b = m;
  }
  evaluate.search.max_survived_N = a;
  evaluate.search.min_failed_N = b;
}

}  // namespace

DirectionSearch searchDirection(const SurvivalFunction& survives, double direction_rad, double lo_N, double hi_N,
                                double resolution_N, LowerBound lower_bound) {
  checkSearchArguments(survives, direction_rad, lo_N, hi_N, resolution_N);
  DirectionSearch s;
  s.direction_rad = direction_rad;
  const SearchRecord evaluate{survives, s};
  if (lower_bound == LowerBound::Checked && !evaluate(lo_N)) {
    s.max_survived_N = 0;  // nothing in [lo, hi] is known to survive
    s.min_failed_N = lo_N;
    return s;
  }
  if (evaluate(hi_N)) {
    s.max_survived_N = hi_N;
    s.min_failed_N = std::numeric_limits<double>::infinity();
    return s;
  }
  bisectBracket(evaluate, lo_N, hi_N, resolution_N);
  return s;
}

DirectionSearch searchDirectionLadder(const SurvivalFunction& survives, double direction_rad, double lo_N, double hi_N,
                                      double step_N, double resolution_N, LowerBound lower_bound) {
  checkSearchArguments(survives, direction_rad, lo_N, hi_N, resolution_N);
  if (!(std::isfinite(step_N) && step_N > 0))
    throw InputError(fmt::format("stability region: ladder step = {} N, expected a finite value > 0 N", step_N));
  DirectionSearch s;
  s.direction_rad = direction_rad;
  const SearchRecord evaluate{survives, s};
  if (lower_bound == LowerBound::Checked && !evaluate(lo_N)) {
    s.max_survived_N = 0;
    s.min_failed_N = lo_N;
    return s;
  }
  // Up the ladder: a is the last rung survived (or lo), the loop ends at the first failed one.
  double a = lo_N;
  for (long long k = 1;; ++k) {
    const double rung = std::min(lo_N + static_cast<double>(k) * step_N, hi_N);
    if (!evaluate(rung)) {
      bisectBracket(evaluate, a, rung, resolution_N);
      return s;
    }
    a = rung;
    if (rung >= hi_N) {
      s.max_survived_N = hi_N;
      s.min_failed_N = std::numeric_limits<double>::infinity();
      return s;
    }
  }
}

double findMaxSurvivedMagnitude(const SurvivalFunction& survives, double direction_rad, double lo_N, double hi_N,
                                double resolution_N, int* evaluations, LowerBound lower_bound) {
  const DirectionSearch s = searchDirection(survives, direction_rad, lo_N, hi_N, resolution_N, lower_bound);
  if (evaluations) *evaluations += s.evaluations;
  return s.max_survived_N;
}

double getRegionDirection(int index, int n_directions) {
  if (n_directions < 1 || index < 0 || index >= n_directions)
    throw InputError(fmt::format("stability region: direction index {} of {} directions, expected 0 <= index < n "
                                 "and n >= 1",
                                 index, n_directions));
  return -M_PI + kTwoPi * static_cast<double>(index) / static_cast<double>(n_directions);
}

std::vector<double> makeRegionDirections(int n_directions) {
  if (n_directions < 1)
    throw InputError(fmt::format("stability region: n_directions = {}, expected >= 1 (hint: 36 gives 10 deg steps)",
                                 n_directions));
  std::vector<double> d(static_cast<std::size_t>(n_directions));
  for (int i = 0; i < n_directions; ++i) d[static_cast<std::size_t>(i)] = getRegionDirection(i, n_directions);
  return d;
}

StabilityRegion computeStabilityRegion(const SurvivalFunction& survives, int n_directions, double max_magnitude_N,
                                       double resolution_N, const RegionSearchOptions& options) {
  const std::vector<double> all = makeRegionDirections(n_directions);
  // Checked once here, so that a bad argument is reported before any simulation runs.
  checkSearchArguments(survives, 0.0, options.min_magnitude_N, max_magnitude_N, resolution_N);
  if (!(std::isfinite(options.ladder_step_N) && options.ladder_step_N >= 0))
    throw InputError(fmt::format("stability region: ladder_step_N = {} N, expected 0 (bisection) or a finite value > 0 N",
                                 options.ladder_step_N));
  std::vector<int> indices = options.direction_indices;
  if (indices.empty()) {
    indices.resize(all.size());
    std::iota(indices.begin(), indices.end(), 0);
  }
  std::set<int> seen;
  for (int i : indices) {
    if (i < 0 || i >= n_directions)
      throw InputError(fmt::format("stability region: direction_indices holds {}, expected 0 <= index < {}", i,
                                   n_directions));
    if (!seen.insert(i).second)
      throw InputError(fmt::format("stability region: direction_indices holds {} twice, expected each at most once", i));
  }
  std::sort(indices.begin(), indices.end());

  std::vector<DirectionSearch> results(indices.size());
  std::vector<char> done(indices.size(), 0);
  std::vector<std::function<void()>> tasks;
  tasks.reserve(indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const double direction = all[static_cast<std::size_t>(indices[k])];
    tasks.emplace_back([&, k, direction] {
      results[k] = options.ladder_step_N > 0
                       ? searchDirectionLadder(survives, direction, options.min_magnitude_N, max_magnitude_N,
                                               options.ladder_step_N, resolution_N, options.lower_bound)
                       : searchDirection(survives, direction, options.min_magnitude_N, max_magnitude_N, resolution_N,
                                         options.lower_bound);
      done[k] = 1;
    });
  }
  if (options.run_tasks)
    options.run_tasks(tasks);
  else
    for (auto& t : tasks) t();
  for (std::size_t k = 0; k < done.size(); ++k)
    if (!done[k])
      throw InputError(fmt::format("stability region: run_tasks returned before the task of direction index {} ran "
                                   "(hint: the runner must run every task and wait for them)",
                                   indices[k]));

  StabilityRegion r;
  for (const auto& s : results) {
    r.directions_rad.push_back(s.direction_rad);
    r.max_survived_N.push_back(s.max_survived_N);
    r.evaluations_by_direction.push_back(s.evaluations);
    r.evaluations += s.evaluations;
  }
  r.max_magnitude_N = max_magnitude_N;
  r.area_N2 = calcRegionArea(r.directions_rad, r.max_survived_N);
  return r;
}

int StabilityRegion::countCensoredDirections() const {
  int n = 0;
  for (std::size_t i = 0; i < max_survived_N.size(); ++i) n += isCensored(i) ? 1 : 0;
  return n;
}

StabilityRegion mergeRegions(const std::vector<StabilityRegion>& parts) {
  std::vector<std::tuple<double, double, int>> rows;
  StabilityRegion r;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    checkRegionShape(parts[p], fmt::format("mergeRegions: part {}", p));
    if (p > 0 && parts[p].max_magnitude_N != parts[0].max_magnitude_N)
      throw InputError(fmt::format("mergeRegions: part {} was searched up to {} N but part 0 up to {} N, expected the "
                                   "same max_magnitude_N",
                                   p, parts[p].max_magnitude_N, parts[0].max_magnitude_N));
    r.max_magnitude_N = parts[p].max_magnitude_N;
    for (std::size_t i = 0; i < parts[p].directions_rad.size(); ++i)
      rows.emplace_back(parts[p].directions_rad[i], parts[p].max_survived_N[i], parts[p].evaluations_by_direction[i]);
  }
  std::sort(rows.begin(), rows.end());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& [d, m, e] = rows[i];
    if (i > 0 && d == std::get<0>(rows[i - 1]))
      throw InputError(fmt::format("mergeRegions: direction {} deg occurs in more than one part (expected disjoint "
                                   "parts, hint: give each rank different direction_indices)",
                                   toDeg(d)));
    r.directions_rad.push_back(d);
    r.max_survived_N.push_back(m);
    r.evaluations_by_direction.push_back(e);
    r.evaluations += e;
  }
  r.area_N2 = calcRegionArea(r.directions_rad, r.max_survived_N);
  return r;
}

double calcRegionArea(const std::vector<double>& directions_rad, const std::vector<double>& radii) {
  const std::size_t n = directions_rad.size();
  if (radii.size() != n)
    throw InputError(fmt::format("calcRegionArea: {} directions but {} radii, expected equal lengths", n, radii.size()));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(directions_rad[i]))
      throw InputError(fmt::format("calcRegionArea: direction {} is {}, expected finite (rad)", i, directions_rad[i]));
    if (!std::isfinite(radii[i]) || radii[i] < 0)
      throw InputError(fmt::format("calcRegionArea: radius {} is {} N, expected finite and >= 0 N", i, radii[i]));
    if (i > 0 && !(directions_rad[i] > directions_rad[i - 1]))
      throw InputError(fmt::format("calcRegionArea: direction {} ({} rad) is not greater than direction {} ({} rad), "
                                   "expected strictly increasing directions",
                                   i, directions_rad[i], i - 1, directions_rad[i - 1]));
  }
  if (n > 0 && !(directions_rad[n - 1] - directions_rad[0] < kTwoPi))
    throw InputError(fmt::format("calcRegionArea: directions span {} rad, expected less than 2*pi (one turn)",
                                 directions_rad[n - 1] - directions_rad[0]));
  if (n < 3) return 0.0;
  double twice_area = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const double gap = j == 0 ? directions_rad[0] + kTwoPi - directions_rad[i] : directions_rad[j] - directions_rad[i];
    twice_area += radii[i] * radii[j] * std::sin(gap);
  }
  return 0.5 * twice_area;
}

long long exhaustiveGridEvaluations(int n_directions, double max_magnitude_N, double resolution_N) {
  if (n_directions < 1)
    throw InputError(fmt::format("exhaustiveGridEvaluations: n_directions = {}, expected >= 1", n_directions));
  if (!std::isfinite(max_magnitude_N) || max_magnitude_N <= 0)
    throw InputError(fmt::format("exhaustiveGridEvaluations: max magnitude = {} N, expected finite and > 0 N",
                                 max_magnitude_N));
  if (!std::isfinite(resolution_N) || resolution_N <= 0)
    throw InputError(
        fmt::format("exhaustiveGridEvaluations: resolution = {} N, expected finite and > 0 N", resolution_N));
  const double q = max_magnitude_N / resolution_N;
  // Tolerate the rounding of e.g. 0.3 / 0.1 = 2.9999999999999996 or 0.7 / 0.1 = 7.000000000000001.
  const double levels = std::max(1.0, std::ceil(q * (1 - 1e-12)));
  return static_cast<long long>(n_directions) * static_cast<long long>(levels);
}

RegionColumns makeRegionColumns(const StabilityRegion& region) {
  checkRegionShape(region, "makeRegionColumns");
  RegionColumns c;
  c.names = {"direction_deg", "max_survived_N", "evaluations", "censored"};
  c.values.resize(c.names.size());
  for (std::size_t i = 0; i < region.directions_rad.size(); ++i) {
    c.values[0].push_back(toDeg(region.directions_rad[i]));
    c.values[1].push_back(region.max_survived_N[i]);
    c.values[2].push_back(region.evaluations_by_direction[i]);
    c.values[3].push_back(region.isCensored(i) ? 1 : 0);
  }
  return c;
}

void writeRegionCsv(const std::filesystem::path& path, const StabilityRegion& region) {
  checkRegionShape(region, "writeRegionCsv " + path.string());
  const RegionColumns c = makeRegionColumns(region);
  writeCsv(path, c.names, c.values,
           {{"area_N2", fmt::format("{:.10g}", region.area_N2)}, {"evaluations", std::to_string(region.evaluations)},
            {"max_magnitude_N", fmt::format("{:.10g}", region.max_magnitude_N)},
            {"censored_directions", std::to_string(region.countCensoredDirections())}});
}

nlohmann::ordered_json regionToJson(const StabilityRegion& region) {
  checkRegionShape(region, "regionToJson");
  nlohmann::ordered_json j;
  j["area_N2"] = region.area_N2;
  j["evaluations"] = region.evaluations;
  j["max_magnitude_N"] = region.max_magnitude_N;
  j["censored_directions"] = region.countCensoredDirections();
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < region.directions_rad.size(); ++i) {
    nlohmann::ordered_json row;
    row["direction_deg"] = toDeg(region.directions_rad[i]);
    row["max_survived_N"] = region.max_survived_N[i];
    row["evaluations"] = region.evaluations_by_direction[i];
    row["censored"] = region.isCensored(i);
    rows.push_back(row);
  }
  j["max_survived_N_by_direction"] = rows;
  return j;
}

void writeRegionJson(const std::filesystem::path& path, const StabilityRegion& region) {
  const nlohmann::ordered_json j = regionToJson(region);
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  std::ofstream f(path);
  if (!f) throw InputError(fmt::format("writeRegionJson: cannot write {}", path.string()));
  f << j.dump(2) << '\n';
  if (!f) throw InputError(fmt::format("writeRegionJson: writing {} failed", path.string()));
}

Figure makeStabilityRegionFigure(const std::vector<NamedRegion>& regions, const std::string& stem,
                                 const std::string& title) {
  if (stem.empty() || !std::all_of(stem.begin(), stem.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
      }))
    throw InputError(fmt::format("makeStabilityRegionFigure: stem '{}', expected [a-z0-9_]+", stem));
  if (regions.empty()) throw InputError("makeStabilityRegionFigure: no regions to draw (expected at least one)");
  Figure f;
  f.stem = stem;
  f.title = title;
  f.caption =
      "Largest push magnitude survived per direction (radius, N); 0 deg is forward (up), +90 deg the person's left, "
      "-90 deg the right. Each polygon joins the searched directions.";
  double r_max = 0;
  std::string plot = "plot ";
  for (std::size_t k = 0; k < regions.size(); ++k) {
    const StabilityRegion& r = regions[k].region;
    checkRegionShape(r, fmt::format("makeStabilityRegionFigure: region '{}'", regions[k].name));
    if (r.directions_rad.empty())
      throw InputError(fmt::format("makeStabilityRegionFigure: region '{}' has no directions", regions[k].name));
    DataBlock b;
    b.name = fmt::format("region_{}", k);
    b.columns = {"direction_deg", "max_survived_N"};
    b.values.resize(2);
    for (std::size_t i = 0; i <= r.directions_rad.size(); ++i) {  // closed: the first point again
      const std::size_t j = i % r.directions_rad.size();
      b.values[0].push_back(toDeg(r.directions_rad[j]));
      b.values[1].push_back(r.max_survived_N[j]);
      r_max = std::max(r_max, r.max_survived_N[j]);
    }
    f.data.push_back(b);
    plot += fmt::format("{}${} using 1:2 with linespoints ls {} title {} noenhanced", k ? ", " : "", b.name,
                        static_cast<int>(k % 6) + 1, gnuplotString(regions[k].name));
  }
  // 3 to 5 circles at a round step (1, 2, 2.5, 5 x 10^k); the outermost (the polar border) is the
  // smallest such radius beyond the largest one drawn.
  const double want = r_max > 0 ? 1.02 * r_max : 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(want / 5)));
  double step = 0, r_top = std::numeric_limits<double>::infinity();
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0, 20.0})
    for (int circles = 3; circles <= 5; ++circles)
      if (circles * m * decade >= want && circles * m * decade < r_top) {
        r_top = circles * m * decade;
        step = m * decade;
      }
  EXOGUARD_VALIDATION_DEMAND(step > 0 && std::isfinite(r_top));
  f.gnuplot =
      "set style line 1 lw 2 pt 7 ps 0.6 lc rgb '#1f4e9c'\n"
      "set style line 2 lw 2 pt 5 ps 0.6 lc rgb '#c0392b'\n"
      "set style line 3 lw 2 pt 9 ps 0.6 lc rgb '#e67e22'\n"
      "set style line 4 lw 2 pt 11 ps 0.6 lc rgb '#27ae60'\n"
      "set style line 5 lw 2 pt 13 ps 0.6 lc rgb '#8e44ad'\n"
      "set style line 6 lw 2 pt 3 ps 0.6 lc rgb '#7f8c8d'\n"
      "set polar\nset angles degrees\n"
      "set theta top counterclockwise\n"  // 0 deg (forward) up, +90 deg (left) on the left
      "set border 0 polar\nunset xtics\nunset ytics\nset size square\n"
      "unset grid\nset grid polar 30 lt 1 lc rgb '#cccccc'\n" +
      fmt::format("set rrange [0:{0:.6g}]\nset rtics 0,{1:.6g},{0:.6g} format '%g'\nset rlabel 'N'\n", r_top, step) +
      "set ttics ('0 fwd' 0, '30' 30, '60' 60, '+90 left' 90, '120' 120, '150' 150, '180 back' 180, "
      "'-150' 210, '-120' 240, '-90 right' 270, '-60' 300, '-30' 330)\n" +
      plot;
  return f;
}

std::string writeStabilityRegionFigure(const std::vector<NamedRegion>& regions, const std::filesystem::path& dir,
                                       const std::string& stem, const std::string& title, const std::string& gnuplot) {
  const Figure f = makeStabilityRegionFigure(regions, stem, title);
  return renderFigure(f, dir, gnuplot.empty() ? std::string(EXOGUARD_GNUPLOT) : gnuplot);
}

}  // namespace exoguard::validation
