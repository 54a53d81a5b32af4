// The `timing` suite of `exoguard validate`: the paper's Figs. 7-8, the stability region by the push's timing in the gait cycle.
#include "experiments/suite_support.h"

namespace exoguard::validation {

namespace {

using namespace suite_support;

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
    const auto walker = tryWalker(p.walk, &walk_err, p.human_profile);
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
          const std::vector<double> warmups = onsetWarmups(walker, ro, K, "--timing-onsets", &onset_error, unpoweredExoOf(device));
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


}  // namespace

std::shared_ptr<const Suite> suite_support::makeTimingSuite(const ExperimentSuiteOptions& o, std::shared_ptr<RegionMemo> memo) {
  return std::make_shared<TimingSuite>(o, std::move(memo));
}

}  // namespace exoguard::validation
