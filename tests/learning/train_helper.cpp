// A small training program for the tests that need a separate process (kill-and-resume, runs
// under mpirun): trains PPO on the Simbody cart-pole.
//   learning_train_helper --config FILE --out DIR [--resume] [--kill-after-iteration K]
// --kill-after-iteration K: rank 0 sends itself SIGKILL at the end of iteration K (after the
// checkpoint of that iteration, if any), as an abrupt crash would.
#include "learning/envs/cartpole_env.h"
#include "learning/mpi_context.h"
#include "learning/ppo_trainer.h"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>

using namespace exoguard::learning;

int main(int argc, char** argv) {
  std::string config, out;
  bool resume = false;
  long killAfter = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--config" && i + 1 < argc) config = argv[++i];
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "--resume") resume = true;
    else if (a == "--kill-after-iteration" && i + 1 < argc) killAfter = std::stol(argv[++i]);
    else {
      std::fprintf(stderr, "learning_train_helper: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (config.empty() || out.empty()) {
    std::fprintf(stderr, "usage: learning_train_helper --config FILE --out DIR [--resume] "
                         "[--kill-after-iteration K]\n");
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
    PpoTrainer trainer([](int) { return std::make_unique<CartPoleEnv>(); }, loadPpoConfig(config),
                       options);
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
