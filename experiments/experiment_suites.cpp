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

namespace exoguard::validation {

namespace {

constexpr const char* kCitation =
    "Kumar, Ha, Sawicki & Liu, \"Learning a Control Policy for Fall Prevention on an Assistive Walking Device\", "
    "ICRA 2020, Sec. V-B and V-C (Figs. 6-10)";
constexpr double kRadToDeg = 180.0 / M_PI;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Paths {
  std::string walk, device, root;
};

Paths resolvePaths(const ExperimentSuiteOptions& o) {
  Paths p;
  p.walk = o.walk_policy.empty() ? dataPath("trained/walk") : o.walk_policy;
  p.root = o.device_root.empty() ? dataPath("trained") : o.device_root;
  p.device = o.device.empty() ? getDeviceDir(p.root, "imu+encoder", "sagittal") : o.device;
  return p;
}

std::shared_ptr<const learning::WalkerPolicy> tryWalker(const std::string& dir, std::string* error) {
  try {
    return std::make_shared<const learning::WalkerPolicy>(learning::loadWalkerPolicy(dir));
  } catch (const InputError& e) {
    *error = e.what();
    return nullptr;
  }
}

std::shared_ptr<const learning::RecoveryDevice> tryDevice(const std::string& dir, std::string* error) {
  try {
    return std::make_shared<const learning::RecoveryDevice>(learning::loadRecoveryDevice(dir));
  } catch (const InputError& e) {
    *error = e.what();
    return nullptr;
  }
}

// The availability check of one input (a directory, or an experiment that needs its walker to walk).
Check inputCheck(const Thresholds& th, const std::string& name, const std::string& what, const std::string& error) {
  return th.makeBoolCheck(name, "experiment_inputs_available", error.empty(),
                          error.empty() ? what : what + ": " + error);
}

struct RegionAttempt {
  std::optional<RegionExperimentResult> result;
  std::string error;
  bool reused = false;  ///< computed by an earlier suite of the same run (RegionMemo)
};

RegionAttempt tryRegion(const WalkingScene& scene, const RegionExperimentOptions& o) {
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

std::string slug(const std::string& s) {
  std::string o;
  for (char c : s) o += (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ? c : '_';
  return o;
}

OutputTable regionTable(const std::string& stem, const StabilityRegion& r) {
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
void addRegionMetrics(Section& s, const Thresholds& th, const std::string& prefix, const std::string& what,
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

std::string regionSettings(const RegionExperimentOptions& o) {
  const std::string search =
      o.ladder_step_N > 0
          ? fmt::format("the first fall on a ladder of {} N steps, refined by bisection", o.ladder_step_N)
          : std::string("bisection (assumes survival monotone in magnitude)");
  return fmt::format("{} directions, {} N resolution, magnitudes up to {} N, {} ms pushes on the pelvis parallel to the "
                     "ground; survived = no fall within {} s after the push; boundary = {}; every push branches from "
                     "one saved walk.",
                     o.directions, o.resolution_N, o.max_magnitude_N, o.push_duration * 1000, o.settle, search);
}

std::string agreeWord(bool agrees) { return agrees ? "agrees" : "DOES NOT agree"; }

// The warm-ups of a suite's @p count onsets: the walker alone's successive left swings from ro.warmup
// (successiveOnsetWarmups), as the stability suite takes them, so that the suites share the regions they
// have in common. For one onset {ro.warmup}; if the walk has too few swings, {ro.warmup} and *error.
std::vector<double> onsetWarmups(const std::shared_ptr<const learning::WalkerPolicy>& walker, const RegionExperimentOptions& ro,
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
std::string onsetPrefix(const std::string& suite, std::size_t k) {
  return k == 0 ? suite : fmt::format("{}.onset{}", suite, k + 1);
}

// One scene's regions at several onsets (the same directions), summarised for a suite's findings: the mean
// area and, per direction, the mean boundary. One region is its own mean.
struct OnsetMean {
  double area_N2 = 0, area_sd_N2 = 0;
  std::vector<double> max_survived_N;
};

OnsetMean meanOverOnsets(const std::vector<StabilityRegion>& regions) {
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

// ---- stability ------------------------------------------------------------------------------------

class StabilitySuite : public Suite {
 public:
  StabilitySuite(ExperimentSuiteOptions o, std::shared_ptr<RegionMemo> memo) : m_o(std::move(o)), m_memo(std::move(memo)) {}
  std::string getName() const override { return "stability"; }
  std::string getDescription() const override {
    return "stability region without and with the default recovery device (paper: +35 % area)";
  }
  SuiteResult run(const Thresholds& th) const override {
    const Paths p = resolvePaths(m_o);
    SuiteResult res;
    Section s;
    s.id = "stability";
    s.title = "Stability region with and without the recovery device";
    s.citation = kCitation;
    RegionExperimentOptions ro = m_o.region;
    ro.timing = PushTiming::LeftSwing;
    ro.phase_pct = m_o.stability_phase_pct;
    s.paragraphs.push_back(fmt::format(
        "Paper (Fig. 6): with the learned recovery policy (IMU + hip encoders, sagittal hip actuation) the area of "
        "the stability region grows by 35 %; the region covers little of the rightward side, the push being in "
        "the left leg's swing. Here: pushes at {} % of the left swing (from the walk's own left toe-off and heel "
        "strike), {}",
        ro.phase_pct, regionSettings(ro)));
    std::string walk_err, dev_err;
    const auto walker = tryWalker(p.walk, &walk_err);
    const auto device = tryDevice(p.device, &dev_err);
    s.checks.push_back(inputCheck(th, "stability.walking_policy", "walking policy " + p.walk, walk_err));
    s.checks.push_back(inputCheck(th, "stability.device", "recovery device " + p.device, dev_err));
    std::vector<NamedRegion> drawn;
    std::optional<RegionExperimentResult> none, with;
    bool none_reused = false, with_reused = false;
    std::unique_ptr<WalkingScene> scene, dscene;
    if (walker) {
      scene = std::make_unique<WalkingScene>(walker, nullptr);
      RegionAttempt a = m_memo->get(*scene, p.walk, "", ro);
      none_reused = a.reused;
      s.checks.push_back(inputCheck(th, "stability.region_without_device",
                                    "the region without a device can be computed", a.error));
      none = a.result;
      if (device) {
        dscene = std::make_unique<WalkingScene>(walker, device);
        RegionAttempt b = m_memo->get(*dscene, p.walk, p.device, ro);
        s.checks.push_back(inputCheck(th, "stability.region_with_device", "the region with the device can be computed",
                                      b.error));
        with = b.result;
        with_reused = b.reused;
      }
    }
    if (none) {
      drawn.push_back({"no device", none->region});
      addRegionMetrics(s, th, "stability.no_device", "walking policy alone", *none, none_reused);
      res.tables.push_back(regionTable("stability_no_device", none->region));
    }
    if (with) {
      drawn.push_back({"with recovery device", with->region});
      addRegionMetrics(s, th, "stability.with_device", "with the device " + p.device, *with, with_reused);
      res.tables.push_back(regionTable("stability_with_device", with->region));
    }
    double gain = kNaN;
    if (none && with && none->region.area_N2 > 0) gain = 100.0 * (with->region.area_N2 / none->region.area_N2 - 1.0);
    // More onsets: the same pair at the next left swings, each from its own saved state.
    const int K = m_o.stability_onsets;
    std::vector<double> gains{gain};
    std::string onset_error;
    if (K > 1 && none && with) {
      std::vector<double> warmups;
      try {
        warmups = successiveOnsetWarmups(*scene, ro.timing, ro.phase_pct, ro.warmup, K, "--stability-onsets");
      } catch (const InputError& e) {
        onset_error = e.what();
      }
      for (std::size_t k = 1; k < warmups.size() && onset_error.empty(); ++k) {
        RegionExperimentOptions rk = ro;
        rk.warmup = warmups[k];
        const RegionAttempt a = m_memo->get(*scene, p.walk, "", rk), b = m_memo->get(*dscene, p.walk, p.device, rk);
        if (!a.result || !b.result) {
          onset_error = fmt::format("onset {}: {}", k + 1, !a.result ? a.error : b.error);
          break;
        }
        const std::string pre = fmt::format("stability.onset{}", k + 1);
        addRegionMetrics(s, th, pre + ".no_device", fmt::format("walking policy alone, onset {}", k + 1), *a.result, a.reused);
        addRegionMetrics(s, th, pre + ".with_device", fmt::format("with the device, onset {}", k + 1), *b.result, b.reused);
        res.tables.push_back(regionTable(fmt::format("stability_onset{}_no_device", k + 1), a.result->region));
        res.tables.push_back(regionTable(fmt::format("stability_onset{}_with_device", k + 1), b.result->region));
        const double g = a.result->region.area_N2 > 0 ? 100.0 * (b.result->region.area_N2 / a.result->region.area_N2 - 1.0) : kNaN;
        s.metrics.push_back({pre + ".area_gain", g, "%", fmt::format("change of the region's area with the device at onset {}", k + 1)});
        gains.push_back(g);
      }
      s.checks.push_back(inputCheck(th, "stability.onsets", fmt::format("the regions at {} successive onsets", K), onset_error));
    }
    const SampleSummary gs = summarize(gains);
    const bool all_gains = static_cast<int>(gains.size()) == K && std::none_of(gains.begin(), gains.end(), [](double g) { return std::isnan(g); });
    const double tested = K == 1 ? gain : all_gains ? gs.mean : kNaN;
    if (K > 1 && all_gains) {
      s.metrics.push_back({"stability.onset1.area_gain", gain, "%", "change of the region's area with the device at onset 1"});
      s.metrics.push_back({"stability.area_gain_mean", gs.mean, "%", fmt::format("mean of the area changes at {} onsets", K)});
      s.metrics.push_back({"stability.area_gain_sd", gs.sd, "%", fmt::format("their sample standard deviation ({} onsets)", K)});
      s.metrics.push_back({"stability.onsets_with_gain", static_cast<double>(std::count_if(gains.begin(), gains.end(), [](double g) { return g > 0; })),
                           "1", fmt::format("onsets (of {}) at which the device enlarged the region", K)});
    }
    Check c = th.makeCheck("stability.area_gain", "device_region_area_gain", tested,
                           K == 1 ? "change of the region's area with the device (paper: +35 %)"
                                  : fmt::format("mean change of the region's area with the device over {} onsets (paper: +35 %)", K));
    if (std::isnan(tested))
      s.paragraphs.push_back(
          "Ours: the area change cannot be computed: " +
          std::string(!walker ? "the walking policy is missing (" + walk_err + ")"
                      : !device ? "the recovery device is missing (" + dev_err + ")"
                      : !none || !with ? "a region could not be computed (see the failed checks)"
                      : !onset_error.empty() ? "a later onset's regions could not be computed (" + onset_error + ")"
                                       : "the region without the device has zero area") +
          ". The comparison with the paper is therefore not made; it counts as failed.");
    else if (K == 1)
      s.paragraphs.push_back(fmt::format("Ours: area {:.0f} N^2 without and {:.0f} N^2 with the device, {:+.1f} %; this "
                                         "{} with the paper's +35 % (accepted band {}).",
                                         none->region.area_N2, with->region.area_N2, gain, agreeWord(c.pass),
                                         c.formatThreshold()));
    else {
      std::string each;
      for (double g : gains) each += fmt::format("{}{:+.1f} %", each.empty() ? "" : ", ", g);
      s.paragraphs.push_back(fmt::format(
          "Ours, at {} successive left swings (each pair from its own saved walking state; the figure shows the first): "
          "area changes {}; mean {:+.1f} %, sample SD {:.1f} %. The mean {} with the paper's +35 % (accepted band {}).",
          K, each, gs.mean, gs.sd, agreeWord(c.pass), c.formatThreshold()));
    }
    s.checks.push_back(c);
    if (!drawn.empty())
      s.figures.push_back(makeStabilityRegionFigure(drawn, "stability_region_device", "Stability region with and without the device"));
    res.sections.push_back(std::move(s));
    return res;
  }

 private:
  ExperimentSuiteOptions m_o;
  std::shared_ptr<RegionMemo> m_memo;
};

// ---- timing ---------------------------------------------------------------------------------------

class TimingSuite : public Suite {
 public:
  TimingSuite(ExperimentSuiteOptions o, std::shared_ptr<RegionMemo> memo) : m_o(std::move(o)), m_memo(std::move(memo)) {}
  std::string getName() const override { return "timing"; }
  std::string getDescription() const override {
    return "stability regions with the device for pushes at 10/30/60/90 % of the left swing; COM velocity";
  }
  SuiteResult run(const Thresholds& th) const override {
    const Paths p = resolvePaths(m_o);
    SuiteResult res;
    Section s;
    s.id = "timing";
    s.title = "Push timing within the left leg's swing";
    s.citation = kCitation;
    RegionExperimentOptions ro = m_o.region;
    ro.timing = PushTiming::LeftSwing;
    s.paragraphs.push_back(
        "Paper (Figs. 7-8): with the recovery device, the stability region is largest for pushes at 30 % of the left "
        "swing and smallest at 90 % (just before heel strike), about 28 % apart; the COM velocity does not return to "
        "steady walking after a late-swing push. Swing here is from the walk's own left toe-off to left heel strike "
        "(vertical ground force), not the clip's phase. " + regionSettings(ro));
    std::string walk_err, dev_err;
    const auto walker = tryWalker(p.walk, &walk_err);
    const auto device = tryDevice(p.device, &dev_err);
    s.checks.push_back(inputCheck(th, "timing.walking_policy", "walking policy " + p.walk, walk_err));
    s.checks.push_back(inputCheck(th, "timing.device", "recovery device " + p.device, dev_err));
    std::map<double, double> area;  // phase -> area
    std::vector<NamedRegion> drawn;
    Figure com;
    com.stem = "timing_com_velocity";
    com.title = "Forward COM velocity around a push, by push timing";
    com.caption = fmt::format(
        "Forward COM velocity (m/s) against gait cycles from the left heel strike that starts the push's cycle 'p' "
        "(0), cycles of the clip's period; a {} N forward push of {} ms at each timing, with the device. A line that "
        "ends early fell.",
        m_o.timing_push_N, ro.push_duration * 1000);
    std::string plot = "set xlabel 'gait cycles from the start of the pushed cycle p'\nset ylabel 'forward COM velocity "
                       "(m/s)'\nset key bottom left\nset xrange [-2:3]\nplot ";
    const int K = m_o.timing_onsets;
    if (walker && device) {
      const WalkingScene scene(walker, device);
      const double T = scene.getReference().getPeriod();
      for (double pct : m_o.timing_phases_pct) {
        ro.phase_pct = pct;
        const std::string tag = fmt::format("p{:02.0f}", pct);
        RegionAttempt a = m_memo->get(scene, p.walk, p.device, ro);
        s.checks.push_back(inputCheck(th, "timing." + tag + ".region",
                                      fmt::format("the region at {} % of the left swing can be computed", pct), a.error));
        if (!a.result) continue;
        area[pct] = a.result->region.area_N2;
        drawn.push_back({fmt::format("{} % of left swing", pct), a.result->region});
        addRegionMetrics(s, th, "timing." + tag, fmt::format("pushes at {} % of the left swing", pct), *a.result,
                         a.reused);
        res.tables.push_back(regionTable("timing_" + tag, a.result->region));
        if (K > 1) {  // the same timing at the next left swings; the checks take the mean area
          std::string onset_error;
          const std::vector<double> warmups = onsetWarmups(walker, ro, K, "--timing-onsets", &onset_error);
          s.checks.push_back(inputCheck(th, "timing." + tag + ".onsets",
                                        fmt::format("the walk has {} successive left swings", K), onset_error));
          std::vector<double> areas{a.result->region.area_N2};
          for (std::size_t k = 1; k < warmups.size(); ++k) {
            RegionExperimentOptions rk = ro;
            rk.warmup = warmups[k];
            const RegionAttempt b = m_memo->get(scene, p.walk, p.device, rk);
            const std::string pre = onsetPrefix("timing", k) + "." + tag;
            s.checks.push_back(inputCheck(th, pre + ".region",
                                          fmt::format("the region at {} % of the left swing, onset {}, can be computed", pct, k + 1),
                                          b.error));
            if (!b.result) break;
            addRegionMetrics(s, th, pre, fmt::format("pushes at {} % of the left swing, onset {}", pct, k + 1), *b.result,
                             b.reused);
            res.tables.push_back(regionTable(slug(onsetPrefix("timing", k)) + "_" + tag, b.result->region));
            areas.push_back(b.result->region.area_N2);
          }
          if (static_cast<int>(areas.size()) == K) {
            const SampleSummary m = summarize(areas);
            area[pct] = m.mean;
            s.metrics.push_back({"timing." + tag + ".area_mean", m.mean, "N^2",
                                 fmt::format("mean area at {} % of the left swing over {} onsets", pct, K)});
            s.metrics.push_back({"timing." + tag + ".area_sd", m.sd, "N^2", fmt::format("its sample SD ({} onsets)", K)});
          } else {
            area.erase(pct);
          }
        }
        // COM velocity: one recorded walk with the push, from the clip's first frame.
        const double onset = a.result->onset.time;
        const model::Push push{m_o.timing_push_N, 0.0, onset, ro.push_duration};
        const controllers::RolloutResult r = scene.simulate({push}, onset + 3.5 * T, true);
        GaitTrial t;
        t.body_mass = scene.getSystem().getHumanMass();
        const int n = static_cast<int>(r.steps.size());
        t.time.resize(n);
        for (auto& f : t.feet) f.F_GFoot.resize(3, n);
        for (int i = 0; i < n; ++i) {
          t.time(i) = r.steps[i].t;
          for (int side = 0; side < 2; ++side)
            for (int k = 0; k < 3; ++k) t.feet[side].F_GFoot(k, i) = r.steps[i].F_foot[side][k];
        }
        const FootEvents ev = detectFootEvents(t, Side::Left);
        double hs = 0;  // the clip's start when no left heel strike precedes the push
        for (double h : ev.heel_strike)
          if (h <= onset) hs = h;
        DataBlock b;
        b.name = "com_" + tag;
        b.columns = {"cycles", "v_GCom_x_mps"};
        b.values.resize(2);
        for (const auto& st : r.steps) {
          const double c = (st.t - hs) / T;
          if (c < -2 || c > 3) continue;
          b.values[0].push_back(c);
          b.values[1].push_back(st.v_GCom[0]);
        }
        com.data.push_back(b);
        plot += fmt::format("{}${} using 1:2 with lines lw 2 title '{} % swing{}'", com.data.size() > 1 ? ", " : "",
                            b.name, pct, r.fell ? " (fell)" : "");
        s.metrics.push_back({"timing." + tag + ".com_push_fell", r.fell ? 1.0 : 0.0, "1",
                             fmt::format("1 if the walker fell after the {} N forward push at {} % swing", m_o.timing_push_N, pct)});
      }
    }
    if (!com.data.empty()) {
      com.gnuplot = "set arrow from 0, graph 0 to 0, graph 1 nohead dt 3 lc rgb '#888888'\n" + plot;
      s.figures.push_back(com);
    }
    if (!drawn.empty())
      s.figures.push_back(makeStabilityRegionFigure(drawn, "timing_regions", "Stability region by push timing"));
    const bool all = area.size() == m_o.timing_phases_pct.size() && area.count(30.0) && area.count(90.0);
    const std::string why = !walker   ? "the walking policy is missing (" + walk_err + ")"
                            : !device ? "the recovery device is missing (" + dev_err + ")"
                                      : "not every region could be computed (see the failed checks)";
    if (!all) {
      s.paragraphs.push_back("Ours: cannot be computed: " + why + ". The comparison with the paper is not made; it counts as failed.");
      s.checks.push_back(th.makeBoolCheck("timing.largest_at_30", "paper_finding_reproduced", false,
                                          "largest region at 30 % of the swing: cannot be computed"));
      s.checks.push_back(th.makeBoolCheck("timing.smallest_at_90", "paper_finding_reproduced", false,
                                          "smallest region at 90 % of the swing: cannot be computed"));
      s.checks.push_back(th.makeCheck("timing.difference_30_90", "push_timing_area_difference", kNaN,
                                      "(A30 - A90) / A30: cannot be computed"));
    } else {
      auto largest = std::max_element(area.begin(), area.end(), [](auto& a, auto& b) { return a.second < b.second; });
      auto smallest = std::min_element(area.begin(), area.end(), [](auto& a, auto& b) { return a.second < b.second; });
      const double diff = area[30.0] > 0 ? 100.0 * (area[30.0] - area[90.0]) / area[30.0] : kNaN;
      Check c1 = th.makeBoolCheck("timing.largest_at_30", "paper_finding_reproduced", largest->first == 30.0,
                                  fmt::format("largest region at 30 % of the swing (ours: at {} %)", largest->first));
      Check c2 = th.makeBoolCheck("timing.smallest_at_90", "paper_finding_reproduced", smallest->first == 90.0,
                                  fmt::format("smallest region at 90 % of the swing (ours: at {} %)", smallest->first));
      Check c3 = th.makeCheck("timing.difference_30_90", "push_timing_area_difference", diff,
                              "(A30 - A90) / A30 (paper: about 28 %)");
      std::string areas;
      for (const auto& [pct, a] : area) areas += fmt::format("{}{} %: {:.0f} N^2", areas.empty() ? "" : ", ", pct, a);
      s.paragraphs.push_back(fmt::format(
          "Ours{}: {}. Largest at {} % ({} with the paper's 30 %), smallest at {} % ({} with the paper's 90 %); the 30 % "
          "region is {:.1f} % larger than the 90 % one relative to the 30 % area ({} with the paper's ~28 %, band {}).",
          K > 1 ? fmt::format(" (mean areas over {} successive left swings, each from its own saved state)", K) : "",
          areas, largest->first, agreeWord(c1.pass), smallest->first, agreeWord(c2.pass), diff, agreeWord(c3.pass),
          c3.formatThreshold()));
      s.checks.push_back(c1);
      s.checks.push_back(c2);
      s.checks.push_back(c3);
    }
    res.sections.push_back(std::move(s));
    return res;
  }

 private:
  ExperimentSuiteOptions m_o;
  std::shared_ptr<RegionMemo> m_memo;
};

// ---- torques --------------------------------------------------------------------------------------

struct TorqueTrials {
  int survived = 0, fell = 0;
  double max_device_torque = 0;  // [N m] over every trial, whole branch
  // [series][leg] -> per trial 101 samples
  std::vector<std::array<std::vector<double>, 2>> human, device;
};

TorqueTrials runTorqueTrials(const WalkingScene& scene, const std::vector<model::Push>& pushes_at, const PushOnset& cycle,
                             int threads) {
  const PushBrancher brancher(scene, cycle.interval_start, threads);
  const int hip[2] = {scene.getCoordinateIndex("hip_flexion_l"), scene.getCoordinateIndex("hip_flexion_r")};
  const int n = static_cast<int>(pushes_at.size());
  std::vector<controllers::RolloutResult> rs(static_cast<std::size_t>(n));
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  std::exception_ptr error;
  std::mutex em;
  for (int k = 0; k < std::max(1, std::min(threads, n)); ++k)
    pool.emplace_back([&] {
      for (int i = next++; i < n; i = next++) {
        try {
          rs[static_cast<std::size_t>(i)] = brancher.branch({pushes_at[static_cast<std::size_t>(i)]}, cycle.interval_end, true);
        } catch (...) {
          std::lock_guard<std::mutex> l(em);
          if (!error) error = std::current_exception();
        }
      }
    });
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  TorqueTrials out;
  for (const auto& r : rs) {
    out.max_device_torque = std::max(out.max_device_torque, r.max_exo_torque);
    if (r.fell || r.diverged || r.steps.size() < 2) {
      ++out.fell;
      continue;
    }
    ++out.survived;
    std::array<std::vector<double>, 2> h, d;
    const double t0 = r.steps.front().t, dt = r.steps[1].t - r.steps[0].t;
    for (int k = 0; k < kCyclePoints; ++k) {
      const double t = cycle.interval_start + (cycle.interval_end - cycle.interval_start) * k / (kCyclePoints - 1);
      const std::size_t i = static_cast<std::size_t>(
          std::clamp<long>(std::lround((t - t0) / dt), 0L, static_cast<long>(r.steps.size()) - 1));
      for (int leg = 0; leg < 2; ++leg) {
        h[leg].push_back(r.steps[i].tau[static_cast<std::size_t>(hip[leg])]);
        d[leg].push_back(r.steps[i].exo_tau.size() > static_cast<std::size_t>(leg) ? r.steps[i].exo_tau[leg] : 0.0);
      }
    }
    out.human.push_back(h);
    out.device.push_back(d);
  }
  return out;
}

// Mean and SD over trials at each point of curves(trial) [101].
std::pair<std::vector<double>, std::vector<double>> meanSd(const std::vector<std::vector<double>>& curves) {
  std::vector<double> m(kCyclePoints, kNaN), sd(kCyclePoints, kNaN);
  if (curves.empty()) return {m, sd};
  for (int k = 0; k < kCyclePoints; ++k) {
    double s = 0, s2 = 0;
    for (const auto& c : curves) s += c[k];
    const double mu = s / curves.size();
    for (const auto& c : curves) s2 += (c[k] - mu) * (c[k] - mu);
    m[k] = mu;
    sd[k] = curves.size() > 1 ? std::sqrt(s2 / (curves.size() - 1)) : 0.0;
  }
  return {m, sd};
}

class TorquesSuite : public Suite {
 public:
  explicit TorquesSuite(ExperimentSuiteOptions o) : m_o(std::move(o)) {}
  std::string getName() const override { return "torques"; }
  std::string getDescription() const override {
    return "hip torques over random 200-800 N pushes at 30 % of the gait cycle: human, human + device, device";
  }
  SuiteResult run(const Thresholds& th) const override {
    const Paths p = resolvePaths(m_o);
    SuiteResult res;
    Section s;
    s.id = "torques";
    s.title = "Hip torques after pushes, with and without the recovery device";
    s.citation = kCitation;
    s.paragraphs.push_back(fmt::format(
        "Paper (Fig. 9): over 50 trials with random 200-800 N pushes at 30 % of the gait cycle, the hip torques of "
        "the human with the recovery policy keep the profile of the human alone (minor modifications, no large "
        "impulse), and the device's torque never exceeds its 30 N m limit. Here: {} trials, magnitudes uniform in "
        "[{}, {}] N, directions uniform in [-{}, {}] deg (0 forward, + left), {} ms, at {} % of the left gait cycle "
        "(left heel strike to the next, from the walk's own ground forces; the same pushes for both cases, seed {}). "
        "Curves span that unpushed cycle; trials that fall before its end are left out of the means.",
        m_o.torque_trials, m_o.torque_min_N, m_o.torque_max_N, m_o.torque_direction_max_deg,
        m_o.torque_direction_max_deg, m_o.torque_push_duration * 1000, m_o.torque_phase_pct, m_o.seed));
    std::string walk_err, dev_err;
    const auto walker = tryWalker(p.walk, &walk_err);
    const auto device = tryDevice(p.device, &dev_err);
    s.checks.push_back(inputCheck(th, "torques.walking_policy", "walking policy " + p.walk, walk_err));
    s.checks.push_back(inputCheck(th, "torques.device", "recovery device " + p.device, dev_err));
    std::mt19937_64 rng(m_o.seed);
    std::uniform_real_distribution<double> mag(m_o.torque_min_N, m_o.torque_max_N);
    std::uniform_real_distribution<double> dir(-m_o.torque_direction_max_deg, m_o.torque_direction_max_deg);
    std::vector<std::pair<double, double>> draws;
    for (int i = 0; i < m_o.torque_trials; ++i) {
      const double a = mag(rng);
      draws.emplace_back(a, dir(rng) / kRadToDeg);
    }
    auto trials = [&](const WalkingScene& scene, const std::string& tag, std::string* err) -> std::optional<TorqueTrials> {
      try {
        const PushOnset onset = scene.findPushOnset(PushTiming::LeftGaitCycle, m_o.torque_phase_pct, m_o.region.warmup);
        std::vector<model::Push> pushes;
        for (const auto& [a, d] : draws) pushes.push_back(model::Push{a, d, onset.time, m_o.torque_push_duration});
        TorqueTrials t = runTorqueTrials(scene, pushes, onset, m_o.region.threads);
        s.metrics.push_back({"torques." + tag + ".survived", static_cast<double>(t.survived), "1",
                             fmt::format("trials still up at the end of the pushed cycle ({:.3f}-{:.3f} s, push at {:.3f} s)",
                                         onset.interval_start, onset.interval_end, onset.time)});
        return t;
      } catch (const InputError& e) {
        *err = e.what();
        return std::nullopt;
      }
    };
    std::optional<TorqueTrials> alone, with;
    if (walker) {
      std::string e1;
      alone = trials(WalkingScene(walker, nullptr), "human_alone", &e1);
      s.checks.push_back(inputCheck(th, "torques.trials_without_device", "the trials without a device can be run", e1));
      if (device) {
        std::string e2;
        with = trials(WalkingScene(walker, device), "with_device", &e2);
        s.checks.push_back(inputCheck(th, "torques.trials_with_device", "the trials with the device can be run", e2));
      }
    }
    const double limit = device ? device->config.torque_limit : 30.0;
    const char* legName[2] = {"left", "right"};
    for (int leg = 0; leg < 2; ++leg) {
      std::vector<std::vector<double>> ha, hw, dv;
      if (alone)
        for (const auto& c : alone->human) ha.push_back(c[leg]);
      if (with)
        for (std::size_t i = 0; i < with->human.size(); ++i) {
          std::vector<double> sum(kCyclePoints);
          for (int k = 0; k < kCyclePoints; ++k) sum[k] = with->human[i][leg][k] + with->device[i][leg][k];
          hw.push_back(sum);
          dv.push_back(with->device[i][leg]);
        }
      const auto [ma, sa] = meanSd(ha);
      const auto [mw, sw] = meanSd(hw);
      const auto [md, sd] = meanSd(dv);
      OutputTable t;
      t.relative_path = fmt::format("curves/hip_torques_{}.csv", legName[leg]);
      t.columns = {"pct", "human_alone_mean_Nm", "human_alone_sd_Nm", "human_with_device_mean_Nm",
                   "human_with_device_sd_Nm", "device_mean_Nm", "device_sd_Nm"};
      std::vector<double> pct(kCyclePoints);
      for (int k = 0; k < kCyclePoints; ++k) pct[k] = k;
      t.values = {pct, ma, sa, mw, sw, md, sd};
      if (!ha.empty() || !hw.empty()) {
        Figure f;
        f.stem = fmt::format("torques_hip_{}", legName[leg]);
        f.title = fmt::format("{} hip flexion torque after a push (mean, 3 sigma)", legName[leg]);
        f.caption = fmt::format("Blue: human alone ({} trials). Red: human plus device ({} trials). Green: the device "
                                "alone. Bands: mean +- 3 SD. Dashed: the device's +-{} N m limit. Flexion +.",
                                ha.size(), hw.size(), limit);
        DataBlock b;
        b.name = "hip";
        b.columns = t.columns;
        b.values = t.values;
        f.data.push_back(b);
        std::string plot = fmt::format(
            "set xlabel '% of the left gait cycle (left heel strike to the next)'\nset ylabel 'hip flexion torque "
            "(N m)'\nset key top right\nplot ");
        bool first = true;
        auto add = [&](int col, const char* colour, const std::string& title) {
          plot += fmt::format("{}$hip using 1:(${}-3*${}):(${}+3*${}) with filledcurves fc rgb '{}' fs transparent solid "
                              "0.2 notitle, $hip using 1:{} with lines lw 2 lc rgb '{}' title '{}'",
                              first ? "" : ", ", col, col + 1, col, col + 1, colour, col, colour, title);
          first = false;
        };
        if (!ha.empty()) add(2, "#1f4e9c", "human alone");
        if (!hw.empty()) {
          add(4, "#c0392b", "human + device");
          add(6, "#27ae60", "device");
        }
        plot += fmt::format(", {} with lines dt 2 lc rgb '#27ae60' title 'device limit', -{} with lines dt 2 lc rgb "
                            "'#27ae60' notitle",
                            limit, limit);
        f.gnuplot = plot;
        s.figures.push_back(f);
      }
      res.tables.push_back(t);
      // Profile change: RMS of the mean difference relative to the range of the human-alone mean.
      double change = kNaN;
      if (!ha.empty() && !hw.empty()) {
        double ss = 0, lo = ma[0], hi = ma[0];
        for (int k = 0; k < kCyclePoints; ++k) {
          ss += (mw[k] - ma[k]) * (mw[k] - ma[k]);
          lo = std::min(lo, ma[k]);
          hi = std::max(hi, ma[k]);
        }
        change = hi > lo ? 100.0 * std::sqrt(ss / kCyclePoints) / (hi - lo) : kNaN;
      }
      Check c = th.makeCheck(fmt::format("torques.{}.profile_change", legName[leg]), "hip_torque_profile_change", change,
                             fmt::format("RMS difference of the mean {} hip torque with and without the device over the "
                                         "cycle, relative to the range of the mean without",
                                         legName[leg]));
      s.paragraphs.push_back(
          std::isnan(change)
              ? fmt::format("Ours ({} hip): the profile change cannot be computed ({}); not compared with the paper, "
                            "counts as failed.",
                            legName[leg], !walker ? "walking policy missing" : !device ? "device missing"
                                                                                       : "no surviving trials in a case")
              : fmt::format("Ours ({} hip): the mean torque with the device differs from the human alone by {:.1f} % "
                            "of its range (RMS); this {} with the paper's 'no significant change' (band {}).",
                            legName[leg], change, agreeWord(c.pass), c.formatThreshold()));
      s.checks.push_back(c);
    }
    const double peak = with ? with->max_device_torque : kNaN;
    Check pc = th.makeCheck("torques.device_peak", "device_hip_torque_peak", peak,
                            "largest |device torque| in any trial (paper: never above the 30 N m limit)");
    s.paragraphs.push_back(std::isnan(peak) ? "Ours: the device's peak torque cannot be computed (no device trials); "
                                              "counts as failed."
                                            : fmt::format("Ours: the device's largest torque in any trial is {:.1f} N m; "
                                                          "this {} with the paper.",
                                                          peak, agreeWord(pc.pass)));
    s.checks.push_back(pc);
    res.sections.push_back(std::move(s));
    return res;
  }

 private:
  ExperimentSuiteOptions m_o;
};

// ---- design ---------------------------------------------------------------------------------------

class DesignSuite : public Suite {
 public:
  DesignSuite(ExperimentSuiteOptions o, std::shared_ptr<RegionMemo> memo) : m_o(std::move(o)), m_memo(std::move(memo)) {}
  std::string getName() const override { return "design"; }
  std::string getDescription() const override {
    return "stability regions of six devices: imu / encoder / imu+encoder x sagittal / sagittal+frontal";
  }
  SuiteResult run(const Thresholds& th) const override {
    const Paths p = resolvePaths(m_o);
    SuiteResult res;
    Section s;
    s.id = "design";
    s.title = "Six device designs: sensors and actuation";
    s.citation = kCitation;
    RegionExperimentOptions ro = m_o.region;
    ro.timing = PushTiming::LeftSwing;
    ro.phase_pct = m_o.stability_phase_pct;
    s.paragraphs.push_back(fmt::format(
        "Paper (Fig. 10): frontal actuation enlarges the stability region in all directions compared with sagittal "
        "only; the IMU matters more than the hip encoders; IMU and encoders together are best. Devices from {}/"
        "recovery-SENSORS-ACTUATION; pushes at {} % of the left swing; {}",
        p.root, ro.phase_pct, regionSettings(ro)));
    const int K = m_o.design_onsets;
    if (K > 1)
      s.paragraphs.push_back(fmt::format(
          "Each region is computed at {} successive left swings, each from its own saved walking state (one saved state "
          "is one sample: validation/README.md). The findings compare the mean areas and, per direction, the mean "
          "boundaries; the figures show the first onset.",
          K));
    std::string walk_err, onset_error;
    const auto walker = tryWalker(p.walk, &walk_err);
    s.checks.push_back(inputCheck(th, "design.walking_policy", "walking policy " + p.walk, walk_err));
    const std::vector<double> warmups =
        walker ? onsetWarmups(walker, ro, K, "--design-onsets", &onset_error) : std::vector<double>{ro.warmup};
    if (K > 1 && walker)
      s.checks.push_back(inputCheck(th, "design.onsets", fmt::format("the walk has {} successive left swings", K), onset_error));
    // One scene's regions at every onset, with their metrics, checks and tables (leaf: "no_device" or the design's
    // tag); empty, with *why, if one cannot be computed.
    auto regionsAtOnsets = [&](const WalkingScene& scene, const std::string& dir, const std::string& leaf,
                               const std::string& check_leaf, const std::string& label, const std::string& what,
                               std::string* why) {
      std::vector<StabilityRegion> out;
      if (static_cast<int>(warmups.size()) < K) {
        *why = "too few left swings for " + std::to_string(K) + " onsets";
        return out;
      }
      for (std::size_t k = 0; k < warmups.size(); ++k) {
        RegionExperimentOptions rk = ro;
        rk.warmup = warmups[k];
        const RegionAttempt a = m_memo->get(scene, p.walk, dir, rk);
        const std::string pre = onsetPrefix("design", k), on = k == 0 ? "" : fmt::format(", onset {}", k + 1);
        s.checks.push_back(inputCheck(th, pre + "." + check_leaf, "the region of " + what + on + " can be computed", a.error));
        if (!a.result) {
          *why = "region of " + what + on + " not computable";
          return std::vector<StabilityRegion>{};
        }
        addRegionMetrics(s, th, pre + "." + leaf, label + on, *a.result, a.reused);
        res.tables.push_back(regionTable(slug(pre) + "_" + leaf, a.result->region));
        out.push_back(a.result->region);
      }
      return out;
    };
    // The walker alone, against which each design's region is measured (the stability suite's, when it ran).
    std::vector<StabilityRegion> alone;
    if (walker) {
      const WalkingScene scene(walker, nullptr);
      std::string why;
      alone = regionsAtOnsets(scene, "", "no_device", "region_without_device", "walking policy alone",
                              "the walking policy alone", &why);
    }
    const std::vector<std::string> sensors{"imu", "encoder", "imu+encoder"};
    const std::vector<std::string> actuations{"sagittal", "sagittal+frontal"};
    std::map<std::pair<std::string, std::string>, std::vector<StabilityRegion>> at;  // by design, one per onset
    std::map<std::pair<std::string, std::string>, OnsetMean> got;
    std::map<std::pair<std::string, std::string>, std::string> missing;
    for (const auto& act : actuations)
      for (const auto& sen : sensors) {
        const std::string dir = getDeviceDir(p.root, sen, act);
        const std::string tag = slug(sen + "_" + act);
        std::string err;
        const auto device = tryDevice(dir, &err);
        s.checks.push_back(inputCheck(th, "design." + tag + ".device", "recovery device " + dir, err));
        if (!device) {
          missing[{sen, act}] = dir + " missing or unusable";
          continue;
        }
        if (!walker) {
          missing[{sen, act}] = "walking policy missing";
          continue;
        }
        const WalkingScene scene(walker, device);
        std::string why;
        std::vector<StabilityRegion> rs = regionsAtOnsets(scene, dir, tag, tag + ".region", sen + ", " + act, dir, &why);
        if (rs.empty()) {
          missing[{sen, act}] = why;
          continue;
        }
        std::vector<double> changes;
        for (std::size_t k = 0; k < rs.size() && alone.size() == rs.size(); ++k) {
          if (alone[k].area_N2 <= 0) break;
          changes.push_back(100.0 * (rs[k].area_N2 / alone[k].area_N2 - 1.0));
          s.metrics.push_back({onsetPrefix("design", k) + "." + tag + ".area_change_vs_no_device", changes.back(), "%",
                               "change of the region's area against the walker alone, " + sen + ", " + act +
                                   (k == 0 ? std::string() : fmt::format(", onset {}", k + 1))});
        }
        if (K > 1 && static_cast<int>(changes.size()) == K) {
          const SampleSummary c = summarize(changes);
          s.metrics.push_back({"design." + tag + ".area_change_vs_no_device_mean", c.mean, "%",
                               fmt::format("mean of the area changes at {} onsets, {}, {}", K, sen, act)});
          s.metrics.push_back({"design." + tag + ".area_change_vs_no_device_sd", c.sd, "%",
                               fmt::format("their sample standard deviation ({} onsets)", K)});
        }
        got[{sen, act}] = meanOverOnsets(rs);
        at[{sen, act}] = std::move(rs);
      }
    {
      const std::string mean = K > 1 ? fmt::format("mean (SD) over {} onsets", K) : std::string();
      auto area = [&](const OnsetMean& m) {
        return K > 1 ? fmt::format("{:.4g} ({:.2g}) N^2", m.area_N2, m.area_sd_N2) : fmt::format("{:.4g} N^2", m.area_N2);
      };
      const std::optional<OnsetMean> alone_mean = alone.empty() ? std::nullopt : std::optional<OnsetMean>(meanOverOnsets(alone));
      std::string areas = alone_mean ? fmt::format("Ours, areas{}: no device {}", K > 1 ? ", " + mean : "", area(*alone_mean))
                                     : std::string("Ours, areas (the region without a device could not be computed)");
      for (const auto& act : actuations)
        for (const auto& sen : sensors) {
          const auto it = got.find({sen, act});
          if (it == got.end()) continue;
          areas += fmt::format("; {}, {} {}", sen, act, area(it->second));
          if (alone_mean && alone_mean->area_N2 > 0)
            areas += fmt::format(" ({:+.1f} %)", 100.0 * (it->second.area_N2 / alone_mean->area_N2 - 1.0));
        }
      s.paragraphs.push_back(areas + ".");
    }
    for (const auto& act : actuations) {
      std::vector<NamedRegion> drawn;
      if (!alone.empty()) drawn.push_back({"no device", alone.front()});
      for (const auto& sen : sensors)
        if (at.count({sen, act})) drawn.push_back({sen, at[{sen, act}].front()});
      if (!drawn.empty())
        s.figures.push_back(makeStabilityRegionFigure(drawn, "design_" + slug(act), "Stability region, " + act + " actuation"));
    }
    auto need = [&](std::initializer_list<std::pair<std::string, std::string>> keys, std::string* why) {
      for (const auto& k : keys)
        if (!got.count(k)) {
          *why = k.first + "/" + k.second + ": " + (missing.count(k) ? missing[k] : std::string("not computed"));
          return false;
        }
      return true;
    };
    auto addFinding = [&](const std::string& name, const std::string& finding, bool computable, bool holds,
                          const std::string& ours, const std::string& why) {
      Check c = th.makeBoolCheck("design." + name, "paper_finding_reproduced", computable && holds,
                                 finding + (computable ? "" : " (cannot be computed: " + why + ")"));
      s.paragraphs.push_back(computable ? fmt::format("{}: ours {}; this {} with the paper.", finding, ours, agreeWord(holds))
                                        : fmt::format("{}: cannot be computed ({}); counts as failed.", finding, why));
      s.checks.push_back(c);
    };
    const double res_N = ro.resolution_N;
    for (const auto& sen : sensors) {
      std::string why;
      const bool ok = need({{sen, "sagittal"}, {sen, "sagittal+frontal"}}, &why);
      bool holds = false;
      std::string ours;
      if (ok) {
        const auto& a = got[{sen, "sagittal"}];
        const auto& b = got[{sen, "sagittal+frontal"}];
        int worse = 0;
        for (std::size_t i = 0; i < a.max_survived_N.size(); ++i)
          if (b.max_survived_N[i] < a.max_survived_N[i] - res_N) ++worse;
        holds = worse == 0 && b.area_N2 > a.area_N2;
        ours = fmt::format("area {:.0f} -> {:.0f} N^2 ({:+.1f} %), smaller in {} of {} directions (beyond the {} N resolution)",
                           a.area_N2, b.area_N2, a.area_N2 > 0 ? 100 * (b.area_N2 / a.area_N2 - 1) : kNaN, worse,
                           a.max_survived_N.size(), res_N);
      }
      addFinding("frontal_enlarges." + slug(sen), "Frontal actuation enlarges the region in all directions (" + sen + ")",
                 ok, holds, ours, why);
    }
    for (const auto& act : actuations) {
      std::string why;
      bool ok = need({{"imu", act}, {"encoder", act}}, &why);
      addFinding("imu_over_encoder." + slug(act), "The IMU matters more than the encoders (" + act + ")", ok,
                 ok && got[{"imu", act}].area_N2 > got[{"encoder", act}].area_N2,
                 ok ? fmt::format("IMU {:.0f} N^2, encoder {:.0f} N^2", got[{"imu", act}].area_N2,
                                  got[{"encoder", act}].area_N2)
                    : "",
                 why);
      ok = need({{"imu", act}, {"encoder", act}, {"imu+encoder", act}}, &why);
      addFinding("both_best." + slug(act), "IMU and encoders together are best (" + act + ")", ok,
                 ok && got[{"imu+encoder", act}].area_N2 >= std::max(got[{"imu", act}].area_N2, got[{"encoder", act}].area_N2),
                 ok ? fmt::format("IMU+encoder {:.0f} N^2", got[{"imu+encoder", act}].area_N2) : "", why);
    }
    res.sections.push_back(std::move(s));
    return res;
  }

 private:
  ExperimentSuiteOptions m_o;
  std::shared_ptr<RegionMemo> m_memo;
};

}  // namespace

std::string getDeviceDir(const std::string& root, const std::string& sensors, const std::string& actuation) {
  return root + "/recovery-" + sensors + "-" + actuation;
}

std::vector<std::shared_ptr<const Suite>> makeExperimentSuites(const ExperimentSuiteOptions& o) {
  auto memo = std::make_shared<RegionMemo>();
  return {std::make_shared<StabilitySuite>(o, memo), std::make_shared<TimingSuite>(o, memo),
          std::make_shared<TorquesSuite>(o), std::make_shared<DesignSuite>(o, memo)};
}

}  // namespace exoguard::validation
