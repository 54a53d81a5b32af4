// Stability regions of a real simulated walker (validation/stability_experiment.h) on the interim
// walking policy tests/data/interim_walker (a frozen copy of an early walker, tests/data/interim_walker/README.md), kept cheap (3 directions, 200 N resolution, a 1.2 s settle):
// the push onset lies inside a left swing found from the walk's ground forces; the same region twice
// (one and two threads) is identical bit for bit; a higher resolution only refines it; a missing
// walking policy makes each experiment suite report a failed check naming the directory.
// Does not prove: that the interim policy's region resembles the paper's (it falls on its own ~1.6 s
// after the clip's first frame), nor anything about a recovery device (none is trained yet).
#define BOOST_TEST_MODULE experiments_stability_experiment
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "config/data_paths.h"
#include "config/input_error.h"
#include "experiments/experiment_suites.h"
#include "experiments/stability_experiment.h"
#include "experiments/suite_support.h"
#include "validation/thresholds.h"

namespace ev = exoguard::validation;

namespace {

const std::string kWalker = exoguard::dataPath("tests/data/interim_walker");

ev::RegionExperimentOptions cheapOptions() {
  ev::RegionExperimentOptions o;
  o.directions = 3;
  o.resolution_N = 200;
  o.max_magnitude_N = 1600;
  o.warmup = 0.0;
  o.settle = 1.2;  // the unpushed interim walker stays up ~1.6 s from the clip's first frame
  o.phase_pct = 30;
  return o;
}

// The experiment suites on the shipped walker and devices, cheaply: 3 directions, 400 N steps up to
// 2000 N, the first onset after 1 s of walking.
ev::ExperimentSuiteOptions shippedWalkerSuiteOptions() {
  ev::ExperimentSuiteOptions o;
  o.region = cheapOptions();
  o.region.warmup = 1.0;
  o.region.resolution_N = 400;
  o.region.ladder_step_N = 400;
  o.region.max_magnitude_N = 2000;
  o.region.threads = 2;
  return o;
}

void checkIdentical(const ev::StabilityRegion& a, const ev::StabilityRegion& b) {
  BOOST_TEST(a.directions_rad == b.directions_rad);
  BOOST_TEST(a.max_survived_N == b.max_survived_N);
  BOOST_TEST(a.evaluations_by_direction == b.evaluations_by_direction);
  BOOST_TEST(a.area_N2 == b.area_N2);
}

}  // namespace

BOOST_AUTO_TEST_CASE(onset_in_the_left_swing_and_the_region_is_reproducible) {
  auto walker = std::make_shared<const exoguard::learning::WalkerPolicy>(exoguard::learning::loadWalkerPolicy(kWalker));
  const ev::WalkingScene scene(walker, nullptr);
  const ev::LeftGaitEvents events = scene.findLeftGaitEvents(1.5);
  BOOST_REQUIRE(!events.toe_off.empty());
  BOOST_REQUIRE(!events.heel_strike.empty());
  ev::RegionExperimentOptions o = cheapOptions();
  const ev::PushOnset onset = scene.findPushOnset(ev::PushTiming::LeftSwing, o.phase_pct, o.warmup);
  // The interval is a left toe-off and the next left heel strike of the unpushed walk.
  BOOST_TEST(std::count(events.toe_off.begin(), events.toe_off.end(), onset.interval_start) == 1);
  BOOST_TEST(std::count(events.heel_strike.begin(), events.heel_strike.end(), onset.interval_end) == 1);
  BOOST_TEST(onset.interval_end > onset.interval_start);
  const double expected = onset.interval_start + 0.3 * (onset.interval_end - onset.interval_start);
  BOOST_TEST(std::abs(onset.time - expected) <= 0.001 + 1e-12);

  o.threads = 1;
  const ev::RegionExperimentResult a = ev::computeSceneStabilityRegion(scene, o);
  o.threads = 2;
  const ev::RegionExperimentResult b = ev::computeSceneStabilityRegion(scene, o);
  checkIdentical(a.region, b.region);
  BOOST_TEST(a.onset.time == onset.time);
  BOOST_TEST(a.region.directions_rad.size() == 3u);
  BOOST_TEST(a.exhaustive_grid_evaluations == 24);
  // A real walker: some push of at most 1600 N knocks it over, and some direction takes more than 0 N.
  double lo = 1e9, hi = 0;
  for (double m : a.region.max_survived_N) {
    lo = std::min(lo, m);
    hi = std::max(hi, m);
  }
  BOOST_TEST(lo < 1600.0);
  BOOST_TEST(hi > 0.0);
  // The 100 N bisection asks the 200 N one's questions first, then one more: it refines the answers
  // only if every branch answers the same as before.
  o.resolution_N = 100;
  const ev::RegionExperimentResult c = ev::computeSceneStabilityRegion(scene, o);
  for (std::size_t i = 0; i < 3; ++i) {
    BOOST_TEST(c.region.max_survived_N[i] >= a.region.max_survived_N[i]);
    BOOST_TEST(c.region.max_survived_N[i] <= a.region.max_survived_N[i] + 200.0);
  }
}

