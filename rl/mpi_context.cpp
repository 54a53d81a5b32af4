#include "rl/mpi_context.h"

#include <mpi.h>

#include <stdexcept>
#include <string>

#if defined(__SANITIZE_ADDRESS__)
#define EXOGUARD_LSAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EXOGUARD_LSAN 1
#endif
#endif
#ifdef EXOGUARD_LSAN
#include <sanitizer/lsan_interface.h>
#endif

namespace exoguard::learning {
namespace {

/// Under the sanitizer build (tools/run_sanitized_tests.sh) the leak checker ignores what Open MPI
/// allocates while it starts and stops: its components keep their allocations until exit and are
/// unloaded before the check, so their leaks cannot be named by a suppression. Elsewhere: nothing.
struct IgnoreMpiLeaks {
#ifdef EXOGUARD_LSAN
  __lsan::ScopedDisabler disabler;
#endif
};

/// Finalises MPI at exit if this library initialised it.
struct MpiFinalizer {
  bool owned = false;
  ~MpiFinalizer() {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (owned && !finalized) {
      IgnoreMpiLeaks ignore;
      MPI_Finalize();
    }
  }
};

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) {
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(code, text, &length);
    throw std::runtime_error(std::string("MPI: ") + what + " failed: " + std::string(text, length));
  }
}

}  // namespace

MpiContext& MpiContext::get() {
  static MpiFinalizer finalizer;  // constructed first, so destroyed after the context
  static MpiContext context = [] {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) {
      IgnoreMpiLeaks ignore;
      check(MPI_Init(nullptr, nullptr), "MPI_Init");
      finalizer.owned = true;
    }
    return MpiContext();
  }();
  return context;
}

MpiContext::MpiContext() {
  check(MPI_Comm_rank(MPI_COMM_WORLD, &m_rank), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &m_size), "MPI_Comm_size");
}

std::vector<std::vector<double>> MpiContext::gatherToRoot(const std::vector<double>& local) const {
  long long count = static_cast<long long>(local.size());
  std::vector<long long> counts(m_size);
  check(MPI_Gather(&count, 1, MPI_LONG_LONG, counts.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD),
        "MPI_Gather(counts)");
  std::vector<std::vector<double>> out;
  if (m_rank == 0) {
    out.resize(m_size);
    out[0] = local;
    for (int r = 1; r < m_size; ++r) {
      out[r].resize(counts[r]);
      check(MPI_Recv(out[r].data(), int(counts[r]), MPI_DOUBLE, r, 17, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE),
            "MPI_Recv");
    }
  } else {
    check(MPI_Send(local.data(), int(local.size()), MPI_DOUBLE, 0, 17, MPI_COMM_WORLD), "MPI_Send");
  }
  return out;
}

std::vector<std::string> MpiContext::gatherToRoot(const std::string& local) const {
  long long count = static_cast<long long>(local.size());
  std::vector<long long> counts(m_size);
  check(MPI_Gather(&count, 1, MPI_LONG_LONG, counts.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD),
        "MPI_Gather(counts)");
  std::vector<std::string> out;
  if (m_rank == 0) {
    out.resize(m_size);
    out[0] = local;
    for (int r = 1; r < m_size; ++r) {
      out[r].resize(counts[r]);
      check(MPI_Recv(out[r].data(), int(counts[r]), MPI_CHAR, r, 18, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE),
            "MPI_Recv");
    }
  } else {
    check(MPI_Send(local.data(), int(local.size()), MPI_CHAR, 0, 18, MPI_COMM_WORLD), "MPI_Send");
  }
  return out;
}

void MpiContext::broadcastFromRoot(std::vector<double>& data) const {
  long long count = static_cast<long long>(data.size());
  check(MPI_Bcast(&count, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast(count)");
  data.resize(count);
  check(MPI_Bcast(data.data(), int(count), MPI_DOUBLE, 0, MPI_COMM_WORLD), "MPI_Bcast");
}

void MpiContext::broadcastFromRoot(std::string& bytes) const {
  long long count = static_cast<long long>(bytes.size());
  check(MPI_Bcast(&count, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast(count)");
  bytes.resize(count);
  check(MPI_Bcast(bytes.data(), int(count), MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
}

bool MpiContext::anyRank(bool localFailed) const {
  int local = localFailed ? 1 : 0, global = 0;
  check(MPI_Allreduce(&local, &global, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD), "MPI_Allreduce");
  return global != 0;
}

}  // namespace exoguard::learning
