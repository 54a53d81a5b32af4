// Shared by the four suites of the paper's experiments (experiments/*_suite.cpp): resolving the
// walker and device paths, the region search with its memo, and the region tables and metrics.
// Internal to exoguard::experiments.
#pragma once

#include "experiments/experiment_suites.h"

#include <algorithm>
#include <array>
#include <exception>
#include <filesystem>
#include <mutex>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <thread>
#include <fmt/format.h>
#include "config/data_paths.h"
#include "config/input_error.h"
#include "validation/gait_events.h"

namespace exoguard::validation::suite_support {


constexpr const char* kCitation =
    "Kumar, Ha, Sawicki & Liu, \"Learning a Control Policy for Fall Prevention on an Assistive Walking Device\", "
    "ICRA 2020, Sec. V-B and V-C (Figs. 6-10)";
constexpr double kRadToDeg = 180.0 / M_PI;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Paths {
  std::string walk, device, root;
};

inline Paths resolvePaths(const ExperimentSuiteOptions& o) {
  Paths p;
  p.walk = o.walk_policy.empty() ? dataPath("trained/walk") : o.walk_policy;
  p.root = o.device_root.empty() ? dataPath("trained") : o.device_root;
  p.device = o.device.empty() ? getDeviceDir(p.root, "imu+encoder", "sagittal") : o.device;
  return p;
}

inline std::shared_ptr<const learning::WalkerPolicy> tryWalker(const std::string& dir, std::string* error) {
  try {
    return std::make_shared<const learning::WalkerPolicy>(learning::loadWalkerPolicy(dir));
  } catch (const InputError& e) {
    *error = e.what();
    return nullptr;
  }
}

inline std::shared_ptr<const learning::RecoveryDevice> tryDevice(const std::string& dir, std::string* error) {
  try {
    return std::make_shared<const learning::RecoveryDevice>(learning::loadRecoveryDevice(dir));
  } catch (const InputError& e) {
    *error = e.what();
    return nullptr;
  }
}

// The availability check of one input (a directory, or an experiment that needs its walker to walk).
inline Check inputCheck(const Thresholds& th, const std::string& name, const std::string& what, const std::string& error) {
  return th.makeBoolCheck(name, "experiment_inputs_available", error.empty(),
                          error.empty() ? what : what + ": " + error);
}

struct RegionAttempt {
  std::optional<RegionExperimentResult> result;
  std::string error;
  bool reused = false;  ///< computed by an earlier suite of the same run (RegionMemo)
};

inline RegionAttempt tryRegion(const WalkingScene& scene, const RegionExperimentOptions& o) {
  RegionAttempt a;
  try {
    a.result = computeSceneStabilityRegion(scene, o);
  } catch (const InputError& e) {
    a.error = e.what();
  }
  return a;
}

// The regions of one set of suites (one validate run), by walker, device and search. A region is a
// deterministic function of them, the same bit for bit on any number of threads and ranks
// (stability_experiment.h), and the suites share three: the default device at 30 % of the left swing
// is the stability suite's "with", the timing suite's 30 % and the design suite's imu+encoder,
// sagittal; the walker alone is the stability suite's and the design suite's reference. Each is
// computed once. Every rank runs the suites in the same order, so every rank hits or misses alike.
class RegionMemo {
 public:
  /// tryRegion(scene, o), or the attempt already made for the same directories and search (then
  /// `reused` is set). @p device_dir: "" for the walker alone.
  RegionAttempt get(const WalkingScene& scene, const std::string& walk_dir, const std::string& device_dir,
                    const RegionExperimentOptions& o) {
    // Threads and ranks are left out: they change the wall time, not the region.
    const std::string key = fmt::format(
        "{}|{}|{}|{:.17g}|{:.17g}|{}|{:.17g}|{:.17g}|{:.17g}|{:.17g}|{:.17g}", canonical(walk_dir),
        device_dir.empty() ? std::string("none") : canonical(device_dir), toString(o.timing), o.phase_pct,
        o.push_duration, o.directions, o.resolution_N, o.max_magnitude_N, o.ladder_step_N, o.warmup, o.settle);
    if (auto it = m_done.find(key); it != m_done.end()) {
      RegionAttempt a = it->second;
      a.reused = true;
      return a;
    }
    return m_done[key] = tryRegion(scene, o);
  }

