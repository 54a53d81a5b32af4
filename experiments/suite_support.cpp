#include "experiments/suite_support.h"
#include "controllers/motion_bodies.h"

namespace exoguard::validation::suite_support {

Paths resolvePaths(const ExperimentSuiteOptions& o) {
  Paths p;
  p.walk = o.walk_policy.empty() ? dataPath("trained/walk") : o.walk_policy;
  p.human_profile = o.human_profile;
  p.root = o.device_root.empty() ? dataPath("trained") : o.device_root;
  p.device = o.device.empty() ? getDeviceDir(p.root, "imu+encoder", "sagittal") : o.device;
  return p;
}

std::shared_ptr<const learning::WalkerPolicy> tryWalker(const std::string& dir, std::string* error,
                                                       std::optional<model::HumanProfile> profile) {
  try {
    return std::make_shared<const learning::WalkerPolicy>(learning::loadWalkerPolicy(dir, profile));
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

Check inputCheck(const Thresholds& th, const std::string& name, const std::string& what, const std::string& error) {
  return th.makeBoolCheck(name, "experiment_inputs_available", error.empty(),
                          error.empty() ? what : what + ": " + error);
}

RegionAttempt tryRegion(const WalkingScene& scene, const RegionExperimentOptions& o) {
  RegionAttempt a;
  try {
    a.result = computeSceneStabilityRegion(scene, o);
  } catch (const InputError& e) {
    a.error = e.what();
  }
  return a;
}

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
                     "one saved walk.{}",
                     o.directions, o.resolution_N, o.max_magnitude_N, o.push_duration * 1000, o.settle, search,
                     o.repeats > 1 ? fmt::format(" Each magnitude is pushed {} times, the onsets spread evenly over "
                                                 "+-{:.0f} ms, and survives when most of the pushes do.",
                                                 o.repeats, o.jitter_s * 1000)
                                   : std::string());
}

std::optional<model::ExoVariant> unpoweredExoOf(const std::shared_ptr<const learning::RecoveryDevice>& device) {
  if (!device) return std::nullopt;
  return device->config.getExoVariant();
}

SectionMotion makeWithWithoutMotion(const WalkingScene& without, const WalkingScene& with, const model::Push& push,
                                    double duration, const std::string& folder, const std::string& what) {
  auto outcome = [](const controllers::RolloutResult& r) {
    return r.diverged ? std::string("the simulation diverged")
                      : r.fell ? fmt::format("fell at {:.2f} s", r.fall_time) : std::string("walked on");
  };
  SectionMotion m;
  m.folder = folder;
  std::string outcomes;
  for (const WalkingScene* scene : {&with, &without}) {
    const controllers::RolloutResult r = scene->simulate({push}, duration, true);
    const bool device = scene->getDevice() != nullptr;
    controllers::MotionBodiesInfo info;
    info.label = fmt::format("{} ({}): {}", device ? "with the device" : "without the device",
                             model::toString(scene->getExoVariant()) + std::string(" exo"), outcome(r));
    info.command = "exoguard validate, " + what;
    m.files.push_back({device ? "with_device" : "without_device",
                       controllers::makeMotionBodiesJson(scene->getSystem(), r.steps, {push}, info)});
    outcomes += fmt::format("{}{} {}", outcomes.empty() ? "" : "; ", device ? "with the device it" : "without, the walker",
                            outcome(r));
  }
  m.caption = fmt::format("{}: {:.0f} N for {:.0f} ms at {:.0f} deg (0 forward, +90 left), {:.3f} s after the start; "
                          "{}. Side by side on one clock, the device's first (on the walker's left); the legend names each.",
                          what, push.magnitude, push.duration * 1000, push.direction * kRadToDeg, push.start, outcomes);
  return m;
}

std::string agreeWord(bool agrees) { return agrees ? "agrees" : "DOES NOT agree"; }

std::vector<double> onsetWarmups(const std::shared_ptr<const learning::WalkerPolicy>& walker, const RegionExperimentOptions& ro,
                                 int count, const std::string& what, std::string* error,
                                 std::optional<model::ExoVariant> exo) {
  if (count <= 1) return {ro.warmup};
  try {
    return successiveOnsetWarmups(WalkingScene(walker, nullptr, exo), ro.timing, ro.phase_pct, ro.warmup, count, what);
  } catch (const InputError& e) {
    *error = e.what();
    return {ro.warmup};
  }
}

std::string onsetPrefix(const std::string& suite, std::size_t k) {
  return k == 0 ? suite : fmt::format("{}.onset{}", suite, k + 1);
}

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

}  // namespace exoguard::validation::suite_support
