// The `torques` suite of `exoguard validate`: the paper's Fig. 9, the hip torques of the walker and the device after pushes.
#include "experiments/suite_support.h"

namespace exoguard::validation {

namespace {

using namespace suite_support;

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
    const auto walker = tryWalker(p.walk, &walk_err, p.human_profile);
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
      alone = trials(WalkingScene(walker, nullptr, unpoweredExoOf(device)), "human_alone", &e1);
      s.checks.push_back(inputCheck(th, "torques.trials_without_device", "the trials without a device can be run", e1));
      if (device) {
        std::string e2;
        with = trials(WalkingScene(walker, device), "with_device", &e2);
        s.checks.push_back(inputCheck(th, "torques.trials_with_device", "the trials with the device can be run", e2));
      }
    }
    if (walker && device && alone && with && !draws.empty()) {
      // The first of the trials' pushes, with and without the device, to watch in 3-D (3 s past the push).
      try {
        const WalkingScene without(walker, nullptr, unpoweredExoOf(device)), assisted(walker, device);
        const PushOnset onset = without.findPushOnset(PushTiming::LeftGaitCycle, m_o.torque_phase_pct, m_o.region.warmup);
        const model::Push push{draws.front().first, draws.front().second, onset.time, m_o.torque_push_duration};
        s.motions.push_back(makeWithWithoutMotion(without, assisted, push, push.start + push.duration + 3.0, "viewer_torques",
                                                  "the first of the trials' pushes"));
      } catch (const InputError& e) {
        s.skipped.push_back(std::string("the 3-D view of a push with and without the device: ") + e.what());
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


}  // namespace

std::shared_ptr<const Suite> suite_support::makeTorquesSuite(const ExperimentSuiteOptions& o) {
  return std::make_shared<TorquesSuite>(o);
}

}  // namespace exoguard::validation
