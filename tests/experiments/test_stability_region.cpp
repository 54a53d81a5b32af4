// Unit tests of the stability-region search (validation/stability_region.h) on synthetic survival
// functions with known thresholds (survive iff |F| < 300 + 200 cos θ N): the bisection's result and its
// number of evaluations against the closed forms, polygon areas against exact ones (regular N-gon
// N/2 r² sin(2π/N), a square, an off-centre rectangle and circle against a Cartesian shoelace),
// determinism (twice, reordered, threaded, split and merged), the CSV/JSON fields by name and the figure.
// The ladder search's first failure on a survival function that is not monotone.
// Does not prove: anything about a simulated walker.
#define BOOST_TEST_MODULE experiments_stability_region
#include <boost/test/unit_test.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "tests/validation/test_paths.h"
#include "validation/csv_table.h"
#include "validation/errors.h"
#include "experiments/stability_region.h"

namespace ev = exoguard::validation;
namespace tt = boost::test_tools;

namespace {

double threshold_N(double direction_rad) { return 300.0 + 200.0 * std::cos(direction_rad); }

bool survivesSynthetic(double direction_rad, double magnitude_N) { return magnitude_N < threshold_N(direction_rad); }

template <class F>
void checkInputError(F&& f, const std::string& expected_substring) {
  try {
    f();
    BOOST_ERROR("no InputError; expected one containing '" << expected_substring << "'");
  } catch (const ev::InputError& e) {
    BOOST_TEST(std::string(e.what()).find(expected_substring) != std::string::npos,
               "message '" << e.what() << "' lacks '" << expected_substring << "'");
  }
}

int expectedBisectionEvaluations(double range_N, double resolution_N) {
  return 1 + static_cast<int>(std::ceil(std::log2(range_N / resolution_N)));
}

std::string readText(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void checkIdentical(const ev::StabilityRegion& a, const ev::StabilityRegion& b) {
  BOOST_TEST(a.directions_rad == b.directions_rad);  // bit for bit
  BOOST_TEST(a.max_survived_N == b.max_survived_N);
  BOOST_TEST(a.evaluations_by_direction == b.evaluations_by_direction);
  BOOST_TEST(a.evaluations == b.evaluations);
  BOOST_TEST(a.area_N2 == b.area_N2);
}

/// Cartesian shoelace area of the points (r_i cos θ_i, r_i sin θ_i), the other algorithm.
double shoelaceArea(const std::vector<double>& th, const std::vector<double>& r) {
  double s = 0;
  const std::size_t n = th.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    s += r[i] * std::cos(th[i]) * r[j] * std::sin(th[j]) - r[j] * std::cos(th[j]) * r[i] * std::sin(th[i]);
  }
  return 0.5 * s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(bisection_finds_a_known_threshold_within_the_resolution) {
  const double resolution = 10.0;
  for (double deg : {-180.0, -135.0, -90.0, -37.0, 0.0, 12.5, 90.0, 179.0}) {
    const double th = deg * M_PI / 180.0;
    const ev::DirectionSearch s = ev::searchDirection(survivesSynthetic, th, 0.0, 1000.0, resolution);
    const double t = threshold_N(th);
    BOOST_TEST_CONTEXT("direction " << deg << " deg, threshold " << t << " N") {
      BOOST_TEST(s.max_survived_N < t);
      BOOST_TEST(t - s.max_survived_N <= resolution);
      BOOST_TEST(s.min_failed_N >= t);
      BOOST_TEST(s.min_failed_N - s.max_survived_N <= resolution);
      BOOST_TEST(s.evaluations == expectedBisectionEvaluations(1000.0, resolution));  // 1 + ceil(log2 100) = 8
      BOOST_TEST(s.queries.size() == static_cast<std::size_t>(s.evaluations));
      // The result is a magnitude that was seen to survive (lo = 0 is assumed, not evaluated).
      bool seen = s.max_survived_N == 0.0;
      for (const auto& q : s.queries) {
        BOOST_TEST(q.direction_rad == th);
        BOOST_TEST(q.magnitude_N != 0.0);
        BOOST_TEST(q.survived == survivesSynthetic(th, q.magnitude_N));
        if (q.survived) BOOST_TEST(q.magnitude_N <= s.max_survived_N);
        if (!q.survived) BOOST_TEST(q.magnitude_N >= s.min_failed_N);
        if (q.survived && q.magnitude_N == s.max_survived_N) seen = true;
      }
      BOOST_TEST(seen);
    }
  }
}

BOOST_AUTO_TEST_CASE(ladder_finds_the_first_failure_and_its_cost) {
  // Monotone survival: the same threshold within the resolution, at ceil(t / step) rungs plus the
  // bisection of one step (250 N down to <= 10 N: 5 halvings).
  for (double deg : {-180.0, -90.0, 0.0, 37.0, 179.0}) {
    const double th = deg * M_PI / 180.0;
    const double t = threshold_N(th);
    const ev::DirectionSearch s = ev::searchDirectionLadder(survivesSynthetic, th, 0.0, 5000.0, 250.0, 10.0);
    BOOST_TEST_CONTEXT("direction " << deg << " deg, threshold " << t << " N") {
      BOOST_TEST(s.max_survived_N < t);
      BOOST_TEST(t - s.max_survived_N <= 10.0);
      BOOST_TEST(s.min_failed_N >= t);
      BOOST_TEST(s.evaluations == static_cast<int>(std::ceil(t / 250.0)) + 5);
      BOOST_TEST(s.queries.size() == static_cast<std::size_t>(s.evaluations));
      // Every magnitude tried below the result survived.
      for (const auto& q : s.queries)
        if (q.magnitude_N <= s.max_survived_N) BOOST_TEST(q.survived);
    }
  }
  // Not monotone: falls in [400, 600) N, survives again from 600 N to 1400 N. Bisection on [0, 2000]
  // probes 1000 N (survived) and returns 1400 N -ish; the ladder finds the first failure at 400 N, and
  // its result does not depend on the limit.
  const auto island = [](double, double f) { return f < 400.0 || (f >= 600.0 && f < 1400.0); };
  const ev::DirectionSearch bis = ev::searchDirection(island, 0.0, 0.0, 2000.0, 10.0);
  BOOST_TEST(bis.max_survived_N > 1000.0);
  for (double hi : {2000.0, 3000.0, 5000.0}) {
    const ev::DirectionSearch lad = ev::searchDirectionLadder(island, 0.0, 0.0, hi, 250.0, 10.0);
    BOOST_TEST(lad.max_survived_N < 400.0);
    BOOST_TEST(400.0 - lad.max_survived_N <= 10.0);
    BOOST_TEST(lad.min_failed_N >= 400.0);
  }
  // A failing interval narrower than the step between two rungs is stepped over (documented).
  const auto narrow = [](double, double f) { return f < 260.0 || f >= 490.0; };
  BOOST_TEST(ev::searchDirectionLadder(narrow, 0.0, 0.0, 1000.0, 250.0, 10.0).max_survived_N == 1000.0);
  // Survives every rung: hi, censored; the last rung is clipped to hi.
  const ev::DirectionSearch all = ev::searchDirectionLadder([](double, double) { return true; }, 0.0, 0.0, 900.0, 250.0, 10.0);
  BOOST_TEST(all.max_survived_N == 900.0);
  BOOST_TEST(all.evaluations == 4);  // 250, 500, 750, 900
  BOOST_TEST(all.queries.back().magnitude_N == 900.0);
  BOOST_TEST(std::isinf(all.min_failed_N));
  // Falls at the first rung: bisection of [0, step].
  const ev::DirectionSearch none = ev::searchDirectionLadder([](double, double f) { return f < 55.0; }, 0.0, 0.0, 900.0, 250.0, 10.0);
  BOOST_TEST(none.max_survived_N < 55.0);
  BOOST_TEST(55.0 - none.max_survived_N <= 10.0);
  // Checked lower bound that fails: 0 N after one evaluation.
  const ev::DirectionSearch lo =
      ev::searchDirectionLadder([](double, double) { return false; }, 0.0, 100.0, 900.0, 250.0, 10.0, ev::LowerBound::Checked);
  BOOST_TEST(lo.max_survived_N == 0.0);
  BOOST_TEST(lo.evaluations == 1);
  checkInputError([] { ev::searchDirectionLadder(survivesSynthetic, 0.0, 0.0, 900.0, 0.0, 10.0); }, "ladder step = 0");
  checkInputError([] { ev::searchDirectionLadder(survivesSynthetic, 0.0, 0.0, 900.0, -5.0, 10.0); }, "ladder step = -5");
  // The region search uses it when asked, and its regions are as deterministic.
  ev::RegionSearchOptions o;
  o.ladder_step_N = 250.0;
  const ev::StabilityRegion a = ev::computeStabilityRegion(island, 12, 5000.0, 10.0, o);
  checkIdentical(a, ev::computeStabilityRegion(island, 12, 5000.0, 10.0, o));
  for (double r : a.max_survived_N) BOOST_TEST(r < 400.0);
  o.ladder_step_N = -1;
  checkInputError([&] { ev::computeStabilityRegion(island, 12, 5000.0, 10.0, o); }, "ladder_step_N = -1");
}

BOOST_AUTO_TEST_CASE(evaluations_grow_as_log2_of_range_over_resolution) {
  for (double res : {100.0, 10.0, 3.0, 1.0, 0.01}) {
    int evaluations = 0;
    const double r = ev::findMaxSurvivedMagnitude(survivesSynthetic, 0.3, 0.0, 1000.0, res, &evaluations);
    BOOST_TEST_CONTEXT("resolution " << res << " N") {
      BOOST_TEST(evaluations == expectedBisectionEvaluations(1000.0, res));
      BOOST_TEST(threshold_N(0.3) - r <= res);
      BOOST_TEST(r < threshold_N(0.3));
    }
  }
  // The counter accumulates.
  int total = 5;
  ev::findMaxSurvivedMagnitude(survivesSynthetic, 0.0, 0.0, 1000.0, 10.0, &total);
  BOOST_TEST(total == 5 + 8);
  // An exhaustive grid at the same resolution costs ceil(range/resolution) per direction.
  BOOST_TEST(ev::exhaustiveGridEvaluations(36, 1000.0, 10.0) == 3600);
  BOOST_TEST(ev::exhaustiveGridEvaluations(2, 1005.0, 10.0) == 2 * 101);
  BOOST_TEST(ev::exhaustiveGridEvaluations(1, 0.3, 0.1) == 3);
  BOOST_TEST(ev::exhaustiveGridEvaluations(1, 0.7, 0.1) == 7);
  BOOST_TEST(ev::exhaustiveGridEvaluations(1, 5.0, 10.0) == 1);
}

BOOST_AUTO_TEST_CASE(the_ends_of_the_interval) {
  // Survives everything: hi after one evaluation.
  const ev::DirectionSearch all = ev::searchDirection([](double, double) { return true; }, 0.0, 0.0, 800.0, 10.0);
  BOOST_TEST(all.max_survived_N == 800.0);
  BOOST_TEST(all.evaluations == 1);
  BOOST_TEST(std::isinf(all.min_failed_N));
  // Falls unpushed: with the lower bound checked, 0 N after one evaluation (at lo).
  const auto never = [](double, double) { return false; };
  const ev::DirectionSearch chk = ev::searchDirection(never, 0.0, 50.0, 800.0, 10.0, ev::LowerBound::Checked);
  BOOST_TEST(chk.max_survived_N == 0.0);
  BOOST_TEST(chk.min_failed_N == 50.0);
  BOOST_TEST(chk.evaluations == 1);
  BOOST_TEST(chk.queries.at(0).magnitude_N == 50.0);
  // Assumed: lo is never evaluated and is the answer (the largest magnitude taken to survive).
  const ev::DirectionSearch asm_ = ev::searchDirection(never, 0.0, 50.0, 800.0, 10.0, ev::LowerBound::Assumed);
  BOOST_TEST(asm_.max_survived_N == 50.0);
  BOOST_TEST(asm_.min_failed_N - 50.0 <= 10.0);
  for (const auto& q : asm_.queries) BOOST_TEST(q.magnitude_N != 50.0);
  // Checked and surviving at lo costs exactly one more evaluation than Assumed.
  const ev::DirectionSearch c2 = ev::searchDirection(survivesSynthetic, 0.0, 0.0, 1000.0, 10.0, ev::LowerBound::Checked);
  BOOST_TEST(c2.evaluations == 9);
  BOOST_TEST(c2.max_survived_N == ev::findMaxSurvivedMagnitude(survivesSynthetic, 0.0, 0.0, 1000.0, 10.0));
}

BOOST_AUTO_TEST_CASE(region_directions_thresholds_and_cost) {
  const int n = 36;
  const ev::StabilityRegion r = ev::computeStabilityRegion(survivesSynthetic, n, 1000.0, 10.0);
  BOOST_TEST(r.directions_rad.size() == static_cast<std::size_t>(n));
  BOOST_TEST(r.directions_rad.front() == -M_PI);
  BOOST_TEST(r.directions_rad.back() < M_PI);
  BOOST_TEST(r.directions_rad.back() == M_PI - 2 * M_PI / n, tt::tolerance(1e-12));
  for (int i = 0; i < n; ++i) {
    BOOST_TEST(r.directions_rad[i] == ev::getRegionDirection(i, n));
    const double t = threshold_N(r.directions_rad[i]);
    BOOST_TEST(r.max_survived_N[i] < t);
    BOOST_TEST(t - r.max_survived_N[i] <= 10.0);
    BOOST_TEST(r.evaluations_by_direction[i] == 8);
  }
  BOOST_TEST(r.evaluations == n * 8);
  BOOST_TEST(r.evaluations < ev::exhaustiveGridEvaluations(n, 1000.0, 10.0) / 10);
  // Radii within [t - res, t) bracket the area between the polygons of those radii (all gaps < π).
  std::vector<double> hi_r, lo_r;
  for (double th : r.directions_rad) {
    hi_r.push_back(threshold_N(th));
    lo_r.push_back(threshold_N(th) - 10.0);
  }
  BOOST_TEST(r.area_N2 < ev::calcRegionArea(r.directions_rad, hi_r));
  BOOST_TEST(r.area_N2 >= ev::calcRegionArea(r.directions_rad, lo_r));
  BOOST_TEST(r.area_N2 == ev::calcRegionArea(r.directions_rad, r.max_survived_N));
}

BOOST_AUTO_TEST_CASE(region_is_identical_twice_reordered_threaded_and_merged) {
  const int n = 24;
  const ev::StabilityRegion a = ev::computeStabilityRegion(survivesSynthetic, n, 1000.0, 5.0);
  checkIdentical(a, ev::computeStabilityRegion(survivesSynthetic, n, 1000.0, 5.0));

  ev::RegionSearchOptions reversed;
  int ran = 0;
  reversed.run_tasks = [&](std::vector<std::function<void()>>& tasks) {
    for (auto it = tasks.rbegin(); it != tasks.rend(); ++it) { (*it)(); ++ran; }
  };
  checkIdentical(a, ev::computeStabilityRegion(survivesSynthetic, n, 1000.0, 5.0, reversed));
  BOOST_TEST(ran == n);

  ev::RegionSearchOptions threaded;
  threaded.run_tasks = [](std::vector<std::function<void()>>& tasks) {
    std::thread other([&] { for (std::size_t k = 1; k < tasks.size(); k += 2) tasks[k](); });
    for (std::size_t k = 0; k < tasks.size(); k += 2) tasks[k]();
    other.join();
  };
  checkIdentical(a, ev::computeStabilityRegion(survivesSynthetic, n, 1000.0, 5.0, threaded));

  // Two "ranks": odd and even indices (given out of order), merged in either order.
  ev::RegionSearchOptions even, odd;
  for (int i = 0; i < n; ++i) (i % 2 ? odd : even).direction_indices.push_back(n - 1 - i);
  const ev::StabilityRegion pe = ev::computeStabilityRegion(survivesSynthetic, n, 1000.0, 5.0, even);
  const ev::StabilityRegion po = ev::computeStabilityRegion(survivesSynthetic, n, 1000.0, 5.0, odd);
  BOOST_TEST(pe.directions_rad.size() == static_cast<std::size_t>(n / 2));
  BOOST_TEST(std::is_sorted(pe.directions_rad.begin(), pe.directions_rad.end()));
  checkIdentical(a, ev::mergeRegions({pe, po}));
  checkIdentical(a, ev::mergeRegions({po, pe}));
  checkInputError([&] { ev::mergeRegions({pe, po, pe}); }, "occurs in more than one part");
  ev::StabilityRegion bad = pe;
  bad.evaluations_by_direction.pop_back();
  checkInputError([&] { ev::mergeRegions({bad}); }, "evaluations_by_direction");
}

// The synthetic thresholds run from 100 N (backward) to 500 N (forward): searched up to 410 N, the
// directions within 56 deg of forward (threshold > 410 N) survive the largest push and are censored
// (410 rather than 400 N, which +-60 deg would meet in a floating-point tie).
BOOST_AUTO_TEST_CASE(directions_that_survive_the_largest_push_are_censored) {
  const int n = 12;  // -180, -150, ..., 150 deg
  const ev::StabilityRegion r = ev::computeStabilityRegion(survivesSynthetic, n, 410.0, 5.0);
  BOOST_TEST(r.max_magnitude_N == 410.0);
  int expected = 0;
  for (int i = 0; i < n; ++i) {
    const bool beyond = threshold_N(r.directions_rad[i]) > 410.0;  // cos > 0.55: |theta| < 56.6 deg
    expected += beyond ? 1 : 0;
    BOOST_TEST(r.isCensored(i) == beyond, "direction " << i);
    if (!beyond) BOOST_TEST(r.max_survived_N[i] < 410.0);
  }
  BOOST_TEST(expected == 3);  // -30, 0, 30 deg
  BOOST_TEST(r.countCensoredDirections() == expected);
  BOOST_TEST(ev::computeStabilityRegion(survivesSynthetic, n, 1000.0, 5.0).countCensoredDirections() == 0);

  // Carried through a merge, the CSV and the JSON; parts searched to different limits do not merge.
  ev::RegionSearchOptions even, odd;
  for (int i = 0; i < n; ++i) (i % 2 ? odd : even).direction_indices.push_back(i);
  const ev::StabilityRegion merged = ev::mergeRegions({ev::computeStabilityRegion(survivesSynthetic, n, 410.0, 5.0, even),
                                                       ev::computeStabilityRegion(survivesSynthetic, n, 410.0, 5.0, odd)});
  BOOST_TEST(merged.countCensoredDirections() == expected);
  checkInputError([&] {
    ev::mergeRegions({ev::computeStabilityRegion(survivesSynthetic, n, 410.0, 5.0, even),
                      ev::computeStabilityRegion(survivesSynthetic, n, 500.0, 5.0, odd)});
  }, "max_magnitude_N");
  const auto csv = exoguard::validation::test::scratchPath("region/censored.csv");
  ev::writeRegionCsv(csv, r);
  const ev::CsvTable t = ev::CsvTable::read(csv);
  for (int i = 0; i < n; ++i) BOOST_TEST(t.getColumn("censored")[i] == (r.isCensored(i) ? 1.0 : 0.0));
  BOOST_TEST(std::stoi(t.getMetadata().at("censored_directions")) == expected);
  const nlohmann::json j = ev::regionToJson(r);
  BOOST_TEST(j.at("censored_directions").get<int>() == expected);
  BOOST_TEST(j.at("max_magnitude_N").get<double>() == 410.0);
  for (int i = 0; i < n; ++i) BOOST_TEST(j.at("max_survived_N_by_direction")[i].at("censored").get<bool>() == r.isCensored(i));
}

BOOST_AUTO_TEST_CASE(area_of_a_regular_polygon_and_its_limit) {
  const double r = 350.0;
  for (int n : {3, 4, 7, 36, 360, 3600}) {
    const std::vector<double> th = ev::makeRegionDirections(n);
    const std::vector<double> radii(th.size(), r);
    const double exact = 0.5 * n * r * r * std::sin(2 * M_PI / n);
    BOOST_TEST_CONTEXT(n << "-gon") {
      BOOST_TEST(ev::calcRegionArea(th, radii) == exact, tt::tolerance(1e-12));
      // Below the circle by ≈ π r² (2π²/3n²).
      const double rel_deficit = 1 - ev::calcRegionArea(th, radii) / (M_PI * r * r);
      BOOST_TEST(rel_deficit > 0);
      BOOST_TEST(rel_deficit < 2 * M_PI * M_PI / (3.0 * n * n) * 1.0001);
    }
  }
  BOOST_TEST(ev::calcRegionArea(ev::makeRegionDirections(4), {1, 1, 1, 1}) == 2.0, tt::tolerance(1e-14));
  BOOST_TEST(ev::calcRegionArea({0.1, 0.2}, {5, 7}) == 0.0);
  BOOST_TEST(ev::calcRegionArea({}, {}) == 0.0);
}

BOOST_AUTO_TEST_CASE(area_of_a_square_centred_on_the_origin) {
  const double a = 120.0;  // half side
  for (int n : {8, 16, 40}) {  // multiples of 8: the corners (±45°, ±135°) are sampled, the rest lie on edges
    const std::vector<double> th = ev::makeRegionDirections(n);
    std::vector<double> radii;
    for (double t : th) radii.push_back(a / std::max(std::abs(std::cos(t)), std::abs(std::sin(t))));
    BOOST_TEST(ev::calcRegionArea(th, radii) == 4 * a * a, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(area_of_off_centre_shapes) {
  // Rectangle x in [-100, 300] N (forward), y in [-50, 150] N (left): its corners plus seeded random
  // directions, not evenly spaced. The polygon through them is the rectangle: area 400 * 200.
  const auto rect = [](double t) {
    const double c = std::cos(t), s = std::sin(t);
    const double tx = c > 0 ? 300 / c : c < 0 ? -100 / c : INFINITY;
    const double ty = s > 0 ? 150 / s : s < 0 ? -50 / s : INFINITY;
    return std::min(tx, ty);
  };
  std::vector<double> th = {std::atan2(150, 300), std::atan2(150, -100), std::atan2(-50, -100), std::atan2(-50, 300)};
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int k = 0; k < 13; ++k) th.push_back(u(rng));
  std::sort(th.begin(), th.end());
  std::vector<double> radii;
  for (double t : th) radii.push_back(rect(t));
  BOOST_TEST(ev::calcRegionArea(th, radii) == 400.0 * 200.0, tt::tolerance(1e-12));
  // Without a corner the polygon cuts it off: less area.
  std::vector<double> th3(th), r3(radii);
  const auto corner = std::find(th3.begin(), th3.end(), std::atan2(150, -100)) - th3.begin();
  th3.erase(th3.begin() + corner);
  r3.erase(r3.begin() + corner);
  BOOST_TEST(ev::calcRegionArea(th3, r3) < 400.0 * 200.0 - 1.0);

  // Circle of radius R about c = (80, -40) N: r(θ) = c·u + sqrt(R² − |c|² + (c·u)²). Against the
  // Cartesian shoelace, and towards π R² as the sampling refines.
  const double R = 200.0, cx = 80.0, cy = -40.0;
  for (int n : {5, 36, 720}) {
    const std::vector<double> dirs = ev::makeRegionDirections(n);
    std::vector<double> rc;
    for (double t : dirs) {
      const double cu = cx * std::cos(t) + cy * std::sin(t);
      rc.push_back(cu + std::sqrt(R * R - cx * cx - cy * cy + cu * cu));
    }
    const double area = ev::calcRegionArea(dirs, rc);
    BOOST_TEST(area == shoelaceArea(dirs, rc), tt::tolerance(1e-12));
    BOOST_TEST(area < M_PI * R * R);
    if (n == 720) BOOST_TEST(area == M_PI * R * R, tt::tolerance(1e-4));
  }
}

BOOST_AUTO_TEST_CASE(csv_and_json_fields_by_name) {
  const ev::StabilityRegion r = ev::computeStabilityRegion(survivesSynthetic, 12, 1000.0, 10.0);
  const auto csv = exoguard::validation::test::scratchPath("region/no_exo.csv");
  ev::writeRegionCsv(csv, r);
  const ev::CsvTable t = ev::CsvTable::read(csv);
  BOOST_TEST(t.getNumRows() == 12u);
  const auto& deg = t.getColumn("direction_deg");
  const auto& mag = t.getColumn("max_survived_N");
  const auto& ev_col = t.getColumn("evaluations");
  for (std::size_t i = 0; i < 12; ++i) {
    BOOST_TEST(deg[i] == -180.0 + 30.0 * i, tt::tolerance(1e-9));
    BOOST_TEST(mag[i] == r.max_survived_N[i], tt::tolerance(1e-9));
    BOOST_TEST(ev_col[i] == r.evaluations_by_direction[i]);
  }
  BOOST_TEST(std::stod(t.getMetadata().at("area_N2")) == r.area_N2, tt::tolerance(1e-9));
  BOOST_TEST(std::stoi(t.getMetadata().at("evaluations")) == r.evaluations);

  const auto js = exoguard::validation::test::scratchPath("region/no_exo.json");
  ev::writeRegionJson(js, r);
  const nlohmann::json j = nlohmann::json::parse(readText(js));
  BOOST_TEST(j.at("area_N2").get<double>() == r.area_N2, tt::tolerance(1e-12));
  BOOST_TEST(j.at("evaluations").get<int>() == r.evaluations);
  const auto& rows = j.at("max_survived_N_by_direction");
  BOOST_TEST(rows.size() == 12u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    BOOST_TEST(rows[i].at("direction_deg").get<double>() == -180.0 + 30.0 * i, tt::tolerance(1e-9));
    BOOST_TEST(rows[i].at("max_survived_N").get<double>() == r.max_survived_N[i]);
  }
}

BOOST_AUTO_TEST_CASE(polar_figure_of_several_regions) {
  const ev::StabilityRegion a = ev::computeStabilityRegion(survivesSynthetic, 36, 1000.0, 10.0);
  const ev::StabilityRegion b =
      ev::computeStabilityRegion([](double th, double f) { return f < 420 + 60 * std::sin(th); }, 36, 1000.0, 10.0);
  const auto dir = exoguard::validation::test::scratchPath("region_fig");
  const std::string err = ev::writeStabilityRegionFigure({{"no exo", a}, {"it's the exo", b}}, dir, "stability_region",
                                                         "Stability region");
  const std::string gp = readText(dir / "stability_region.gp");
  for (const char* want : {"set polar", "set angles degrees", "set theta top counterclockwise", "$region_0 << EOD",
                           "$region_1 << EOD", "title 'no exo'", "title 'it''s the exo'", "set rrange [0:"})
    BOOST_TEST(gp.find(want) != std::string::npos, "script lacks " << want);
  // The outer circle encloses the largest radius (480 N) without much to spare.
  const auto at = gp.find("set rrange [0:");
  BOOST_REQUIRE(at != std::string::npos);
  const double r_top = std::stod(gp.substr(at + 14));
  double r_max = 0;
  for (const auto* r : {&a, &b}) r_max = std::max(r_max, *std::max_element(r->max_survived_N.begin(), r->max_survived_N.end()));
  BOOST_TEST(r_top > r_max);
  BOOST_TEST(r_top < 1.25 * r_max);
  // Each polygon is closed: 36 directions + the first again.
  const ev::Figure f = ev::makeStabilityRegionFigure({{"no exo", a}}, "s", "t");
  BOOST_TEST(f.data.at(0).values.at(0).size() == 37u);
  BOOST_TEST(f.data[0].values[0].front() == -180.0);
  BOOST_TEST(f.data[0].values[0].back() == -180.0);
  BOOST_TEST(f.data[0].columns == (std::vector<std::string>{"direction_deg", "max_survived_N"}));
  if (std::system("gnuplot --version > /dev/null 2>&1") == 0) {
    BOOST_TEST(err.empty(), err);
    BOOST_TEST(std::filesystem::file_size(dir / "stability_region.png") > 0u);
    BOOST_TEST(std::filesystem::file_size(dir / "stability_region.svg") > 0u);
  } else {
    BOOST_TEST_MESSAGE("gnuplot not found: only the script was checked");
  }
  checkInputError([&] { ev::makeStabilityRegionFigure({{"x", a}}, "Bad-Stem", "t"); }, "expected [a-z0-9_]+");
  checkInputError([&] { ev::makeStabilityRegionFigure({}, "s", "t"); }, "no regions");
}

BOOST_AUTO_TEST_CASE(bad_input_is_reported_with_the_value_and_the_range) {
  checkInputError([] { ev::searchDirection(survivesSynthetic, 0, 0, 1000, 0); }, "resolution = 0 N");
  checkInputError([] { ev::searchDirection(survivesSynthetic, 0, 500, 100, 10); }, "largest magnitude = 100 N");
  checkInputError([] { ev::searchDirection(survivesSynthetic, 0, -1, 100, 10); }, "lowest magnitude = -1 N");
  checkInputError([] { ev::searchDirection(ev::SurvivalFunction{}, 0, 0, 100, 10); }, "survival function is empty");
  checkInputError([] { ev::searchDirection(survivesSynthetic, NAN, 0, 100, 10); }, "direction_rad = nan");
  checkInputError([] { ev::computeStabilityRegion(survivesSynthetic, 0, 1000, 10); }, "n_directions = 0");
  ev::RegionSearchOptions o;
  o.direction_indices = {3, 3};
  checkInputError([&] { ev::computeStabilityRegion(survivesSynthetic, 8, 1000, 10, o); }, "holds 3 twice");
  o.direction_indices = {8};
  checkInputError([&] { ev::computeStabilityRegion(survivesSynthetic, 8, 1000, 10, o); }, "expected 0 <= index < 8");
  ev::RegionSearchOptions lazy;
  lazy.run_tasks = [](std::vector<std::function<void()>>& tasks) { tasks.front()(); };
  checkInputError([&] { ev::computeStabilityRegion(survivesSynthetic, 4, 1000, 10, lazy); }, "returned before");
  checkInputError([] { ev::calcRegionArea({0, 1}, {1}); }, "2 directions but 1 radii");
  checkInputError([] { ev::calcRegionArea({0, 1, 1}, {1, 1, 1}); }, "strictly increasing");
  checkInputError([] { ev::calcRegionArea({-M_PI, 0, M_PI}, {1, 1, 1}); }, "less than 2*pi");
  checkInputError([] { ev::calcRegionArea({0, 1, 2}, {1, -2, 1}); }, "radius 1 is -2 N");
  checkInputError([] { ev::exhaustiveGridEvaluations(0, 1000, 10); }, "n_directions = 0");
  // What the survival function throws propagates unchanged.
  struct SimulationFailure {};
  BOOST_CHECK_THROW(ev::computeStabilityRegion([](double, double) -> bool { throw SimulationFailure{}; }, 4, 1000, 10),
                    SimulationFailure);
}
