#include "experiments/stability_experiment.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "rl/mpi_context.h"
#include "config/input_error.h"
#include "model/model_config.h"
#include "model/model_description.h"
#include "validation/gait_events.h"
#include "validation/gait_trial.h"

namespace exoguard::validation {

namespace {

constexpr double kLead = 0.1;  // [s] the saved state precedes the onset by this

double roundToStep(double t, double dt) { return std::round(t / dt) * dt; }

std::string formatTimes(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += fmt::format("{}{:.3f}", s.empty() ? "" : ", ", x);
  return s.empty() ? "none" : s;
}

}  // namespace

const char* toString(PushTiming timing) {
  switch (timing) {
    case PushTiming::LeftSwing: return "left-swing";
    case PushTiming::LeftGaitCycle: return "left-cycle";
    case PushTiming::ClipCycle: return "clip";
  }
  return "?";
}

PushTiming parsePushTiming(const std::string& text, const std::string& what) {
  if (text == "left-swing") return PushTiming::LeftSwing;
  if (text == "left-cycle") return PushTiming::LeftGaitCycle;
  if (text == "clip") return PushTiming::ClipCycle;
  throw InputError(fmt::format("{} = '{}': expected left-swing, left-cycle or clip", what, text));
}

// ---- WalkingScene -------------------------------------------------------------------------------

WalkingScene::WalkingScene(std::shared_ptr<const learning::WalkerPolicy> walker,
                           std::shared_ptr<const learning::RecoveryDevice> device,
                           std::optional<model::ExoVariant> unpowered_exo)
    : m_walker(std::move(walker)), m_device(std::move(device)), m_unpowered_exo(unpowered_exo) {
  m_scene = makeWalkerScene();
  m_initial = m_scene->makeStartState(0.0);
}

learning::WalkerSceneOptions WalkingScene::makeSceneOptions() const {
  learning::WalkerSceneOptions o;
  if (m_device)
    o.exo = model::parseExoVariant(m_device->config.actuation, "device.toml [env] actuation");
  else if (m_unpowered_exo)
    o.exo = *m_unpowered_exo;
  else
    o.exo = model::parseExoVariant(m_walker->task.exo, m_walker->dir + "/train_config.toml [env] exo");
  if (m_device) o.exo_torque_limit = m_device->config.torque_limit;
  return o;
}

std::unique_ptr<learning::WalkerScene> WalkingScene::makeWalkerScene() const {
  return std::make_unique<learning::WalkerScene>(*m_walker, makeSceneOptions());
}

controllers::RolloutOptions WalkingScene::makeRolloutOptions(double duration, bool record) const {
  controllers::RolloutOptions o;
  o.duration = duration;
  o.record = record;
  if (m_device) o.sensors.delay = m_device->config.sensor_delay;
  return o;
}

int WalkingScene::getCoordinateIndex(const std::string& name) const {
  const int i = getSystem().findCoordinate(name);
  if (i < 0 || i >= model::HumanExoSystem::kNumActuated)
    throw InputError(fmt::format("coordinate '{}': not an actuated coordinate of the human model", name));
  return i;
}

controllers::RolloutResult WalkingScene::simulate(const std::vector<model::Push>& pushes, double duration,
                                                  bool record) const {
  model::Simulation sim(getSystem());
  sim.initialize(m_initial);
  const auto human = m_scene->makeWalker(0.0);
  std::unique_ptr<learning::RecoveryController> exo;
  if (m_device)
    exo = std::make_unique<learning::RecoveryController>(m_device->policy, m_device->config, m_device->predictor,
                                                         sim.getControlInterval());
  controllers::RolloutOptions o = makeRolloutOptions(duration, record);
  o.pushes = pushes;
  return controllers::runRollout(sim, *human, exo.get(), o);
}

LeftGaitEvents WalkingScene::findLeftGaitEvents(double horizon) const {
  const controllers::RolloutResult r = simulate({}, horizon, true);
  GaitTrial t;
  t.name = "unpushed walk";
  t.body_mass = getSystem().getHumanMass();
  const int n = static_cast<int>(r.steps.size());
  t.time.resize(n);
  for (auto& f : t.feet) f.F_GFoot.resize(3, n);
  for (int i = 0; i < n; ++i) {
    t.time(i) = r.steps[i].t;
    for (int side = 0; side < 2; ++side)
      for (int k = 0; k < 3; ++k) t.feet[side].F_GFoot(k, i) = r.steps[i].F_foot[side][k];
  }
  const FootEvents ev = detectFootEvents(t, Side::Left);
  LeftGaitEvents out;
  out.heel_strike = ev.heel_strike;
  out.toe_off = ev.toe_off;
  out.fall_time = r.fell || r.diverged ? r.steps.back().t : -1;
  out.horizon = horizon;
  return out;
}

PushOnset WalkingScene::findPushOnset(PushTiming timing, double pct, double warmup) const {
  if (!(pct >= 0 && pct < 100))
    throw InputError(fmt::format("push onset = {} %: expected a percentage in [0, 100)", pct));
  if (!(warmup >= 0 && warmup <= 600))
    throw InputError(fmt::format("warm-up = {} s: expected [0, 600] s", warmup));
  const double dt = 0.002;
  PushOnset o;
  if (timing == PushTiming::ClipCycle) {
    const double T = getReference().getPeriod();
    o.interval_start = std::ceil(warmup / T - 1e-9) * T;
    o.interval_end = o.interval_start + T;
    o.time = roundToStep(o.interval_start + pct / 100.0 * T, dt);
    return o;
  }
  // Enough walking for the warm-up and two more strides.
  const double horizon = warmup + 2.5 * getReference().getPeriod() + 0.5;
  const LeftGaitEvents ev = findLeftGaitEvents(horizon);
  const std::vector<double>& starts = timing == PushTiming::LeftSwing ? ev.toe_off : ev.heel_strike;
  for (double a : starts) {
    if (a < warmup - 1e-9) continue;
    const auto next = std::upper_bound(ev.heel_strike.begin(), ev.heel_strike.end(), a + 1e-9);
    if (next == ev.heel_strike.end()) break;
    o.interval_start = a;
    o.interval_end = *next;
    o.time = roundToStep(a + pct / 100.0 * (*next - a), dt);
    return o;
  }
  throw InputError(fmt::format(
      "walking policy {}{}: no complete {} starting after the warm-up of {} s in {:.2f} s of unpushed walking "
      "(left heel strikes at {} s; left toe-offs at {} s{}) (hint: a smaller warm-up, or a policy that walks on)",
      m_walker->dir, m_device ? " with the device" : "", timing == PushTiming::LeftSwing ? "left swing" : "left gait cycle",
      warmup, horizon, formatTimes(ev.heel_strike), formatTimes(ev.toe_off),
      ev.fall_time >= 0 ? fmt::format("; the walker fell at {:.3f} s", ev.fall_time) : std::string()));
}

std::vector<double> successiveOnsetWarmups(const WalkingScene& scene, PushTiming timing, double pct, double warmup,
                                           int count, const std::string& what) {
  if (count < 1 || count > 20)
    throw InputError(fmt::format("{} = {}: expected a number of onsets in [1, 20]", what, count));
  std::vector<double> warmups{warmup};
  for (int k = 1; k < count; ++k) warmups.push_back(scene.findPushOnset(timing, pct, warmups.back()).interval_end);
  return warmups;
}

SampleSummary summarize(const std::vector<double>& v) {
  SampleSummary s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) return s;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return s;
}

