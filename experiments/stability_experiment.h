#pragma once
/// @file stability_experiment.h
/// The simulations behind stability regions and the paper's experiments (issue 9): the person walks
/// with a trained walking policy (and, optionally, a trained recovery device) from the clip's first
/// frame; the push onset is found from the walk's own gait events (e.g. 30 % of the left leg's swing);
/// the walk is saved once shortly before the onset and every push branches from that state.
///
/// Library exoguard::validation_experiments (it needs the model and learning/; exoguard::validation
/// stays model-free). Used by `exoguard stability` and by the experiment suites of `exoguard validate`
/// (experiment_suites.h).

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "controllers/rollout.h"
#include "rl/exported_policy.h"
#include "tasks/recovery/recovery_controller.h"
#include "tasks/recovery/recovery_device.h"
#include "tasks/walk/walk_task.h"
#include "tasks/walk/walker_scene.h"
#include "tasks/walk/walking_policy.h"
#include "model/human_exo_system.h"
#include "model/reference_motion.h"
#include "model/simulation.h"
#include "experiments/stability_region.h"

namespace exoguard::validation {


/// What a push onset percentage is a percentage of.
enum class PushTiming {
  LeftSwing,      ///< the left leg's swing, left toe-off (0 %) to left heel strike (100 %), from the walk's GRF
  LeftGaitCycle,  ///< the left leg's gait cycle, left heel strike (0 %) to the next one (100 %)
  ClipCycle,      ///< the reference clip's cycle (clip time), whatever the walker's feet do
};
const char* toString(PushTiming timing);
/// "left-swing" | "left-cycle" | "clip"; otherwise InputError naming @p what.
PushTiming parsePushTiming(const std::string& text, const std::string& what);

/// Left-foot events of the unpushed walk (s, simulated time from the clip's first frame).
struct LeftGaitEvents {
  std::vector<double> heel_strike;
  std::vector<double> toe_off;
  double fall_time = -1;  ///< when the unpushed walker fell (-1: not within the simulated horizon)
  double horizon = 0;     ///< how long was simulated [s]
};

/// The onset chosen for one experiment, and the interval it is a percentage of.
struct PushOnset {
  double time = 0;            ///< push start [s], a whole number of control steps
  double interval_start = 0;  ///< [s] e.g. the left toe-off
  double interval_end = 0;    ///< [s] e.g. the next left heel strike
};

/// The person (and device) walking from the clip's first frame. Immutable once built; shared by the
/// branches of an experiment (which only read it).
class WalkingScene {
 public:
  /// @param device a loaded recovery device or null (the human alone). With a device the person
  ///        wears its actuation's exoskeleton and the device's sensors have its delay.
  /// @param unpowered_exo without a device: the exoskeleton the person wears unpowered (default: the
  ///        walking policy's [env] exo). A with/without comparison passes the device's own, so that
  ///        the pair differs in the device's control only, not in the exo's 4.2 kg.
  WalkingScene(std::shared_ptr<const learning::WalkerPolicy> walker, std::shared_ptr<const learning::RecoveryDevice> device,
               std::optional<model::ExoVariant> unpowered_exo = std::nullopt);
  /// The exoskeleton this scene's person wears.
  model::ExoVariant getExoVariant() const { return getSystem().getConfig().exo.variant; }

  const model::HumanExoSystem& getSystem() const { return m_scene->getSystem(); }
  const model::ReferenceMotion& getReference() const { return m_scene->getReference(); }
  const learning::WalkerPolicy& getWalker() const { return *m_walker; }
  const learning::RecoveryDevice* getDevice() const { return m_device.get(); }
  /// The initial state: the clip's first frame.
  const SimTK::State& getInitialState() const { return m_initial; }
  /// Rollout options of this scene (sensor delay of the device) without pushes.
  controllers::RolloutOptions makeRolloutOptions(double duration, bool record) const;
  /// A new walker scene like this one's (the same model and exoskeleton), for a thread of its own.
  std::unique_ptr<learning::WalkerScene> makeWalkerScene() const;
  /// Index (0..22) of a human coordinate; @throws InputError if there is none of that name.
  int getCoordinateIndex(const std::string& name) const;