BOOST_AUTO_TEST_CASE(with_repeats_a_magnitude_survives_when_most_of_its_jittered_pushes_do) {
  auto walker = std::make_shared<const exoguard::learning::WalkerPolicy>(exoguard::learning::loadWalkerPolicy(kWalker));
  const ev::WalkingScene scene(walker, nullptr);
  ev::RegionExperimentOptions o = cheapOptions();
  o.repeats = 3;
  o.jitter_s = 0.02;
  o.threads = 2;
  const ev::RegionExperimentResult r = ev::computeSceneStabilityRegion(scene, o);
  // The same pushes one by one, from the same saved walk: at each direction's boundary most of the
  // three (onset, onset - 20 ms, onset + 20 ms) survive.
  const ev::PushBrancher brancher(scene, r.onset.time, 1);
  const double until = r.onset.time + o.jitter_s + o.push_duration + o.settle;
  int boundaries = 0;
  for (std::size_t i = 0; i < r.region.directions_rad.size(); ++i) {
    const double m = r.region.max_survived_N[i];
    if (m <= 0) continue;
    ++boundaries;
    int up = 0;
    for (double shift : {0.0, -0.02, 0.02}) {
      const auto b = brancher.branch({exoguard::model::Push{m, r.region.directions_rad[i], std::round((r.onset.time + shift) / 0.002) * 0.002,
                                                           o.push_duration}},
                                     until, false);
      up += !b.fell && !b.diverged;
    }
    BOOST_TEST_INFO("direction " << i << " at " << m << " N");
    BOOST_TEST(up >= 2);
  }
  BOOST_TEST(boundaries > 0);
  // Reproducible, and the options are checked: an even count or a jitter outside (0, 0.05] s.
  checkIdentical(r.region, ev::computeSceneStabilityRegion(scene, o).region);
  o.repeats = 2;
  BOOST_CHECK_THROW(ev::computeSceneStabilityRegion(scene, o), exoguard::InputError);
  o.repeats = 3;
  o.jitter_s = 0.2;
  BOOST_CHECK_THROW(ev::computeSceneStabilityRegion(scene, o), exoguard::InputError);
}

