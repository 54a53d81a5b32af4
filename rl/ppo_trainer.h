// A complete PPO training run over MPI ranks: rollouts, updates, logs, checkpoints, export.
#pragma once

#include "rl/environment.h"
#include "rl/ppo_config.h"
#include "rl/running_normalizer.h"
#include "rl/training_log.h"

#include <Eigen/Core>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

namespace exoguard::learning {

/// Whether a run starts from scratch or from the checkpoint in the output directory.
enum class StartMode {
  kFresh,   ///< new run; an existing checkpoint in the output directory is an error
  kResume,  ///< continue from "<outputDir>/checkpoint.bin" (must exist)
};

/// Whether rank 0 prints a progress line per iteration.
enum class ProgressOutput { kTerminal, kSilent };

/// Where and how a run writes.
struct TrainerOptions {
  std::filesystem::path outputDir;  ///< created if missing
  StartMode start = StartMode::kFresh;
  ProgressOutput progress = ProgressOutput::kTerminal;
  std::string title = "PPO";        ///< figure title
  /// Called on every rank after each iteration, before its checkpoint (if one is written), so
  /// that state the hook keeps in files for the next iteration exists whenever the checkpoint does.
  /// The row is complete on rank 0; other ranks see iteration and samples only.
  std::function<void(const IterationLog&)> onIterationEnd;
  /// The task's left/right mirror of a raw observation and of an action, for
  /// [ppo] mirror_augmentation (each must be its own inverse). Symmetric data augmentation
  /// (Mittal et al. 2024): each sample is also learned as (mirror(o), mirror(a)) with the same
  /// advantage and return, and log π_old of the mirrored pair from the policy before the update.
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> mirrorObservation, mirrorAction;
};

/// What run() did.
struct TrainingSummary {
  std::int64_t iterations = 0;   ///< completed, total over sessions
  std::int64_t samples = 0;      ///< env steps, all ranks, total over sessions
  double lastMeanReturn = 0;     ///< mean return of the last iteration that ended an episode
};

/// PPO [Schulman 2017] with GAE [Schulman 2016], clipped surrogate, value loss, entropy bonus,
/// Adam, gradient-norm clipping, an LR schedule and running observation normalisation.
///
/// Parallelism (Open MPI, MpiContext): every rank builds its env with `factory(rank)`, collects
/// samplesPerIteration/size steps (the first samplesPerIteration % size ranks one more) with its
/// own RNG, computes GAE on its own trajectory, and sends the samples and its observation
/// statistics to rank 0. Rank 0 concatenates them in rank order, merges the normaliser, runs the
/// update (ppo_update.h) and broadcasts the parameters. For a given seed and rank count the
/// result is bit-identical run to run; without mpirun it is one rank.
///
/// Episodes start from env.reset(seed) with seeds drawn from the rank's RNG. The episode open at
/// the end of an iteration is bootstrapped in GAE (kTruncated) and continues in the next
/// iteration, except after a checkpoint: the iteration after checkpoint k starts new episodes on
/// every rank, in an uninterrupted run as in one resumed from k. So the env needs no state in
/// the checkpoint and a resumed run continues bit for bit; episodes can span up to
/// checkpointEvery iterations (so each rank's checkpointEvery × samplesPerIteration / size steps
/// should exceed a typical episode).
///
/// With [ppo] asymmetric_critic the value network takes [o; c], the env's m privileged critic
/// inputs appended (Environment::getCriticObservation), and the normaliser covers all n + m
/// components; the policy, its export and the mirror maps see only o and its n components.
///
/// Resuming needs the same network sizes, critic inputs, precision and rank count (checked, with an error
/// naming the checkpoint field). Other config values may change (e.g. a larger total_samples to
/// extend a run), but then the run is no longer identical to an uninterrupted one.
///
/// Files in outputDir (written by rank 0): checkpoint.bin (every checkpointEvery iterations and
/// at the end, atomically), log.csv, config.toml, learning_curve.{png,svg,gp} (at each
/// checkpoint), policy.exgp (the exported policy, at each checkpoint and at the end), with
/// [training] keep_policy_every = N also policies/iteration-NNNNNN.exgp at every N-th iteration's
/// checkpoint, and at the end summary.json (iterations, samples, ranks, last mean return, wall time).
class PpoTrainer {
 public:
  /// Builds the env, the networks and, for kResume, loads the checkpoint. Collective.
  /// @throws std::runtime_error on a bad config, a missing or incompatible checkpoint (naming
  /// the file and the field), or an env whose sizes do not match.
  PpoTrainer(EnvironmentFactory factory, PpoConfig config, TrainerOptions options);
  ~PpoTrainer();
  PpoTrainer(const PpoTrainer&) = delete;
  PpoTrainer& operator=(const PpoTrainer&) = delete;

  /// Trains until config.totalSamples are collected. Collective over all ranks.
  TrainingSummary run();

  /// φ = [θ, log σ] and ψ, converted to double; identical on every rank after run().
  Eigen::VectorXd getPolicyParameters() const;
  Eigen::VectorXd getValueParameters() const;
  /// Over [o; c]: n + m components with an asymmetric critic, of which the policy's are the first n.
  const RunningNormalizer& getNormalizer() const;
  std::int64_t getIteration() const;

  static std::filesystem::path getCheckpointPath(const std::filesystem::path& outputDir) {
    return outputDir / "checkpoint.bin";
  }
  static std::filesystem::path getExportedPolicyPath(const std::filesystem::path& outputDir) {
    return outputDir / "policy.exgp";
  }
  /// policies/iteration-NNNNNN.exgp: the exported policy kept at @p iteration ([training] keep_policy_every).
  static std::filesystem::path getKeptPolicyPath(const std::filesystem::path& outputDir, std::int64_t iteration);
  static std::filesystem::path getLogPath(const std::filesystem::path& outputDir) {
    return outputDir / "log.csv";
  }

  class Impl;

 private:
  std::unique_ptr<Impl> m_impl;
};

}  // namespace exoguard::learning
