// The versioned checkpoint file of a PPO run: everything needed to continue bit for bit.
#pragma once

#include "rl/ppo_config.h"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace exoguard::learning {

/// The state of a run after `iteration` iterations. Parameters and Adam moments are stored as
/// float64 whatever the precision (float → double → float is exact).
struct TrainingCheckpoint {
  Precision precision = Precision::kDouble;
  int observationSize = 0, actionSize = 0;
  /// m, the privileged critic inputs ([ppo] asymmetric_critic; version ≥ 3, else 0): the value
  /// network takes observationSize + m inputs.
  int criticObservationSize = 0;
  std::vector<int> policyHidden, valueHidden;
  int rankCount = 1;               ///< MPI ranks of the run (resume needs the same number)
  std::int64_t iteration = 0;      ///< iterations completed
  std::int64_t samplesDone = 0;    ///< env steps collected so far, all ranks
  double wallTime_s = 0;           ///< training wall time so far (all sessions)
  Eigen::VectorXd policyParameters;  ///< φ = [θ, log σ]
  Eigen::VectorXd valueParameters;   ///< ψ
  Eigen::VectorXd adamFirstMoment, adamSecondMoment;  ///< m, v over [φ, ψ]
  std::int64_t adamStepCount = 0;                     ///< t
  /// α of the next update under lr_schedule = "adaptive_kl" (version ≥ 2); NaN: not adapted yet
  /// (a version-1 file, or another schedule): the run starts from [optimizer] learning_rate.
  double adaptiveLearningRate = std::numeric_limits<double>::quiet_NaN();
  double normalizerCount = 0;
  Eigen::VectorXd normalizerMean, normalizerM2;  ///< (observationSize + criticObservationSize)
  std::string updateRngState;                 ///< minibatch shuffling RNG (std::mt19937_64 text)
  std::vector<std::string> rolloutRngStates;  ///< one per rank, rank order
  std::string configToml;                     ///< formatPpoConfig() of the run, for the record
  /// One per rank, rank order: Environment::getResumeState() of the rank's env (version ≥ 4; an
  /// older file reads as empty states). Empty when the encoder is given none.
  std::vector<std::string> envStates;
};

/// Current format version of checkpoint files.
/// 2 adds "adam.rate" (the adaptive learning rate); 3 adds "critic_observation_size" (the
/// asymmetric critic); 4 adds "env.rank.K" (what each rank's env keeps across episodes, e.g. a
/// bank of starts). Version-1 to -3 files still load.
constexpr std::uint32_t kCheckpointVersion = 4;

/// Bytes of a checkpoint: magic "EXGCKPT\n", u32 version, named fields (binary_io.h), checksum.
std::string encodeCheckpoint(const TrainingCheckpoint& checkpoint);
/// Parses encodeCheckpoint() output. @param source the file name for messages.
/// @throws std::runtime_error naming `source` and the field for a wrong magic, an unknown
/// version, a checksum mismatch, a missing field or inconsistent sizes.
TrainingCheckpoint decodeCheckpoint(std::string bytes, const std::string& source);

/// encodeCheckpoint() written with writeFileAtomically().
void writeCheckpoint(const TrainingCheckpoint& checkpoint, const std::filesystem::path& path);
/// Reads and decodes `path`.
TrainingCheckpoint readCheckpoint(const std::filesystem::path& path);

}  // namespace exoguard::learning