BOOST_AUTO_TEST_CASE(bad_options_are_input_errors) {
  auto walker = std::make_shared<const exoguard::learning::WalkerPolicy>(exoguard::learning::loadWalkerPolicy(kWalker));
  const ev::WalkingScene scene(walker, nullptr);
  ev::RegionExperimentOptions o = cheapOptions();
  o.directions = 2;
  BOOST_CHECK_THROW(ev::computeSceneStabilityRegion(scene, o), exoguard::InputError);
  o = cheapOptions();
  o.settle = 3.0;  // the interim walker falls on its own long before: no region by definition
  try {
    ev::computeSceneStabilityRegion(scene, o);
    BOOST_ERROR("no InputError for a settle time the unpushed walker does not survive");
  } catch (const exoguard::InputError& e) {
    BOOST_TEST(std::string(e.what()).find("without a push the walker falls") != std::string::npos, e.what());
  }
  BOOST_CHECK_THROW(ev::parsePushTiming("right-swing", "--phase-of"), exoguard::InputError);
  BOOST_CHECK_THROW(exoguard::learning::loadWalkerPolicy("/nonexistent/walk"), exoguard::InputError);
}

BOOST_AUTO_TEST_CASE(missing_policies_are_failed_checks_naming_the_directory) {
  ev::ExperimentSuiteOptions o;
  o.walk_policy = "/nonexistent/walk-policy";
  o.device_root = "/nonexistent/devices";
  o.region = cheapOptions();
  const ev::Thresholds th = ev::Thresholds::load(ev::Thresholds::getDefaultPath());
  const auto suites = ev::makeExperimentSuites(o);
  BOOST_TEST(suites.size() == 5u);
  for (const auto& suite : suites) {
    BOOST_TEST_CONTEXT(suite->getName()) {
      const ev::SuiteResult r = suite->run(th);
      BOOST_REQUIRE(!r.sections.empty());
      bool walker_named = false, device_named = false, finding_failed = false;
      for (const auto& c : r.sections[0].checks) {
        if (c.threshold == "experiment_inputs_available" && !c.pass) {
          walker_named |= c.description.find("/nonexistent/walk-policy") != std::string::npos;
          device_named |= c.description.find("/nonexistent/devices/recovery-") != std::string::npos;
        }
        if (c.threshold != "experiment_inputs_available" && !c.pass) finding_failed = true;
      }
      BOOST_TEST(walker_named);
      BOOST_TEST(device_named);
      BOOST_TEST(finding_failed);  // the comparison with the paper is failed, not skipped
    }
  }
}

namespace {
const ev::Metric* findMetric(const ev::Section& s, const std::string& name) {
  for (const auto& m : s.metrics)
    if (m.name == name) return &m;
  return nullptr;
}
}  // namespace

BOOST_AUTO_TEST_CASE(suites_of_one_run_compute_a_shared_region_once) {
  ev::ExperimentSuiteOptions o;
  o.walk_policy = kWalker;
  o.device_root = "/nonexistent/devices";  // only the walker-alone region can be computed
  o.region = cheapOptions();
  o.stability_phase_pct = o.region.phase_pct;
  const ev::Thresholds th = ev::Thresholds::load(ev::Thresholds::getDefaultPath());
  const auto suites = ev::makeExperimentSuites(o);
  BOOST_REQUIRE(suites.size() == 5u);
  BOOST_REQUIRE(suites[0]->getName() == "stability" && suites[3]->getName() == "design");
  const ev::SuiteResult stability = suites[0]->run(th);
  const ev::SuiteResult design = suites[3]->run(th);
  const ev::Metric* a = findMetric(stability.sections.at(0), "stability.no_device.area");
  const ev::Metric* b = findMetric(design.sections.at(0), "design.no_device.area");
  BOOST_REQUIRE(a && b);
  BOOST_TEST(a->value > 0.0);
  BOOST_TEST(a->value == b->value);
  const ev::Metric* wa = findMetric(stability.sections.at(0), "stability.no_device.wall_time");
  const ev::Metric* wb = findMetric(design.sections.at(0), "design.no_device.wall_time");
  BOOST_REQUIRE(wa && wb);
  BOOST_TEST(wa->description.find("reused") == std::string::npos);  // computed by the first suite
  BOOST_TEST(wb->description.find("reused") != std::string::npos);  // and taken by the second
  BOOST_TEST(wa->value == wb->value);
  // A new set of suites computes it again: the memo is of one run, not of the process.
  const auto again = ev::makeExperimentSuites(o);
  const ev::SuiteResult design2 = again[3]->run(th);
  const ev::Metric* wc = findMetric(design2.sections.at(0), "design.no_device.wall_time");
  BOOST_REQUIRE(wc);
  BOOST_TEST(wc->description.find("reused") == std::string::npos);
  BOOST_TEST(findMetric(design2.sections.at(0), "design.no_device.area")->value == a->value);
}

