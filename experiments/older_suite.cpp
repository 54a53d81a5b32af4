// The `older` suite of `exoguard validate` (the fall-prevention issue): the young and the older person,
// each with its own walker and default device, with and without the device, at several onsets. The
// device is meant for older adults: does it help them more than it helps the young?
#include "experiments/suite_support.h"
#include "validation/bootstrap.h"

namespace exoguard::validation {

namespace {

using namespace suite_support;

class OlderSuite : public Suite {
 public:
  OlderSuite(ExperimentSuiteOptions o, std::shared_ptr<RegionMemo> memo) : m_o(std::move(o)), m_memo(std::move(memo)) {}
  std::string getName() const override { return "older"; }
  std::string getDescription() const override {
    return "the young and the older person with and without the default device: the device's gain for each";
  }

  /// One person's paired regions at the onsets: areas without and with the device (empty, with *why, if any
  /// region cannot be computed).
  struct Person {
    std::string label, walk, device;
    std::vector<double> without, with;
    std::string why;
  };

  SuiteResult run(const Thresholds& th) const override {
    const Paths p = resolvePaths(m_o);
    SuiteResult res;
    Section s;
    s.id = "older";
    s.title = "The young and the older person, with and without the device";
    s.citation = kCitation;
    RegionExperimentOptions ro = m_o.region;
    ro.timing = PushTiming::LeftSwing;
    ro.phase_pct = m_o.stability_phase_pct;
    const int K = m_o.older_onsets;
    s.paragraphs.push_back(fmt::format(
        "The paper's device is meant for older adults but was evaluated on one simulated person. Here each person walks "
        "with the walker trained for it (the young: {}; the older, weaker and slower: {}) and wears its own default "
        "device (imu+encoder, sagittal); pushes at {} % of the left swing at {} successive left swings, each pair from its "
        "own saved walking state; {} Each change is paired over the onsets with a bootstrap 95 % interval; the older "
        "person's gain minus the young's has one from both sets resampled independently.",
        p.walk, olderWalk(), ro.phase_pct, K, regionSettings(ro)));
    Person young{"young", p.walk, p.device, {}, {}, ""};
    Person older{"older", olderWalk(), olderDevice(), {}, {}, ""};
    std::vector<NamedRegion> drawn;
    for (Person* who : {&young, &older}) measure(*who, ro, K, th, s, res, drawn);
    std::optional<BootstrapInterval> gy, go;
    for (Person* who : {&young, &older}) {
      if (!who->why.empty()) continue;
      const BootstrapInterval g = bootstrapPairedRelativeChange(who->without, who->with);
      (who == &young ? gy : go) = g;
      const std::string pre = "older." + who->label;
      s.metrics.push_back({pre + ".area_change", g.estimate, "%",
                           fmt::format("change of the {} person's mean area with the device, paired over {} onsets", who->label, K)});
      s.metrics.push_back({pre + ".area_change_ci_low", g.low, "%", "its bootstrap 95 % interval, low end"});
      s.metrics.push_back({pre + ".area_change_ci_high", g.high, "%", "its high end"});
      const BootstrapInterval a = bootstrapMean(who->without);
      s.metrics.push_back({pre + ".no_device.area_mean", a.estimate, "N^2",
                           fmt::format("mean area of the {} person alone over {} onsets", who->label, K)});
      s.metrics.push_back({pre + ".no_device.area_mean_ci_low", a.low, "N^2", "its bootstrap 95 % interval, low end"});
      s.metrics.push_back({pre + ".no_device.area_mean_ci_high", a.high, "N^2", "its high end"});
    }
    std::optional<BootstrapInterval> diff;
    if (gy && go) {
      diff = bootstrapChangeDifference(young.without, young.with, older.without, older.with);
      s.metrics.push_back({"older.gain_difference", diff->estimate, "%",
                           "the older person's area change with the device minus the young person's (percentage points)"});
      s.metrics.push_back({"older.gain_difference_ci_low", diff->low, "%", "its bootstrap 95 % interval, low end"});
      s.metrics.push_back({"older.gain_difference_ci_high", diff->high, "%", "its high end"});
      s.paragraphs.push_back(fmt::format(
          "Ours: mean area alone {:.4g} N^2 (young) and {:.4g} N^2 (older); with the device {:+.1f} % (interval {:+.1f} to "
          "{:+.1f} %) for the young and {:+.1f} % ({:+.1f} to {:+.1f} %) for the older person; the older person's gain is "
          "{:+.1f} points larger (interval {:+.1f} to {:+.1f}). Each of the {} onsets' regions is in the tables.",
          bootstrapMean(young.without).estimate, bootstrapMean(older.without).estimate, gy->estimate, gy->low, gy->high,
          go->estimate, go->low, go->high, diff->estimate, diff->low, diff->high, K));
    } else {
      s.paragraphs.push_back(fmt::format("Ours: the comparison cannot be made: {}. It counts as failed.",
                                         !young.why.empty() ? "young: " + young.why : "older: " + older.why));
    }
    s.checks.push_back(th.makeCheck("older.gain_difference", "older_gain_difference", diff ? diff->estimate : kNaN,
                                    "the device's area change for the older person minus the young person's (the "
                                    "fall-prevention issue: a larger relative gain for the older)"));
    if (!drawn.empty())
      s.figures.push_back(makeStabilityRegionFigure(drawn, "older_regions", "Stability regions, young and older, first onset"));
    res.sections.push_back(std::move(s));
    return res;
  }

