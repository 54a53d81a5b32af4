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
  std::optional<model::HumanProfile> human_profile;  ///< the options' (the walker runs on it)
};

Paths resolvePaths(const ExperimentSuiteOptions& o);

std::shared_ptr<const learning::WalkerPolicy> tryWalker(const std::string& dir, std::string* error,
                                                       std::optional<model::HumanProfile> profile = std::nullopt);

std::shared_ptr<const learning::RecoveryDevice> tryDevice(const std::string& dir, std::string* error);

// The availability check of one input (a directory, or an experiment that needs its walker to walk).
Check inputCheck(const Thresholds& th, const std::string& name, const std::string& what, const std::string& error);

struct RegionAttempt {
  std::optional<RegionExperimentResult> result;
  std::string error;
  bool reused = false;  ///< computed by an earlier suite of the same run (RegionMemo)
};

RegionAttempt tryRegion(const WalkingScene& scene, const RegionExperimentOptions& o);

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
        "{}|{}|{}|{}|{:.17g}|{:.17g}|{}|{:.17g}|{:.17g}|{:.17g}|{:.17g}|{:.17g}|{}|{:.17g}", canonical(walk_dir),
        device_dir.empty() ? std::string("none") : canonical(device_dir), model::toString(scene.getExoVariant()),
        toString(o.timing), o.phase_pct,
        o.push_duration, o.directions, o.resolution_N, o.max_magnitude_N, o.ladder_step_N, o.warmup, o.settle,
        o.repeats, o.repeats > 1 ? o.jitter_s : 0.0);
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

std::string slug(const std::string& s);

OutputTable regionTable(const std::string& stem, const StabilityRegion& r);

// The region's metrics, and a check that its boundary lies inside the search in every direction: where the
// walker survived the largest push tried, the boundary was cut there, the area is a lower bound and a
// comparison of areas (device gain, timing) measures the cut rather than the walker.
void addRegionMetrics(Section& s, const Thresholds& th, const std::string& prefix, const std::string& what,
                      const RegionExperimentResult& r, bool reused);

std::string regionSettings(const RegionExperimentOptions& o);

std::string agreeWord(bool agrees);

// The warm-ups of a suite's @p count onsets: the walker alone's successive left swings from ro.warmup
// (successiveOnsetWarmups), as the stability suite takes them, so that the suites share the regions they
// have in common. For one onset {ro.warmup}; if the walk has too few swings, {ro.warmup} and *error.
// @p exo: the exoskeleton the walker wears unpowered meanwhile (unpoweredExoOf).
std::vector<double> onsetWarmups(const std::shared_ptr<const learning::WalkerPolicy>& walker, const RegionExperimentOptions& ro,
                                 int count, const std::string& what, std::string* error,
                                 std::optional<model::ExoVariant> exo = std::nullopt);

// What the walker alone wears in a comparison with @p device: the device's exoskeleton, unpowered, so
// that the two arms differ in the device's control only (the walker may have learned without an exo);
// without a device, nothing is imposed (the walker's own [env] exo).
std::optional<model::ExoVariant> unpoweredExoOf(const std::shared_ptr<const learning::RecoveryDevice>& device);

// The same push with and without the device, each recorded from the clip's first frame for
// @p duration s, as a pair of motions for the report's 3-D viewer: the device's first (left of the
// pair), then the walker alone. The caption says what the push is (@p what) and each outcome.
// @throws InputError if a rollout cannot be run.
SectionMotion makeWithWithoutMotion(const WalkingScene& without, const WalkingScene& with, const model::Push& push,
                                    double duration, const std::string& folder, const std::string& what);

// The prefix of onset k's (0-based) metrics and checks: "design" for the first, "design.onset2" for the second.
std::string onsetPrefix(const std::string& suite, std::size_t k);

// One scene's regions at several onsets (the same directions), summarised for a suite's findings: the mean
// area and, per direction, the mean boundary. One region is its own mean.
struct OnsetMean {
  double area_N2 = 0, area_sd_N2 = 0;
  std::vector<double> max_survived_N;
};

OnsetMean meanOverOnsets(const std::vector<StabilityRegion>& regions);


std::shared_ptr<const Suite> makeStabilitySuite(const ExperimentSuiteOptions& o, std::shared_ptr<RegionMemo> memo);
std::shared_ptr<const Suite> makeTimingSuite(const ExperimentSuiteOptions& o, std::shared_ptr<RegionMemo> memo);
std::shared_ptr<const Suite> makeTorquesSuite(const ExperimentSuiteOptions& o);
std::shared_ptr<const Suite> makeDesignSuite(const ExperimentSuiteOptions& o, std::shared_ptr<RegionMemo> memo);
std::shared_ptr<const Suite> makeOlderSuite(const ExperimentSuiteOptions& o, std::shared_ptr<RegionMemo> memo);

}  // namespace exoguard::validation::suite_support