// The walker alone in a with/without comparison wears the device's exo unpowered: the scene dresses
// the person as told (the interim walker learned without an exo), and the suites' region memo keeps
// regions of differently dressed people apart.
BOOST_AUTO_TEST_CASE(the_walker_alone_wears_the_exo_it_is_given_unpowered) {
  auto walker = std::make_shared<const exoguard::learning::WalkerPolicy>(exoguard::learning::loadWalkerPolicy(kWalker));
  const ev::WalkingScene own(walker, nullptr), dressed(walker, nullptr, exoguard::model::ExoVariant::Sagittal);
  BOOST_TEST(walker->task.exo == "none");
  BOOST_TEST((own.getExoVariant() == exoguard::model::ExoVariant::None));
  BOOST_TEST((dressed.getExoVariant() == exoguard::model::ExoVariant::Sagittal));
  BOOST_TEST(dressed.getSystem().hasExo());
  ev::RegionExperimentOptions o = cheapOptions();
  o.settle = 1.0;  // dressed, the interim walker falls unpushed at 1.44 s
  ev::suite_support::RegionMemo memo;
  const ev::suite_support::RegionAttempt a = memo.get(own, kWalker, "", o);
  const ev::suite_support::RegionAttempt b = memo.get(dressed, kWalker, "", o);
  const ev::suite_support::RegionAttempt c = memo.get(dressed, kWalker, "", o);
  BOOST_REQUIRE_MESSAGE(a.result && b.result && c.result, a.error + " / " + b.error);
  BOOST_TEST(!b.reused);  // not the undressed walker's region
  BOOST_TEST(c.reused);
  BOOST_TEST(c.result->region.area_N2 == b.result->region.area_N2);
}

// `exoguard stability --onsets K` and `validate --stability-onsets K`: the K onsets lie in K
// successive left swings of the unpushed walk (the shipped walker, which walks on; the interim one
// falls in its second stride, so asking it for three is an input error).
BOOST_AUTO_TEST_CASE(successive_onsets_fall_in_successive_left_swings) {
  auto walker = std::make_shared<const exoguard::learning::WalkerPolicy>(exoguard::learning::loadWalkerPolicy(exoguard::dataPath("trained/walk")));
  const ev::WalkingScene scene(walker, nullptr);
  const std::vector<double> w = ev::successiveOnsetWarmups(scene, ev::PushTiming::LeftSwing, 30, 1.0, 3, "--onsets");
  BOOST_REQUIRE_EQUAL(w.size(), 3u);
  BOOST_TEST(w[0] == 1.0);
  const ev::LeftGaitEvents events = scene.findLeftGaitEvents(8.0);
  std::vector<std::ptrdiff_t> which;
  for (double x : w) {
    const ev::PushOnset o = scene.findPushOnset(ev::PushTiming::LeftSwing, 30, x);
    const auto it = std::find(events.toe_off.begin(), events.toe_off.end(), o.interval_start);
    BOOST_REQUIRE(it != events.toe_off.end());
    which.push_back(it - events.toe_off.begin());
    BOOST_TEST(o.time > o.interval_start);
    BOOST_TEST(o.time < o.interval_end);
  }
  BOOST_TEST(which[1] == which[0] + 1);
  BOOST_TEST(which[2] == which[1] + 1);
  BOOST_CHECK_THROW(ev::successiveOnsetWarmups(scene, ev::PushTiming::LeftSwing, 30, 1.0, 0, "--onsets"), exoguard::InputError);
  BOOST_CHECK_THROW(ev::successiveOnsetWarmups(scene, ev::PushTiming::LeftSwing, 30, 1.0, 21, "--onsets"), exoguard::InputError);
  auto interim = std::make_shared<const exoguard::learning::WalkerPolicy>(exoguard::learning::loadWalkerPolicy(kWalker));
  const ev::WalkingScene falls(interim, nullptr);
  BOOST_CHECK_THROW(ev::successiveOnsetWarmups(falls, ev::PushTiming::LeftSwing, 30, 0.0, 3, "--onsets"), exoguard::InputError);
}

