// The `design` suite of `exoguard validate`: the paper's Fig. 10, the six device designs (sensors × actuation) compared.
#include "experiments/suite_support.h"

namespace exoguard::validation {

namespace {

using namespace suite_support;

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
    const auto walker = tryWalker(p.walk, &walk_err, p.human_profile);
    s.checks.push_back(inputCheck(th, "design.walking_policy", "walking policy " + p.walk, walk_err));
    // The walker alone wears the default design's exo (imu+encoder, sagittal) unpowered, as in the
    // stability suite, so that the two suites share its regions; the frontal exo has the same masses
    // (model_config.h). Without that device, the walker's own exo.
    std::string ref_err;
    const std::optional<model::ExoVariant> alone_exo =
        unpoweredExoOf(tryDevice(getDeviceDir(p.root, "imu+encoder", "sagittal"), &ref_err));
    const std::vector<double> warmups =
        walker ? onsetWarmups(walker, ro, K, "--design-onsets", &onset_error, alone_exo) : std::vector<double>{ro.warmup};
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
      const WalkingScene scene(walker, nullptr, alone_exo);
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

std::shared_ptr<const Suite> suite_support::makeDesignSuite(const ExperimentSuiteOptions& o, std::shared_ptr<RegionMemo> memo) {
  return std::make_shared<DesignSuite>(o, std::move(memo));
}

}  // namespace exoguard::validation