  /// One rollout from the initial state (device reset, its sensors with the device's delay). Uses the
  /// scene's own policy objects: not for concurrent calls (branches of a PushBrancher are).
  controllers::RolloutResult simulate(const std::vector<model::Push>& pushes, double duration, bool record) const;

  /// Simulates the unpushed walk for @p horizon s (recorded) and detects the left foot's heel strikes
  /// and toe-offs from its vertical ground force (gait_events.h, default options).
  LeftGaitEvents findLeftGaitEvents(double horizon) const;

  /// The first onset at @p pct (in [0, 100)) of the interval @p timing names that starts at or after
  /// @p warmup s. @throws InputError if the unpushed walker falls before such an interval ends (the
  /// message gives the fall time and the events found), or on a bad percentage.
  PushOnset findPushOnset(PushTiming timing, double pct, double warmup) const;

 private:
  std::shared_ptr<const learning::WalkerPolicy> m_walker;
  std::shared_ptr<const learning::RecoveryDevice> m_device;
  std::optional<model::ExoVariant> m_unpowered_exo;
  learning::WalkerSceneOptions makeSceneOptions() const;
  std::unique_ptr<learning::WalkerScene> m_scene;
  SimTK::State m_initial;
};

/// One saved walking state shortly before a push onset, from which branches run. Each of `slots`
/// slots (one per thread) has its own Simbody system, reference, policies and controllers and walks
/// the approach itself (deterministic: the same saved state in every slot), because neither policy
/// inference (work buffers) nor a Simbody system realising several states at once is thread-safe
/// (a shared system gave different regions on 1 and 2 threads). branch() is thread-safe; at most
/// `slots` branches run at once (more wait).
class PushBrancher {
 public:
  /// Walks from the scene's initial state to @p onset_time − lead (lead: 0.1 s, so that the device's
  /// delayed sensors and differenced rates are filled with the walk's own history by the push) and
  /// saves the state. @throws InputError if the walker falls before that.
  PushBrancher(const WalkingScene& scene, double onset_time, int slots);
  ~PushBrancher();

  /// From the saved state: walks through the push(es) until @p until s (absolute simulated time).
  /// Deterministic: the same pushes give the same result bit for bit, whichever slot runs them.
  controllers::RolloutResult branch(const std::vector<model::Push>& pushes, double until, bool record) const;
  /// The saved state's time [s].
  double getBranchTime() const { return m_branchTime; }
  double getOnsetTime() const { return m_onset; }