BOOST_AUTO_TEST_CASE(sample_summary_of_areas) {
  const ev::SampleSummary s = ev::summarize({1.0, 2.0, 3.0, 4.0});
  BOOST_TEST(s.count == 4);
  BOOST_TEST(s.mean == 2.5);
  BOOST_TEST(std::abs(s.sd - std::sqrt(5.0 / 3.0)) < 1e-15);
  BOOST_TEST(s.min == 1.0);
  BOOST_TEST(s.max == 4.0);
  const ev::SampleSummary one = ev::summarize({7.0});
  BOOST_TEST(one.sd == 0.0);
  BOOST_TEST(one.mean == 7.0);
  BOOST_TEST(ev::summarize({}).count == 0);
}

// validate --stability-onsets 2 on the shipped walker and default device, cheaply (3 directions,
// 400 N steps): each onset's pair is reported and the paper check is made on the mean change.
BOOST_AUTO_TEST_CASE(the_stability_suite_at_two_onsets_checks_the_mean_change) {
  ev::ExperimentSuiteOptions o = shippedWalkerSuiteOptions();
  o.stability_onsets = 2;
  const ev::Thresholds th = ev::Thresholds::load(ev::Thresholds::getDefaultPath());
  const auto suites = ev::makeExperimentSuites(o);
  BOOST_REQUIRE(suites[0]->getName() == "stability");
  const ev::SuiteResult r = suites[0]->run(th);
  const ev::Section& s = r.sections.at(0);
  const ev::Metric* g1 = findMetric(s, "stability.onset1.area_gain");
  const ev::Metric* g2 = findMetric(s, "stability.onset2.area_gain");
  const ev::Metric* mean = findMetric(s, "stability.area_gain_mean");
  const ev::Metric* t1 = findMetric(s, "stability.no_device.push_time");
  const ev::Metric* t2 = findMetric(s, "stability.onset2.no_device.push_time");
  BOOST_REQUIRE(g1 && g2 && mean && t1 && t2);
  BOOST_TEST(t2->value > t1->value + 0.8);  // the next left swing, about a stride later
  BOOST_TEST(std::abs(mean->value - 0.5 * (g1->value + g2->value)) < 1e-9);
  const ev::Metric* a1 = findMetric(s, "stability.no_device.area");
  const ev::Metric* w1 = findMetric(s, "stability.with_device.area");
  BOOST_REQUIRE(a1 && w1);
  BOOST_TEST(std::abs(g1->value - 100.0 * (w1->value / a1->value - 1.0)) < 1e-9);
  // The check tests the change of the mean area (paired over the onsets), with its bootstrap interval.
  const ev::Metric* a2 = findMetric(s, "stability.onset2.no_device.area");
  const ev::Metric* w2 = findMetric(s, "stability.onset2.with_device.area");
  const ev::Metric* change = findMetric(s, "stability.area_change");
  const ev::Metric* lo = findMetric(s, "stability.area_change_ci_low");
  const ev::Metric* hi = findMetric(s, "stability.area_change_ci_high");
  BOOST_REQUIRE(a2 && w2 && change && lo && hi);
  BOOST_TEST(std::abs(change->value - 100.0 * ((w1->value + w2->value) / (a1->value + a2->value) - 1.0)) < 1e-9);
  // Two onsets: every resample is one of the pairs twice or both, so the interval runs between the two gains.
  BOOST_TEST(std::abs(lo->value - std::min(g1->value, g2->value)) < 1e-9);
  BOOST_TEST(std::abs(hi->value - std::max(g1->value, g2->value)) < 1e-9);
  bool checked = false, ci_checked = false;
  for (const auto& c : s.checks) {
    if (c.name == "stability.area_gain") {
      checked = true;
      BOOST_TEST(c.value == change->value);
    }
    if (c.name == "stability.area_gain_ci_low") {
      ci_checked = true;
      BOOST_TEST(c.value == lo->value);
      BOOST_TEST(c.pass == (lo->value >= 15.0));
    }
  }
  BOOST_TEST(checked);
  BOOST_TEST(ci_checked);
  BOOST_TEST(r.tables.size() == 4u);  // both regions at both onsets
}

