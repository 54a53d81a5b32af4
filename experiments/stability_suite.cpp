// The `stability` suite of `exoguard validate`: the paper's Fig. 6, stability regions with and without the device.
#include "experiments/suite_support.h"
#include "validation/bootstrap.h"

namespace exoguard::validation {

namespace {

using namespace suite_support;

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
    const auto walker = tryWalker(p.walk, &walk_err, p.human_profile);
    const auto device = tryDevice(p.device, &dev_err);
    s.checks.push_back(inputCheck(th, "stability.walking_policy", "walking policy " + p.walk, walk_err));
    s.checks.push_back(inputCheck(th, "stability.device", "recovery device " + p.device, dev_err));
    std::vector<NamedRegion> drawn;
    std::optional<RegionExperimentResult> none, with;
    bool none_reused = false, with_reused = false;
    std::unique_ptr<WalkingScene> scene, dscene;
    if (walker) {
      scene = std::make_unique<WalkingScene>(walker, nullptr, unpoweredExoOf(device));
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
    if (none && with) {
      // One push to watch in 3-D: where the device moved the boundary out the most, halfway between the
      // two boundaries (a push it saves, if the search's boundaries hold for a single push); if it moved
      // none out, just beyond the walker's own boundary, forward.
      const auto& a = none->region.max_survived_N;
      const auto& b = with->region.max_survived_N;
      std::size_t best = 0;
      for (std::size_t i = 1; i < a.size(); ++i)
        if (b[i] - a[i] > b[best] - a[best]) best = i;
      const bool saved = !a.empty() && b[best] > a[best];
      std::size_t fwd = 0;
      for (std::size_t i = 1; i < a.size(); ++i)
        if (std::abs(none->region.directions_rad[i]) < std::abs(none->region.directions_rad[fwd])) fwd = i;
      if (!a.empty()) {
        const std::size_t i = saved ? best : fwd;
        const model::Push push{saved ? 0.5 * (a[i] + b[i]) : a[i] + std::max(ro.resolution_N, 0.1 * a[i]),
                               none->region.directions_rad[i], none->onset.time, ro.push_duration};
        try {
          s.motions.push_back(makeWithWithoutMotion(
              *scene, *dscene, push, push.start + push.duration + ro.settle, "viewer_stability",
              saved ? "the push halfway between the two boundaries where the device moved the boundary out the most"
                    : "a push just beyond the walker's own boundary, forward (the device moved no boundary out)"));
        } catch (const InputError& e) {
          s.skipped.push_back(std::string("the 3-D view of a push with and without the device: ") + e.what());
        }
      }
    }
    double gain = kNaN;
    if (none && with && none->region.area_N2 > 0) gain = 100.0 * (with->region.area_N2 / none->region.area_N2 - 1.0);
    // More onsets: the same pair at the next left swings, each from its own saved state.
    const int K = m_o.stability_onsets;
    std::vector<double> gains{gain};
    std::vector<double> areas_none, areas_with;  // per onset, for the intervals
    if (none && with) areas_none.push_back(none->region.area_N2), areas_with.push_back(with->region.area_N2);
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
        areas_none.push_back(a.result->region.area_N2);
        areas_with.push_back(b.result->region.area_N2);
      }
      s.checks.push_back(inputCheck(th, "stability.onsets", fmt::format("the regions at {} successive onsets", K), onset_error));
    }
    const SampleSummary gs = summarize(gains);
    const bool all_gains = static_cast<int>(gains.size()) == K && std::none_of(gains.begin(), gains.end(), [](double g) { return std::isnan(g); });
    // Over several onsets the tested change is that of the mean area, paired onset by onset, with its
    // bootstrap interval over the onsets (validation/README.md, "Intervals"): the mean of the per-onset
    // ratios would let one onset with a small region dominate.
    std::optional<BootstrapInterval> change;
    if (K > 1 && all_gains) {
      change = bootstrapPairedRelativeChange(areas_none, areas_with);
      for (const auto& [name, areas, what] : {std::tuple{"no_device", &areas_none, "walking policy alone"},
                                              std::tuple{"with_device", &areas_with, "with the device"}}) {
        const BootstrapInterval m = bootstrapMean(*areas);
        s.metrics.push_back({fmt::format("stability.{}.area_mean", name), m.estimate, "N^2",
                             fmt::format("mean area over {} onsets, {}", K, what)});
        s.metrics.push_back({fmt::format("stability.{}.area_mean_ci_low", name), m.low, "N^2",
                             fmt::format("its bootstrap 95 % interval, low end ({} onsets, {} resamples)", K, m.resamples)});
        s.metrics.push_back({fmt::format("stability.{}.area_mean_ci_high", name), m.high, "N^2", "its high end"});
      }
      s.metrics.push_back({"stability.area_change", change->estimate, "%",
                           fmt::format("change of the mean area with the device, paired over {} onsets", K)});
      s.metrics.push_back({"stability.area_change_ci_low", change->low, "%",
                           fmt::format("its bootstrap 95 % interval over the onsets, low end ({} resamples)", change->resamples)});
      s.metrics.push_back({"stability.area_change_ci_high", change->high, "%", "its high end"});
    }
    const double tested = K == 1 ? gain : change ? change->estimate : kNaN;
    if (K > 1 && all_gains) {
      s.metrics.push_back({"stability.onset1.area_gain", gain, "%", "change of the region's area with the device at onset 1"});
      s.metrics.push_back({"stability.area_gain_mean", gs.mean, "%", fmt::format("mean of the area changes at {} onsets", K)});
      s.metrics.push_back({"stability.area_gain_sd", gs.sd, "%", fmt::format("their sample standard deviation ({} onsets)", K)});
      s.metrics.push_back({"stability.onsets_with_gain", static_cast<double>(std::count_if(gains.begin(), gains.end(), [](double g) { return g > 0; })),
                           "1", fmt::format("onsets (of {}) at which the device enlarged the region", K)});
    }
    Check c = th.makeCheck("stability.area_gain", "device_region_area_gain", tested,
                           K == 1 ? "change of the region's area with the device (paper: +35 %)"
                                  : fmt::format("change of the mean area with the device over {} onsets (paper: +35 %)", K));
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
          "area changes {} (mean {:+.1f} %, sample SD {:.1f} %). The mean area changes by {:+.1f} % (bootstrap 95 % "
          "interval over the {} onsets {:+.1f} to {:+.1f} %); this {} with the paper's +35 % (accepted band {}).",
          K, each, gs.mean, gs.sd, change->estimate, K, change->low, change->high, agreeWord(c.pass), c.formatThreshold()));
    }
    s.checks.push_back(c);
    if (K > 1) {
      // An effect that an interval over too few onsets cannot tell from zero is not shown (fall-prevention issue).
      Check ci = th.makeCheck("stability.area_gain_ci_low", "device_region_area_gain_ci_low", change ? change->low : kNaN,
                              fmt::format("low end of the area change's bootstrap 95 % interval over {} onsets", K));
      s.checks.push_back(ci);
    }
    if (!drawn.empty())
      s.figures.push_back(makeStabilityRegionFigure(drawn, "stability_region_device", "Stability region with and without the device"));
    res.sections.push_back(std::move(s));
    return res;
  }

 private:
  ExperimentSuiteOptions m_o;
  std::shared_ptr<RegionMemo> m_memo;
};


}  // namespace

std::shared_ptr<const Suite> suite_support::makeStabilitySuite(const ExperimentSuiteOptions& o, std::shared_ptr<RegionMemo> memo) {
  return std::make_shared<StabilitySuite>(o, std::move(memo));
}

}  // namespace exoguard::validation
