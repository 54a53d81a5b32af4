// Open MPI, initialised on first use, so that one binary runs with and without mpirun.
#pragma once

#include <string>
#include <vector>

namespace exoguard::learning {

/// MPI_COMM_WORLD, initialised lazily. Without mpirun, MPI_Init starts a singleton (rank 0 of
/// 1). If the caller initialised MPI already, it is used and not finalised here; otherwise it is
/// finalised at program exit. All collectives below are blocking, must be called by every rank
/// in the same order, and are deterministic (data are concatenated in rank order, never summed).
class MpiContext {
 public:
  /// Initialises MPI on the first call. @throws std::runtime_error if MPI_Init fails.
  static MpiContext& get();

  int getRank() const { return m_rank; }
  int getSize() const { return m_size; }
  bool isRoot() const { return m_rank == 0; }

  /// On rank 0: every rank's `local` in rank order (sizes may differ). Elsewhere: empty.
  std::vector<std::vector<double>> gatherToRoot(const std::vector<double>& local) const;
  /// Same for byte strings.
  std::vector<std::string> gatherToRoot(const std::string& local) const;
  /// Rank 0's `data` (size included) to every rank.
  void broadcastFromRoot(std::vector<double>& data) const;
  void broadcastFromRoot(std::string& bytes) const;
  /// True on every rank if `localFailed` is true on any rank (so that all ranks stop together).
  bool anyRank(bool localFailed) const;

 private:
  MpiContext();
  int m_rank = 0, m_size = 1;
};

}  // namespace exoguard::learning