// ---- PushBrancher -------------------------------------------------------------------------------

struct PushBrancher::Slot {
  std::unique_ptr<learning::WalkerScene> scene;  // a system of its own for its thread
  learning::ExportedPolicy walker_policy;
  std::unique_ptr<learning::WalkPolicyController> human;
  learning::ExportedPolicy device_policy;
  std::unique_ptr<learning::RecoveryController> exo;
  model::Snapshot snapshot;
  std::string error;  // of the approach
};

PushBrancher::PushBrancher(const WalkingScene& scene, double onset_time, int slots) : m_scene(scene) {
  if (slots < 1 || slots > 64) throw InputError(fmt::format("threads = {}: expected 1..64", slots));
  const learning::RecoveryDevice* device = scene.getDevice();
  const double dt = 0.002;
  m_onset = onset_time;
  m_branchTime = std::max(0.0, roundToStep(onset_time - kLead, dt));
  for (int k = 0; k < slots; ++k) m_slots.push_back(std::make_unique<Slot>());
  auto approach = [&](Slot& s) {
    s.scene = scene.makeWalkerScene();
    model::Simulation sim(s.scene->getSystem());
    sim.initialize(s.scene->makeStartState(0.0));
    if (sim.getControlInterval() != dt)
      throw InputError(fmt::format("control interval {} s: the brancher expects {} s", sim.getControlInterval(), dt));
    s.walker_policy = scene.getWalker().policy;
    s.human = s.scene->makeWalker(0.0, &s.walker_policy);
    if (device) {
      s.device_policy = device->policy;
      s.exo = std::make_unique<learning::RecoveryController>(s.device_policy, device->config, device->predictor, dt);
    }
    if (m_branchTime > 0) {
      const controllers::RolloutResult a =
          controllers::runRollout(sim, *s.human, s.exo.get(), scene.makeRolloutOptions(m_branchTime, false));
      if (a.fell || a.diverged)
        s.error = fmt::format("walking policy {}{}: the walker fell at {:.3f} s ({}), before the push at {:.3f} s",
                              scene.getWalker().dir, device ? " with the device" : "", a.fall_time,
                              a.diverged ? a.divergence : a.fall_reason, onset_time);
    } else {
      s.human->reset(s.scene->getSystem(), sim.getState());
      if (s.exo) s.exo->reset();
    }
    s.snapshot = sim.saveSnapshot();
  };
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(slots));
  for (int k = 0; k < slots; ++k)
    pool.emplace_back([&, k] {
      try {
        approach(*m_slots[static_cast<std::size_t>(k)]);
      } catch (...) {
        errors[static_cast<std::size_t>(k)] = std::current_exception();
      }
    });
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  if (!m_slots.front()->error.empty()) throw InputError(m_slots.front()->error);
  for (int k = slots - 1; k >= 0; --k) m_free.push_back(k);
}

