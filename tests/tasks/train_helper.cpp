// A small training program for the tests that need a separate process (kill-and-resume, runs
// under mpirun): trains PPO on the Simbody cart-pole.
//   learning_train_helper --config FILE --out DIR [--resume] [--kill-after-iteration K]
// --kill-after-iteration K: rank 0 sends itself SIGKILL at the end of iteration K (after the
// checkpoint of that iteration, if any), as an abrupt crash would.
// --fail-on-rank R: the environment of rank R throws at its 50th step (error propagation test).
#include "tasks/cartpole/cartpole_env.h"
#include "rl/mpi_context.h"
#include "rl/ppo_trainer.h"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>

using namespace exoguard::learning;

namespace {
/// A cart-pole that throws at its 50th step.
class FailingEnv final : public Environment {
 public:
  int getObservationSize() const override { return m_env.getObservationSize(); }
  int getActionSize() const override { return m_env.getActionSize(); }
  Eigen::VectorXd reset(std::uint64_t seed) override { return m_env.reset(seed); }
  StepResult step(const Eigen::VectorXd& action) override {
    if (++m_steps == 50) throw std::runtime_error("FailingEnv: simulated failure at step 50");
    return m_env.step(action);
  }

 private:
  CartPoleEnv m_env;
  int m_steps = 0;
};
}  // namespace

int main(int argc, char** argv) {
  std::string config, out;
  bool resume = false;
  long killAfter = -1;
  int failOnRank = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--config" && i + 1 < argc) config = argv[++i];
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "--resume") resume = true;
    else if (a == "--kill-after-iteration" && i + 1 < argc) killAfter = std::stol(argv[++i]);
    else if (a == "--fail-on-rank" && i + 1 < argc) failOnRank = std::stoi(argv[++i]);
    else {
      std::fprintf(stderr, "learning_train_helper: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (config.empty() || out.empty()) {
    std::fprintf(stderr, "usage: learning_train_helper --config FILE --out DIR [--resume] "
                         "[--kill-after-iteration K] [--fail-on-rank R]\n");
    return 2;
  }
  try {
    TrainerOptions options;
    options.outputDir = out;
    options.start = resume ? StartMode::kResume : StartMode::kFresh;
    options.progress = ProgressOutput::kSilent;
    options.title = "cart-pole (test helper)";
    options.onIterationEnd = [killAfter](const IterationLog& row) {
      if (row.iteration == killAfter && MpiContext::get().isRoot()) std::raise(SIGKILL);
    };
    auto factory = [failOnRank](int rank) -> std::unique_ptr<Environment> {
      if (rank == failOnRank) return std::make_unique<FailingEnv>();
      return std::make_unique<CartPoleEnv>();
    };
    PpoTrainer trainer(factory, loadPpoConfig(config), options);
    const TrainingSummary s = trainer.run();
    if (MpiContext::get().isRoot())
      std::printf("iterations %lld samples %lld last_mean_return %.6g\n", (long long)s.iterations,
                  (long long)s.samples, s.lastMeanReturn);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "learning_train_helper: %s\n", e.what());
    return 1;
  }
  return 0;
}