// validate --timing-onsets 2 --design-onsets 2 on the shipped walker and devices, cheaply (3
// directions, 400 N steps, two timings): each timing's and each design's region is computed at two
// successive left swings, and the timing checks and the design findings take the mean areas.
BOOST_AUTO_TEST_CASE(the_timing_and_design_suites_at_two_onsets_use_the_mean_areas) {
  ev::ExperimentSuiteOptions o = shippedWalkerSuiteOptions();
  o.timing_onsets = 2;
  o.design_onsets = 2;
  o.timing_phases_pct = {30, 90};
  const ev::Thresholds th = ev::Thresholds::load(ev::Thresholds::getDefaultPath());
  const auto suites = ev::makeExperimentSuites(o);
  BOOST_REQUIRE(suites[1]->getName() == "timing" && suites[3]->getName() == "design");
  auto value = [](const ev::Section& s, const std::string& name) {
    const ev::Metric* m = findMetric(s, name);
    BOOST_REQUIRE_MESSAGE(m, "metric " << name);
    return m->value;
  };
  auto check = [](const ev::Section& s, const std::string& name) {
    for (const auto& c : s.checks)
      if (c.name == name) return c;
    BOOST_FAIL("check " << name);
    return ev::Check{};
  };
  const ev::SuiteResult timing = suites[1]->run(th);
  const ev::Section& t = timing.sections.at(0);
  double mean[2];
  int i = 0;
  for (const std::string tag : {"p30", "p90"}) {
    BOOST_TEST(check(t, "timing." + tag + ".onsets").pass);
    const double a1 = value(t, "timing." + tag + ".area"), a2 = value(t, "timing.onset2." + tag + ".area");
    mean[i] = value(t, "timing." + tag + ".area_mean");
    BOOST_TEST(std::abs(mean[i] - 0.5 * (a1 + a2)) <= 1e-9 * mean[i]);
    BOOST_TEST(value(t, "timing.onset2." + tag + ".push_time") > value(t, "timing." + tag + ".push_time") + 0.8);
    ++i;
  }
  BOOST_TEST(check(t, "timing.difference_30_90").value == 100.0 * (mean[0] - mean[1]) / mean[0]);
  BOOST_TEST(check(t, "timing.largest_at_30").pass == (mean[0] > mean[1]));
  BOOST_TEST(timing.tables.size() == 4u);  // two timings at two onsets

  const ev::SuiteResult design = suites[3]->run(th);
  const ev::Section& d = design.sections.at(0);
  BOOST_TEST(check(d, "design.onsets").pass);
  BOOST_TEST(value(d, "design.onset2.no_device.push_time") > value(d, "design.no_device.push_time") + 0.8);
  double area[2];
  i = 0;
  for (const std::string tag : {"imu_sagittal", "encoder_sagittal"}) {
    const double c1 = value(d, "design." + tag + ".area_change_vs_no_device");
    const double c2 = value(d, "design.onset2." + tag + ".area_change_vs_no_device");
    BOOST_TEST(std::abs(value(d, "design." + tag + ".area_change_vs_no_device_mean") - 0.5 * (c1 + c2)) < 1e-9);
    BOOST_TEST(std::abs(c2 - 100.0 * (value(d, "design.onset2." + tag + ".area") /
                                          value(d, "design.onset2.no_device.area") - 1.0)) < 1e-9);
    area[i++] = 0.5 * (value(d, "design." + tag + ".area") + value(d, "design.onset2." + tag + ".area"));
  }
  BOOST_TEST(check(d, "design.imu_over_encoder.sagittal").pass == (area[0] > area[1]));
  // The frontal finding compares the mean areas too (and the mean boundaries, direction by direction).
  const double frontal = 0.5 * (value(d, "design.imu_sagittal_frontal.area") + value(d, "design.onset2.imu_sagittal_frontal.area"));
  const std::string said = fmt::format("area {:.0f} -> {:.0f} N^2", area[0], frontal);
  BOOST_TEST(std::count_if(d.paragraphs.begin(), d.paragraphs.end(), [&](const std::string& p) {
               return p.rfind("Frontal actuation enlarges the region in all directions (imu)", 0) == 0 &&
                      p.find(said) != std::string::npos;
             }) == 1);
  BOOST_TEST(design.tables.size() == 14u);  // the walker alone and six devices at two onsets
}