 private:
  std::string olderWalk() const {
    return m_o.older_walk_policy.empty() ? dataPath("trained/walk-older") : m_o.older_walk_policy;
  }
  std::string olderDevice() const {
    if (!m_o.older_device.empty()) return m_o.older_device;
    return getDeviceDir(m_o.older_device_root.empty() ? dataPath("trained/older") : m_o.older_device_root, "imu+encoder",
                        "sagittal");
  }

  void measure(Person& who, const RegionExperimentOptions& ro, int K, const Thresholds& th, Section& s, SuiteResult& res,
               std::vector<NamedRegion>& drawn) const {
    std::string walk_err, dev_err, onset_err;
    // The walker runs on the person it was trained for: no --human-profile override here.
    const auto walker = tryWalker(who.walk, &walk_err);
    const auto device = tryDevice(who.device, &dev_err);
    const std::string pre = "older." + who.label;
    s.checks.push_back(inputCheck(th, pre + ".walking_policy", "walking policy " + who.walk, walk_err));
    s.checks.push_back(inputCheck(th, pre + ".device", "recovery device " + who.device, dev_err));
    if (!walker || !device) {
      who.why = !walker ? "walking policy " + who.walk + " missing or unusable" : "device " + who.device + " missing or unusable";
      return;
    }
    const std::vector<double> warmups = onsetWarmups(walker, ro, K, "--older-onsets", &onset_err, unpoweredExoOf(device));
    if (static_cast<int>(warmups.size()) < K) {
      s.checks.push_back(inputCheck(th, pre + ".onsets", fmt::format("the walk has {} successive left swings", K), onset_err));
      who.why = onset_err;
      return;
    }
    const WalkingScene alone(walker, nullptr, unpoweredExoOf(device)), assisted(walker, device);
    for (std::size_t k = 0; k < warmups.size(); ++k) {
      RegionExperimentOptions rk = ro;
      rk.warmup = warmups[k];
      const RegionAttempt a = m_memo->get(alone, who.walk, "", rk), b = m_memo->get(assisted, who.walk, who.device, rk);
      const std::string on = onsetPrefix(pre, k);
      if (!a.result || !b.result) {
        who.why = fmt::format("onset {}: {}", k + 1, !a.result ? a.error : b.error);
        s.checks.push_back(inputCheck(th, on + ".regions", "the regions can be computed", who.why));
        return;
      }
      addRegionMetrics(s, th, on + ".no_device", who.label + " person alone" + (k ? fmt::format(", onset {}", k + 1) : ""),
                       *a.result, a.reused);
      addRegionMetrics(s, th, on + ".with_device", who.label + " person with the device" + (k ? fmt::format(", onset {}", k + 1) : ""),
                       *b.result, b.reused);
      res.tables.push_back(regionTable(slug(on) + "_no_device", a.result->region));
      res.tables.push_back(regionTable(slug(on) + "_with_device", b.result->region));
      who.without.push_back(a.result->region.area_N2);
      who.with.push_back(b.result->region.area_N2);
      if (k == 0) {
        drawn.push_back({who.label + ", no device", a.result->region});
        drawn.push_back({who.label + ", with device", b.result->region});
      }
    }
    if (!(bootstrapMean(who.without).estimate > 0)) who.why = "the region without the device has zero area";
  }

  ExperimentSuiteOptions m_o;
  std::shared_ptr<RegionMemo> m_memo;
};

}  // namespace

std::shared_ptr<const Suite> suite_support::makeOlderSuite(const ExperimentSuiteOptions& o, std::shared_ptr<RegionMemo> memo) {
  return std::make_shared<OlderSuite>(o, std::move(memo));
}

}  // namespace exoguard::validation