PushBrancher::~PushBrancher() = default;

controllers::RolloutResult PushBrancher::branch(const std::vector<model::Push>& pushes, double until,
                                                bool record) const {
  int k;
  {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_freed.wait(lock, [&] { return !m_free.empty(); });
    k = m_free.back();
    m_free.pop_back();
  }
  struct Release {
    const PushBrancher* b;
    int k;
    ~Release() {
      {
        std::lock_guard<std::mutex> lock(b->m_mutex);
        b->m_free.push_back(k);
      }
      b->m_freed.notify_all();
    }
  } release{this, k};
  const Slot& slot = *m_slots[static_cast<std::size_t>(k)];
  learning::WalkPolicyController human(*slot.human, slot.walker_policy);
  std::unique_ptr<learning::RecoveryController> exo;
  if (slot.exo) exo = std::make_unique<learning::RecoveryController>(*slot.exo);  // references slot.device_policy
  model::Simulation sim(slot.scene->getSystem());
  sim.restoreSnapshot(slot.snapshot);
  controllers::RolloutOptions o = m_scene.makeRolloutOptions(std::max(0.0, until - m_branchTime), record);
  o.pushes = pushes;
  o.reset_controllers = false;
  return controllers::runRollout(sim, human, exo.get(), o);
}

// ---- Regions ------------------------------------------------------------------------------------

