// Labelled states for the fall predictor (issue 7; Kumar et al. 2020, Sec. III-B): walk from a
// random phase, push at a random time with the walking policy's training distribution, observe the
// state at a random instant after the push onset, roll the walker on and label the instant by the
// outcome (fell or recovered within a horizon). Each sample keeps what the device's sensors report
// at that instant (delayed by the device's latency), the full human state and the time to the fall.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <Simbody.h>

#include "controllers/human_controller.h"
#include "rl/exported_policy.h"
#include "tasks/walk/walk_task.h"
#include "model/human_exo_system.h"
#include "model/push.h"
#include "model/reference_motion.h"
#include "model/sensors.h"

namespace exoguard::learning {

/// The pushes (the walking policy's training distribution, WalkTaskConfig): magnitude uniform in
/// [0, magnitude_max], direction uniform in [-direction_max, direction_max] (0 = forward, + = to the
/// left), fixed duration, onset uniform in [start_min, start_max] after walking starts.
struct FallPushDistribution {
    /// [N]; > 0 draws near a walker's boundary instead of from 0 (e.g. by velocity change: Δv m / duration)
    double magnitude_min = 0.0;
    double magnitude_max = 800.0;     ///< [N]
    /// When set, the velocity changes [m/s] the magnitudes were derived from (the header records them).
    double dv_min = 0.0, dv_max = 0.0, pushed_mass = 0.0;
    double direction_max_deg = 90.0;  ///< [deg]
    double duration = 0.050;          ///< [s]
    double start_min = 1.0, start_max = 3.0;  ///< [s]
    nlohmann::json toJson() const;
};
FallPushDistribution pushDistributionOf(const WalkTaskConfig& task);

/// Who walks: builds the start state and a fresh human controller for one sample.
class FallDatasetWalker {
public:
    virtual ~FallDatasetWalker() = default;
    virtual const model::HumanExoSystem& getSystem() const = 0;
    /// Fills `state` (time 0) and returns its controller. `u01` in [0, 1) picks the start phase;
    /// `phase` receives it [s of the clip] (0 for a walker without phases).
    virtual std::unique_ptr<controllers::HumanController> start(double u01, SimTK::State& state,
                                                                double& phase) const = 0;
    /// What the dataset header records about the walker (kind, policy, checksum).
    virtual nlohmann::json describe() const = 0;
};

/// The PD standing controller with ankle balance (controllers/pd_hold_controller.h), holding the
/// default pose: robust to small pushes, falls from large ones; no gait phase. For tests.
std::unique_ptr<FallDatasetWalker> makeStandingWalker(const model::ModelConfig& config);
/// A trained walking policy (WalkPolicyController) starting at a random clip phase in the
/// reference pose and velocity. `policyDir` and the policy file's bytes go into the header.
std::unique_ptr<FallDatasetWalker> makePolicyWalker(const ExportedPolicy& policy, const WalkTaskConfig& task,
                                                    const std::string& policyDir);

struct FallDatasetOptions {
    std::uint64_t seed = 1;
    long long samples = 0;
    /// Label: "fell" if the person falls within `horizon` after the observed instant [s].
    double horizon = 1.5;
    /// The observed instant is uniform in [push onset, onset + window], and before the fall if the
    /// person falls sooner (then uniform between the onset and the fall) [s]. At most 10 s.
    double observe_window = 3.0;
    /// Observed instants per pushed rollout (K): sample i is observation i mod K of rollout i / K,
    /// each at its own instant of the window with its own label. K > 1 shares the walk to the push,
    /// the push and the horizon among K samples (about K times fewer simulated seconds per sample);
    /// such samples are correlated, so cross-validation keeps a rollout's samples in one fold
    /// (fallRolloutGroups). `samples` must be a multiple of K.
    int observations_per_rollout = 1;
    /// A walker that falls before the push or a simulation that diverges redraws the sample
    /// (attempt 1, 2, ...) up to this many attempts.
    int max_attempts = 20;
    FallPushDistribution pushes;
    model::SensorConfig sensors;  ///< the device's delay (and noise)
    // Recorded in the header of a new file only (not compared on resume).
    std::string command, commit;
    /// Samples per rank per write (the file grows in whole batches of ranks x chunk samples).
    int chunk = 4;
    bool progress = true;         ///< progress bar on rank 0's stderr
    long long stop_after = -1;    ///< tests: stop after this many new samples (an interrupted run)
    /// The part of the header that defines the data: a resumed file must match it.
    nlohmann::json definition(const FallDatasetWalker& walker) const;
};

/// One labelled state.
struct FallSample {
    long long index = 0;
    int attempt = 0;
    double phase = 0;               ///< clip time at the start [s]
    model::Push push;
    double observe_time = 0;        ///< [s] since walking started
    bool fell = false;              ///< within the horizon after observe_time
    double time_to_fall = -1;       ///< [s] from observe_time to the fall; -1 if none in the horizon
    model::DeviceReading reading;   ///< delayed device sensors at observe_time
    // The full human state at observe_time, in G.
    std::array<double, 23> q{}, u{};
    SimTK::Vec3 p_GP{0}, v_GP{0}, w_GP{0}, p_GCom{0}, v_GCom{0};
    std::array<double, 4> quat_GP{1, 0, 0, 0};  ///< pelvis orientation, w x y z
};

/// The pushed rollout of one draw: deterministic in (walker, options, phase, push, observe_after).
FallSample labelPushedState(const FallDatasetWalker& walker, const FallDatasetOptions& options, double phase_u01,
                            const model::Push& push, double observe_after, double refall_u01 = 0.5);
/// The K = options.observations_per_rollout samples of rollout `rollout` (samples rollout K ..
/// rollout K + K - 1): its own seed from options.seed and the rollout; redraws on failure.
/// @throws InputError if every attempt fell before the push or diverged (a walker that cannot walk).
std::vector<FallSample> simulateFallRollout(const FallDatasetWalker& walker, const FallDatasetOptions& options,
                                            long long rollout);
/// Sample `index` of a dataset (simulates its whole rollout).
FallSample simulateFallSample(const FallDatasetWalker& walker, const FallDatasetOptions& options, long long index);

struct FallDatasetSummary {
    long long written = 0, total = 0, skipped = 0;  ///< new samples, samples in the file, already there
    long long fell = 0;                             ///< among the new ones
    double wall_seconds = 0;
};

/// Writes (or resumes) `path`: collective over all MPI ranks (rank r simulates the samples
/// r, r+N, ... of each batch; rank 0 writes them in order). An existing file is resumed: its
/// header must have the same definition, an incomplete last line is dropped, and the samples it
/// holds are skipped, so a resumed file equals an uninterrupted one byte for byte.
/// @throws InputError for a file that does not match (on every rank).
FallDatasetSummary generateFallDataset(const FallDatasetWalker& walker, const FallDatasetOptions& options,
                                       const std::string& path);

struct FallDataset {
    nlohmann::json header;
    std::vector<FallSample> samples;  ///< in index order
};
/// @throws InputError naming the file, line and column of what is wrong.
FallDataset readFallDataset(const std::string& path);
/// The rollout of each sample (index / observations_per_rollout of the header; 1 if absent):
/// samples of one rollout share a push, so they belong in one cross-validation fold.
std::vector<long long> fallRolloutGroups(const FallDataset& data);

/// The directory of the walking policy that made `data` ("standing" for the standing walker):
/// the directory the header names if its policy.exgp has the recorded checksum, else the first of
/// `candidates` (e.g. the shipped trained/walk of this checkout) that has it. A dataset made in
/// another clone thus finds its walker here.
/// @throws InputError if none matches (naming the checksum and where it looked).
std::string findDatasetWalker(const FallDataset& data, const std::vector<std::string>& candidates);

/// Column names of the data lines.
std::vector<std::string> fallDatasetColumns();

}  // namespace exoguard::learning
