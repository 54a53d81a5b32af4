// Per-iteration training log: a CSV file and a progress line on the terminal.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace exoguard::learning {

/// One row of the log (all ranks' data of one iteration).
struct IterationLog {
  std::int64_t iteration = 0;    ///< iterations completed, 1-based
  std::int64_t samples = 0;      ///< env steps so far, all ranks
  double meanReturn = 0;         ///< mean undiscounted return of episodes ended by the env this
                                 ///< iteration; NaN if none ended
  double meanEpisodeLength = 0;  ///< steps; NaN if none ended
  std::int64_t episodes = 0;     ///< episodes ended by the env this iteration
  double policyLoss = 0, valueLoss = 0, entropy = 0;  ///< means over minibatch steps
  double approxKl = 0;      ///< nats
  double clipFraction = 0;  ///< [0, 1]
  double gradNorm = 0;      ///< before clipping
  double learningRate = 0;
  double rolloutTime_s = 0, updateTime_s = 0;
  double wallTime_s = 0;    ///< since the start of training, across resumed sessions
};

/// Appends IterationLog rows to a CSV file with a header line; flushed after every row.
class TrainingLog {
 public:
  /// Column names in file order.
  static const char* getHeader();

  /// Opens `path`. kFresh truncates it; kResume keeps the rows with iteration ≤
  /// `keepThroughIteration` (the checkpoint's) and drops later ones, which a killed run may have
  /// written after its last checkpoint.
  enum class OpenMode { kFresh, kResume };
  TrainingLog(const std::filesystem::path& path, OpenMode mode, std::int64_t keepThroughIteration);

  void append(const IterationLog& row);
  const std::filesystem::path& getPath() const { return m_path; }

 private:
  std::filesystem::path m_path;
  std::ofstream m_out;
};

/// "iter 12/50  samples 24576  return 187.3  len 187  kl 0.0061  lr 2.7e-04  3.1 s" for stdout.
std::string formatProgressLine(const IterationLog& row, std::int64_t totalIterations);

}  // namespace exoguard::learning