bool isLaunchedWithSeveralRanks() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"}) {
    const char* s = std::getenv(v);
    if (s && std::atoi(s) > 1) return true;
  }
  return false;
}

nlohmann::ordered_json RegionExperimentResult::toJson() const {
  nlohmann::ordered_json j = regionToJson(region);
  j["search"] = ladder_step_N > 0 ? "ladder" : "bisection";
  j["ladder_step_N"] = ladder_step_N;
  j["push_time_s"] = onset.time;
  j["push_interval_s"] = {onset.interval_start, onset.interval_end};
  j["exhaustive_grid_evaluations"] = exhaustive_grid_evaluations;
  j["evaluations_vs_grid"] = exhaustive_grid_evaluations > 0
                                 ? static_cast<double>(region.evaluations) / static_cast<double>(exhaustive_grid_evaluations)
                                 : 0.0;
  j["wall_seconds"] = wall_seconds;
  j["ranks"] = ranks;
  j["threads"] = threads;
  nlohmann::ordered_json delays;
  delays["count"] = fall_delays_s.size();
  if (!fall_delays_s.empty()) {
    // Nearest-rank quantiles of the sorted delays.
    auto quantile = [&](double p) {
      const std::size_t n = fall_delays_s.size();
      const std::size_t k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(n)));
      return fall_delays_s[std::min(n - 1, k > 0 ? k - 1 : 0)];
    };
    delays["min"] = fall_delays_s.front();
    delays["median"] = quantile(0.5);
    delays["p95"] = quantile(0.95);
    delays["max"] = fall_delays_s.back();
  }
  delays["settle_s"] = settle_s;
  j["fall_delay_s"] = delays;
  j["simulated_seconds"] = {{"survived", survived_sim_seconds}, {"fell", fell_sim_seconds}};
  return j;
}

void checkRegionOptions(const RegionExperimentOptions& o, const std::string& flagPrefix) {
  // The flag of a field (--ladder-step) or, without a prefix, its name in words (ladder step).
  const auto name = [&](const std::string& flag, const std::string& words) {
    return flagPrefix.empty() ? words : flagPrefix + flag;
  };
  if (o.directions < 3 || o.directions > 3600)
    throw InputError(fmt::format("{} = {}: expected 3..3600", name("directions", "directions"), o.directions));
  if (o.threads < 1 || o.threads > 64)
    throw InputError(fmt::format("{} = {}: expected 1..64", name("threads", "threads"), o.threads));
  if (!(o.push_duration > 0 && o.push_duration <= 1))
    throw InputError(fmt::format("{} = {} s: expected (0, 1] s",
                                 flagPrefix == "--" ? "--duration" : name("duration", "push duration"), o.push_duration));
  if (!(o.settle > 0 && o.settle <= 60))
    throw InputError(fmt::format("{} = {} s: expected (0, 60] s", name("settle", "settle"), o.settle));
  if (!(o.resolution_N > 0))
    throw InputError(fmt::format("{} = {} N: expected > 0 N", name("resolution", "resolution"), o.resolution_N));
  if (!(o.max_magnitude_N > o.resolution_N && o.max_magnitude_N <= 1e5))
    throw InputError(fmt::format("{} = {} N: expected more than the resolution ({} N) and <= 1e5 N",
                                 name("max", "max magnitude"), o.max_magnitude_N, o.resolution_N));
  if (o.repeats < 1 || o.repeats > 9 || o.repeats % 2 == 0)
    throw InputError(fmt::format("{} = {}: expected an odd count in 1..9 (a majority decides)", name("repeats", "repeats"),
                                 o.repeats));
  if (!(o.jitter_s > 0 && o.jitter_s <= 0.05))
    throw InputError(fmt::format("{} = {} s: expected (0, 0.05] s", name("jitter", "jitter"), o.jitter_s));
  if (!(o.ladder_step_N == 0 || (o.ladder_step_N >= o.resolution_N && o.ladder_step_N <= o.max_magnitude_N)))
    throw InputError(fmt::format("{} = {} N: expected 0 (bisection) or between the resolution ({} N) and the "
                                 "max magnitude ({} N)",
                                 name("ladder-step", "ladder step"), o.ladder_step_N, o.resolution_N, o.max_magnitude_N));
}