 private:
  struct Slot;
  const WalkingScene& m_scene;
  double m_onset = 0, m_branchTime = 0;
  std::vector<std::unique_ptr<Slot>> m_slots;
  mutable std::mutex m_mutex;
  mutable std::vector<int> m_free;
  mutable std::condition_variable m_freed;
};

/// A stability region of a scene at one push onset.
struct RegionExperimentOptions {
  PushTiming timing = PushTiming::LeftSwing;
  double phase_pct = 30.0;        ///< onset, % of the interval `timing` names, [0, 100)
  double push_duration = 0.040;   ///< [s], the paper's evaluation pushes
  int directions = 72;            ///< over 360 deg, 3..3600
  double resolution_N = 10.0;     ///< bisection bracket [N], > 0
  /// Largest push tried [N]. The shipped walker's boundary at 30 % of the left swing reaches 3 344 N (at
  /// 70 deg, searched to 8000 N); 3000 N censored 3 of 36 directions there, 1000 N 8 of 12 (validation/README.md).
  double max_magnitude_N = 5000.0;
  /// Rung spacing [N] of the ladder search (searchDirectionLadder: the first failure going up from 0 N,
  /// refined to resolution_N); 0 = bisection on [0, max_magnitude_N], which assumes monotone survival and
  /// whose result moved with the limit where the walker's survival is not monotone (validation/README.md).
  double ladder_step_N = 250.0;
  double warmup = 1.0;            ///< [s] of walking before the interval the onset is in may start
  double settle = 4.0;            ///< [s] after the push's end that the walker must stay up
  /// Pushes per magnitude and direction, 1..9 and odd: each at the onset shifted by an even spread over
  /// [−jitter, +jitter] (for 3: −jitter, 0, +jitter); the magnitude survives when most of them do, so
  /// that a boundary is where survival crosses one half, not where one trajectory happened to fall.
  /// 1 is one push at the onset (jitter unused).
  int repeats = 1;
  double jitter_s = 0.02;         ///< [s], the largest shift of a repeat, (0, 0.05]
  int threads = 1;                ///< simulations in parallel on this process, 1..64
  /// Spread directions over the ranks of MPI_COMM_WORLD (direction_indices + mergeRegions); every
  /// rank must call with the same arguments and gets the merged region. Ignored with one rank.
  bool use_mpi = false;
};

struct RegionExperimentResult {
  StabilityRegion region;
  PushOnset onset;
  long long exhaustive_grid_evaluations = 0;  ///< exhaustiveGridEvaluations of the same region
  double wall_seconds = 0;  ///< of the whole computation (approach, unpushed check, search)
  int ranks = 1, threads = 1;
  double ladder_step_N = 0;  ///< the options' (0: bisection)
  /// Of every pushed branch that fell: the time from the push's end to the fall (s), sorted. How late
  /// falls come, against the settle time, says how much of it a search needs.
  std::vector<double> fall_delays_s;
  /// Simulated seconds of the pushed branches that survived / fell: where the search's time goes.
  double survived_sim_seconds = 0, fell_sim_seconds = 0;
  double settle_s = 0;  ///< the options' settle time (s)
  /// {"area_N2", "evaluations", "max_survived_N_by_direction", search, ladder_step_N, push_time_s, phase_pct, timing,
  ///  push_duration_s, device, exhaustive_grid_evaluations, evaluations_vs_grid, wall_seconds, ranks, threads,
  ///  "fall_delay_s": {count, min, median, p95, max, settle_s}, "simulated_seconds": {survived, fell}}
  nlohmann::ordered_json toJson() const;
};

/// @param flagPrefix  how the command line spells the options, so that a message names the user's
///                    flag: "--" (exoguard stability: --directions), "--stability-" (validate);
///                    empty: the field names (directions, ladder step).
/// @throws InputError naming the option, its value and the expected range, before any simulation.
void checkRegionOptions(const RegionExperimentOptions& options, const std::string& flagPrefix = "");

/// Checks the options (InputError naming the field), finds the onset, verifies that the unpushed
/// walker stays up for the settle time (InputError otherwise: the region would be empty by
/// definition, not by the pushes), and searches every direction (ladder or bisection).
RegionExperimentResult computeSceneStabilityRegion(const WalkingScene& scene, const RegionExperimentOptions& options);

/// The warm-ups that put @p count onsets (at @p pct of the interval @p timing names) in @p count
/// successive intervals of the scene's unpushed walk: the first is @p warmup, each next one the end of the
/// previous onset's interval. A region from each (RegionExperimentOptions::warmup) samples the walk at
/// several states instead of one (validation/README.md, "One saved state is one sample").
/// @throws InputError if @p count is outside [1, 20] (naming @p what) or the walk has too few intervals.
std::vector<double> successiveOnsetWarmups(const WalkingScene& scene, PushTiming timing, double pct, double warmup,
                                           int count, const std::string& what);

/// Mean, sample standard deviation (0 for one value), min and max.
struct SampleSummary {
  double mean = 0, sd = 0, min = 0, max = 0;
  int count = 0;
};
SampleSummary summarize(const std::vector<double>& values);

/// True when this process was started by mpirun/mpiexec with more than one rank (Open MPI or PMI
/// environment), so that commands can distribute work without initialising MPI otherwise.
bool isLaunchedWithSeveralRanks();

}  // namespace exoguard::validation