 private:
  static std::string canonical(const std::string& dir) {
    std::error_code ec;
    const auto c = std::filesystem::weakly_canonical(dir, ec);
    return ec ? dir : c.string();
  }
  std::map<std::string, RegionAttempt> m_done;
};

inline std::string slug(const std::string& s) {
  std::string o;
  for (char c : s) o += (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ? c : '_';
  return o;
}

inline OutputTable regionTable(const std::string& stem, const StabilityRegion& r) {
  OutputTable t;
  t.relative_path = "regions/" + stem + ".csv";
  RegionColumns c = makeRegionColumns(r);
  t.columns = std::move(c.names);
  t.values = std::move(c.values);
  return t;
}

// The region's metrics, and a check that its boundary lies inside the search in every direction: where the
// walker survived the largest push tried, the boundary was cut there, the area is a lower bound and a
// comparison of areas (device gain, timing) measures the cut rather than the walker.
inline void addRegionMetrics(Section& s, const Thresholds& th, const std::string& prefix, const std::string& what,
                      const RegionExperimentResult& r, bool reused) {
  s.metrics.push_back({prefix + ".area", r.region.area_N2, "N^2", "area of the stability region, " + what});
  const int censored = r.region.countCensoredDirections();
  s.metrics.push_back({prefix + ".censored_directions", static_cast<double>(censored), "1",
                       fmt::format("directions whose largest push tried ({} N) was survived", r.region.max_magnitude_N)});
  std::string where;
  for (std::size_t i = 0; i < r.region.directions_rad.size(); ++i)
    if (r.region.isCensored(i)) where += fmt::format("{}{:g}", where.empty() ? "" : ", ", r.region.directions_rad[i] * kRadToDeg);
  s.checks.push_back(th.makeBoolCheck(
      prefix + ".boundary_within_search", "region_boundary_within_search", censored == 0,
      censored == 0 ? fmt::format("every direction of the region ({}) fell below {} N", what, r.region.max_magnitude_N)
                    : fmt::format("{} of {} directions of the region ({}) survived the largest push tried, {} N (at {} "
                                  "deg): its area is a lower bound; raise --stability-max",
                                  censored, r.region.directions_rad.size(), what, r.region.max_magnitude_N, where)));
  s.metrics.push_back({prefix + ".push_time", r.onset.time, "s",
                       fmt::format("push onset (interval {:.3f}-{:.3f} s of the unpushed walk)", r.onset.interval_start,
                                   r.onset.interval_end)});
  s.metrics.push_back({prefix + ".simulations", static_cast<double>(r.region.evaluations), "1",
                       fmt::format("pushed simulations of the {} search ({} on an exhaustive grid)",
                                   r.ladder_step_N > 0 ? "ladder" : "bisection", r.exhaustive_grid_evaluations)});
  s.metrics.push_back({prefix + ".wall_time", r.wall_seconds, "s",
                       reused ? "wall time of the region, computed by an earlier suite of this run and reused here"
                              : "wall time of the region"});
}

inline std::string regionSettings(const RegionExperimentOptions& o) {
  const std::string search =
      o.ladder_step_N > 0
          ? fmt::format("the first fall on a ladder of {} N steps, refined by bisection", o.ladder_step_N)
          : std::string("bisection (assumes survival monotone in magnitude)");
  return fmt::format("{} directions, {} N resolution, magnitudes up to {} N, {} ms pushes on the pelvis parallel to the "
                     "ground; survived = no fall within {} s after the push; boundary = {}; every push branches from "
                     "one saved walk.",
                     o.directions, o.resolution_N, o.max_magnitude_N, o.push_duration * 1000, o.settle, search);
}

inline std::string agreeWord(bool agrees) { return agrees ? "agrees" : "DOES NOT agree"; }

// The warm-ups of a suite's @p count onsets: the walker alone's successive left swings from ro.warmup
// (successiveOnsetWarmups), as the stability suite takes them, so that the suites share the regions they
// have in common. For one onset {ro.warmup}; if the walk has too few swings, {ro.warmup} and *error.
inline std::vector<double> onsetWarmups(const std::shared_ptr<const learning::WalkerPolicy>& walker, const RegionExperimentOptions& ro,
                                 int count, const std::string& what, std::string* error) {
  if (count <= 1) return {ro.warmup};
  try {
    return successiveOnsetWarmups(WalkingScene(walker, nullptr), ro.timing, ro.phase_pct, ro.warmup, count, what);
  } catch (const InputError& e) {
    *error = e.what();
    return {ro.warmup};
  }
}

// The prefix of onset k's (0-based) metrics and checks: "design" for the first, "design.onset2" for the second.
inline std::string onsetPrefix(const std::string& suite, std::size_t k) {
  return k == 0 ? suite : fmt::format("{}.onset{}", suite, k + 1);
}

// One scene's regions at several onsets (the same directions), summarised for a suite's findings: the mean
// area and, per direction, the mean boundary. One region is its own mean.
struct OnsetMean {
  double area_N2 = 0, area_sd_N2 = 0;
  std::vector<double> max_survived_N;
};

inline OnsetMean meanOverOnsets(const std::vector<StabilityRegion>& regions) {
  OnsetMean m;
  std::vector<double> areas;
  for (const auto& r : regions) areas.push_back(r.area_N2);
  const SampleSummary a = summarize(areas);
  m.area_N2 = a.mean;
  m.area_sd_N2 = a.sd;
  m.max_survived_N.assign(regions.at(0).max_survived_N.size(), 0.0);
  for (const auto& r : regions)
    for (std::size_t i = 0; i < m.max_survived_N.size(); ++i) m.max_survived_N[i] += r.max_survived_N.at(i) / regions.size();
  return m;
}


std::shared_ptr<const Suite> makeStabilitySuite(const ExperimentSuiteOptions& o, std::shared_ptr<RegionMemo> memo);
std::shared_ptr<const Suite> makeTimingSuite(const ExperimentSuiteOptions& o, std::shared_ptr<RegionMemo> memo);
std::shared_ptr<const Suite> makeTorquesSuite(const ExperimentSuiteOptions& o);
std::shared_ptr<const Suite> makeDesignSuite(const ExperimentSuiteOptions& o, std::shared_ptr<RegionMemo> memo);

}  // namespace exoguard::validation::suite_support