// validate --suite older, cheaply: the shipped walker and default device as both people (so every older
// region is the young one, reused from the memo); the gain difference is then exactly 0 with an interval
// around it, and a missing older walker is a failed input check naming it.
BOOST_AUTO_TEST_CASE(the_older_suite_compares_each_persons_paired_gain) {
  ev::ExperimentSuiteOptions o = shippedWalkerSuiteOptions();
  o.older_onsets = 2;
  o.older_walk_policy = exoguard::dataPath("trained/walk");
  o.older_device = exoguard::dataPath("trained/recovery-imu+encoder-sagittal");
  const ev::Thresholds th = ev::Thresholds::load(ev::Thresholds::getDefaultPath());
  const auto suites = ev::makeExperimentSuites(o);
  BOOST_REQUIRE(suites.at(4)->getName() == "older");
  const ev::SuiteResult r = suites[4]->run(th);
  const ev::Section& s = r.sections.at(0);
  const ev::Metric* gy = findMetric(s, "older.young.area_change");
  const ev::Metric* go = findMetric(s, "older.older.area_change");
  const ev::Metric* d = findMetric(s, "older.gain_difference");
  const ev::Metric* lo = findMetric(s, "older.gain_difference_ci_low");
  const ev::Metric* hi = findMetric(s, "older.gain_difference_ci_high");
  BOOST_REQUIRE(gy && go && d && lo && hi);
  BOOST_TEST(gy->value == go->value);
  BOOST_TEST(d->value == 0.0);
  BOOST_TEST(lo->value <= 0.0);
  BOOST_TEST(hi->value >= 0.0);
  BOOST_TEST(r.tables.size() == 8u);  // each person's two regions at two onsets
  const ev::Metric* wall = findMetric(s, "older.older.no_device.wall_time");
  BOOST_TEST_INFO("the older person's regions are the young one's, reused");
  BOOST_TEST((wall == nullptr || wall->description.find("reused") != std::string::npos));
  o.older_walk_policy = "/nonexistent/older-walker";
  const ev::SuiteResult m = ev::makeExperimentSuites(o)[4]->run(th);
  bool named = false, failed = false;
  for (const auto& c : m.sections.at(0).checks) {
    named |= !c.pass && c.description.find("/nonexistent/older-walker") != std::string::npos;
    failed |= c.name == "older.gain_difference" && !c.pass;
  }
  BOOST_TEST(named);
  BOOST_TEST(failed);
}

