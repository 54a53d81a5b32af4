// Hyper-parameters of a PPO run and their strict TOML parser.
#pragma once

#include "rl/lr_schedule.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace exoguard::learning {

/// When a PPO update checks [ppo] target_kl.
enum class KlStop : std::uint8_t { kEpoch = 0, kMinibatch = 1 };

/// Floating-point type of the networks and the optimiser.
enum class Precision : std::uint8_t { kFloat = 0, kDouble = 1 };

/// Everything that defines a PPO run [Schulman 2017]. TOML key in [brackets]; defaults follow
/// common continuous-control settings [Andrychowicz et al. 2021].
struct PpoConfig {
  // [training]
  std::uint64_t seed = 1;                 ///< master seed, [0, 2^63 − 1] (TOML integers are signed)
  std::int64_t totalSamples = 1'000'000;  ///< sample budget (env steps, all ranks), [1, 2^50];
                                          ///< rounded up to whole iterations
  int samplesPerIteration = 4096;         ///< env steps per iteration, all ranks, [1, 1e8]
  int checkpointEvery = 10;               ///< iterations between checkpoints, [1, 1e6]; episodes
                                          ///< restart after each (see PpoTrainer)
  /// Keep the exported policy of every checkpoint whose iteration is a multiple of this as
  /// policies/iteration-NNNNNN.exgp, so that snapshots can be ranked after the run (a training
  /// return does not rank them). 0 = off, [0, 1e6]; a multiple of checkpoint_every.
  int keepPolicyEvery = 0;
  /// A fresh run starts from the weights and observation statistics of this checkpoint (another
  /// run's checkpoint.bin, e.g. the young walker's for the older one) instead of random ones;
  /// Adam, the iteration count and the random streams start anew. The networks must have the
  /// same sizes. Ignored on --resume (the run's own checkpoint wins). Empty: random weights.
  /// Relative paths are taken from the working directory.
  std::string initCheckpoint;

  // [ppo]
  int epochs = 10;                 ///< passes over each iteration's data, [1, 1000]
  int minibatchSize = 256;         ///< samples per gradient step, [1, samplesPerIteration]
  double gamma = 0.99;             ///< discount γ, [0, 1]
  double gaeLambda = 0.95;         ///< GAE λ, [0, 1]
  double clipRatio = 0.2;          ///< ε of the clipped surrogate, (0, 1)
  double valueLossCoef = 0.5;      ///< c_V, [0, 1000]
  double entropyCoef = 0.0;        ///< c_H, [0, 1]
  double maxGradNorm = 0.5;        ///< global gradient-norm clip, (0, 1e6]
  double targetKl = 0.0;           ///< stop an iteration's update when approx KL > 1.5×; 0 = off, [0, 10]
  /// Where target_kl is checked: "epoch" (the mean KL of each finished epoch) or "minibatch"
  /// (stable-baselines3's: before each minibatch step, that minibatch's KL; the step is not taken).
  KlStop klStop = KlStop::kEpoch;
  bool normalizeAdvantages = true; ///< standardise Â within each minibatch
  /// Learn every sample also mirrored (left/right): needs the task's mirror maps
  /// (TrainerOptions::mirrorObservation, mirrorAction). Doubles the samples of each update.
  bool mirrorAugmentation = false;
  /// w of the mirror symmetry loss w·L_sym on the policy mean (ppo_loss.h, Yu, Turk & Liu 2018):
  /// needs the task's mirror maps, with an action mirror that is linear. 0 = off, [0, 1e4].
  double mirrorLossWeight = 0.0;
  /// ρ of temporally correlated exploration noise (rollout.h): ε_t = ρ ε_{t−1} + √(1 − ρ²) ξ_t, a
  /// stationary AR(1) with the same N(0, 1) marginal, restarted at each episode. 0 = independent
  /// draws (the default, bit for bit the runs before), [0, 1).
  double actionNoiseCorrelation = 0.0;
  /// Asymmetric actor-critic (Pinto et al. 2018): the value network also sees the task's privileged
  /// inputs (Environment::getCriticObservation), normalised with the observation; the policy, and so
  /// the exported one, sees the observation alone. Needs a task that has them; not with
  /// mirror_augmentation (mirrored samples would need mirrored privileged inputs). false = the
  /// runs before, bit for bit.
  bool asymmetricCritic = false;

  // [optimizer]
  double learningRate = 3e-4;           ///< α₀ of Adam, (0, 1]
  LrSchedule lrSchedule = LrSchedule::kLinear;  ///< "constant", "linear" or "adaptive_kl"
  double lrFinalFraction = 0.0;         ///< α at the end of the budget / α₀, [0, 1]
  /// "adaptive_kl": desired_kl (0, 1], lr_min and lr_max (0, 1] with lr_min ≤ learning_rate ≤ lr_max.
  AdaptiveLrLimits adaptiveLr;
  LrAdapt lrAdapt = LrAdapt::kMinibatch;  ///< "adaptive_kl": lr_adapt = "minibatch" or "update"
  double adamBeta1 = 0.9;               ///< [0, 1)
  double adamBeta2 = 0.999;             ///< [0, 1)
  double adamEpsilon = 1e-8;            ///< (0, 1)

  // [network]
  std::vector<int> policyHidden{64, 64};  ///< tanh widths of the policy mean, each [1, 4096]
  std::vector<int> valueHidden{64, 64};   ///< tanh widths of V, each [1, 4096]
  double initLogStd = -0.5;               ///< initial log σ (action units), [-10, 5]
  Precision precision = Precision::kDouble;  ///< "float" or "double"

  // [normalizer]
  bool normalizeObservations = true;  ///< [normalizer] enabled
  double observationClip = 10.0;      ///< [normalizer] clip, in standard deviations, (0, 1e6]

  /// Iterations of the budget: ceil(totalSamples / samplesPerIteration).
  std::int64_t getIterationCount() const {
    return (totalSamples + samplesPerIteration - 1) / samplesPerIteration;
  }
};

/// Checks that the training config at `path` is a whole one: it has a [training] table with
/// total_samples and each of `tables` (e.g. "env"). An empty or truncated file would otherwise
/// train with defaults. @throws InputError naming the file and what is missing.
void requireTrainingConfigTables(const std::filesystem::path& path, const std::vector<std::string>& tables);

/// Reads and parses `path` (TOML) with the sections [training], [ppo], [optimizer], [network],
/// [normalizer]; `otherSections` are top-level sections that belong to someone else and are
/// skipped (see parsePpoConfig() in ppo_config_toml.h). Strict: an unknown key, a wrong type or
/// an out-of-range value throws InputError (config/strict_toml.h: FILE:LINE: [section] key = VALUE: expected RANGE);
/// a syntax error names the line and column.
PpoConfig loadPpoConfig(const std::filesystem::path& path,
                        const std::vector<std::string>& otherSections = {});

/// The config as TOML text that loadPpoConfig() reads back to the same struct (written next to
/// the checkpoints for the record).
std::string formatPpoConfig(const PpoConfig& config);

/// Checks ranges that span fields (minibatchSize ≤ samplesPerIteration).
/// @throws InputError naming the fields.
void validatePpoConfig(const PpoConfig& config, const std::string& sourceName);

}  // namespace exoguard::learning