RegionExperimentResult computeSceneStabilityRegion(const WalkingScene& scene, const RegionExperimentOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  checkRegionOptions(o);
  RegionExperimentResult res;
  res.ladder_step_N = o.ladder_step_N;
  res.onset = scene.findPushOnset(o.timing, o.phase_pct, o.warmup);
  res.threads = o.threads;
  const PushBrancher brancher(scene, res.onset.time, o.threads);
  // A repeat's push starts up to jitter later than the onset; every branch walks to the same end.
  const double until = res.onset.time + (o.repeats > 1 ? o.jitter_s : 0.0) + o.push_duration + o.settle;
  {
    const controllers::RolloutResult unpushed = brancher.branch({}, until, false);
    if (unpushed.fell || unpushed.diverged)
      throw InputError(fmt::format(
          "walking policy {}{}: without a push the walker falls at {:.3f} s, within the settle time ({:.3f} s after "
          "the push at {:.3f} s): no stability region (hint: a shorter settle time, or a policy that walks on)",
          scene.getWalker().dir, scene.getDevice() ? " with the device" : "", unpushed.fall_time, o.settle,
          res.onset.time));
  }
  std::mutex outcome_mutex;
  // Simulated time summed in whole microseconds, so that the totals do not depend on the order in
  // which the threads finish.
  long long survived_us = 0, fell_us = 0;
  auto push = [&](double direction, double magnitude, double start) {
    const controllers::RolloutResult r =
        brancher.branch({model::Push{magnitude, direction, start, o.push_duration}}, until, false);
    const bool ok = !r.fell && !r.diverged;
    std::lock_guard<std::mutex> lock(outcome_mutex);
    (ok ? survived_us : fell_us) += std::llround(r.sim_seconds * 1e6);
    if (r.fell) res.fall_delays_s.push_back(r.fall_time - (start + o.push_duration));
    return ok;
  };
  auto survives = [&](double direction, double magnitude) {
    if (o.repeats == 1) return push(direction, magnitude, res.onset.time);
    // The repeats in a fixed order (the onset first, then outwards), stopping once a majority is
    // reached: the result is that of all of them.
    const int need = o.repeats / 2 + 1;
    int up = 0, down = 0;
    for (int k = 0; k < o.repeats && up < need && down < need; ++k) {
      const int step = (k + 1) / 2, sign = k % 2 == 1 ? -1 : 1;  // 0, -1, +1, -2, +2, ... of repeats/2
      const double shift = o.jitter_s * sign * step / (o.repeats / 2);
      const double start = roundToStep(res.onset.time + shift, 0.002);
      (push(direction, magnitude, start) ? up : down) += 1;
    }
    return up >= need;
  };
  RegionSearchOptions search;
  search.ladder_step_N = o.ladder_step_N;
  search.run_tasks = [&](std::vector<std::function<void()>>& tasks) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex error_mutex;
    std::vector<std::thread> pool;
    const int n = std::min<int>(o.threads, static_cast<int>(tasks.size()));
    for (int k = 0; k < n; ++k)
      pool.emplace_back([&] {
        for (std::size_t i = next++; i < tasks.size(); i = next++) {
          try {
            tasks[i]();
          } catch (...) {
            std::lock_guard<std::mutex> lock(error_mutex);
            if (!error) error = std::current_exception();
            next = tasks.size();
          }
        }
      });
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
  };
  const bool distributed = o.use_mpi && isLaunchedWithSeveralRanks();
  if (!distributed) {
    res.region = computeStabilityRegion(survives, o.directions, o.max_magnitude_N, o.resolution_N, search);
  } else {
    const learning::MpiContext& mpi = learning::MpiContext::get();
    res.ranks = mpi.getSize();
    for (int i = mpi.getRank(); i < o.directions; i += mpi.getSize()) search.direction_indices.push_back(i);
    StabilityRegion part;
    bool failed = false;
    std::string message;
    if (!search.direction_indices.empty()) {
      try {
        part = computeStabilityRegion(survives, o.directions, o.max_magnitude_N, o.resolution_N, search);
      } catch (const std::exception& e) {
        failed = true;
        message = e.what();
      }
    }
    if (mpi.anyRank(failed))
      throw InputError(failed ? message : std::string("stability region: another MPI rank failed (see its message)"));
    std::vector<double> flat;
    for (std::size_t i = 0; i < part.directions_rad.size(); ++i)
      flat.insert(flat.end(), {part.directions_rad[i], part.max_survived_N[i],
                               static_cast<double>(part.evaluations_by_direction[i])});
    const std::vector<std::vector<double>> all = mpi.gatherToRoot(flat);
    std::vector<double> merged_flat;
    if (mpi.isRoot()) {
      std::vector<StabilityRegion> parts;
      for (const auto& v : all) {
        StabilityRegion p;
        for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
          p.directions_rad.push_back(v[i]);
          p.max_survived_N.push_back(v[i + 1]);
          p.evaluations_by_direction.push_back(static_cast<int>(v[i + 2]));
        }
        p.max_magnitude_N = o.max_magnitude_N;
        parts.push_back(p);
      }
      const StabilityRegion m = mergeRegions(parts);
      for (std::size_t i = 0; i < m.directions_rad.size(); ++i)
        merged_flat.insert(merged_flat.end(),
                           {m.directions_rad[i], m.max_survived_N[i], static_cast<double>(m.evaluations_by_direction[i])});
    }
    mpi.broadcastFromRoot(merged_flat);
    StabilityRegion whole;
    whole.max_magnitude_N = o.max_magnitude_N;
    for (std::size_t i = 0; i + 2 < merged_flat.size(); i += 3) {
      whole.directions_rad.push_back(merged_flat[i]);
      whole.max_survived_N.push_back(merged_flat[i + 1]);
      whole.evaluations_by_direction.push_back(static_cast<int>(merged_flat[i + 2]));
    }
    res.region = mergeRegions({whole});
    // Every rank's outcomes, so that each reports the whole search's (the microsecond sums are
    // integers below 2^53, exact as doubles).
    std::vector<double> outcomes = res.fall_delays_s;
    outcomes.insert(outcomes.begin(), {static_cast<double>(survived_us), static_cast<double>(fell_us)});
    std::vector<double> merged_outcomes;
    const std::vector<std::vector<double>> all_outcomes = mpi.gatherToRoot(outcomes);
    if (mpi.isRoot()) {
      merged_outcomes.assign(2, 0.0);
      for (const auto& v : all_outcomes) {
        merged_outcomes[0] += v.at(0);
        merged_outcomes[1] += v.at(1);
        merged_outcomes.insert(merged_outcomes.end(), v.begin() + 2, v.end());
      }
    }
    mpi.broadcastFromRoot(merged_outcomes);
    survived_us = std::llround(merged_outcomes.at(0));
    fell_us = std::llround(merged_outcomes.at(1));
    res.fall_delays_s.assign(merged_outcomes.begin() + 2, merged_outcomes.end());
  }
  res.survived_sim_seconds = static_cast<double>(survived_us) * 1e-6;
  res.fell_sim_seconds = static_cast<double>(fell_us) * 1e-6;
  std::sort(res.fall_delays_s.begin(), res.fall_delays_s.end());
  res.settle_s = o.settle;
  res.exhaustive_grid_evaluations = exhaustiveGridEvaluations(o.directions, o.max_magnitude_N, o.resolution_N);
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace exoguard::validation
