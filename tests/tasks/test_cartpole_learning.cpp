// Validation of the learning core: PPO learns to balance a Simbody cart-pole.
//
// Task: CartPoleEnv (Gym CartPole-v1 physics on Simbody, continuous force, 500-step limit, so
// the maximum return is 500). Config: tests/tasks/data/cartpole_ppo.toml (seed 1, 61 440
// samples). Run with 1 rank (learning_cartpole) and under mpiexec with 2 (learning_cartpole_2ranks).
// Thresholds: an untrained policy balances ~20–40 steps; with this budget the stochastic policy's
// mean return over the last 3 iterations must reach 400, and the deterministic exported policy
// (mean action) must average ≥ 475 over 5 fresh episodes. Both hold with margin at this seed:
// with 1 rank the mean return was 500 from iteration 7 (14 k samples) on; with 2 ranks it reached
// 440–500 at iterations 7–12, dipped to ~300 at 13–16 and was 500 from iteration 24 on (measured
// 2026-12-13); an untrained policy scores 25–30.
// What this does not prove: that PPO learns the 53-D walking task or any harder task, or that
// the thresholds hold for every seed (one seed is tested, for determinism).
#define BOOST_TEST_MODULE tasks_cartpole_learning
#include <boost/test/unit_test.hpp>

#include "tasks/cartpole/cartpole_env.h"
#include "rl/exported_policy.h"
#include "rl/gaussian_policy.h"
#include "rl/mpi_context.h"
#include "rl/policy_evaluation.h"
#include "rl/ppo_trainer.h"
#include "tests/scratch_dir.h"

#include <chrono>
#include <fstream>
#include <sstream>

using namespace exoguard::learning;
using exoguard::learning::test::ScratchDir;

namespace {

std::vector<double> readMeanReturns(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (int c = 0; c < 3; ++c) std::getline(ss, cell, ',');
    out.push_back(std::stod(cell));
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(ppo_balances_the_simbody_cart_pole_within_the_budget) {
  const MpiContext& mpi = MpiContext::get();
  const PpoConfig config =
      loadPpoConfig(std::filesystem::path(EXOGUARD_SOURCE_DIR) / "tests/tasks/data/cartpole_ppo.toml");
  ScratchDir dir("cartpole_rank" + std::to_string(mpi.getRank()));
  TrainerOptions options;
  options.outputDir = dir.path();
  options.title = "PPO on the Simbody cart-pole, " + std::to_string(mpi.getSize()) + " rank(s)";
  const auto t0 = std::chrono::steady_clock::now();
  PpoTrainer trainer([](int) { return std::make_unique<CartPoleEnv>(); }, config, options);
  const TrainingSummary summary = trainer.run();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BOOST_TEST_MESSAGE("ranks " << mpi.getSize() << ": " << summary.samples << " samples in "
                              << seconds << " s, last mean return " << summary.lastMeanReturn);
  std::printf("learning_cartpole: %d rank(s), %lld samples, %.1f s\n", mpi.getSize(),
              (long long)summary.samples, seconds);
  BOOST_CHECK_EQUAL(summary.samples, 61440);

  // Deterministic evaluation of the trained policy (every rank holds the same weights).
  const int n = 4, k = 1;
  GaussianPolicy<double> policy(n, config.policyHidden, k, config.initLogStd);
  policy.setParameters(trainer.getPolicyParameters());
  const RunningNormalizer& normalizer = trainer.getNormalizer();
  CartPoleEnv env;
  const EvaluationResult eval = evaluatePolicy(
      env, [&](const Eigen::VectorXd& o) { return policy.calcMean(normalizer.normalize(o)); }, 5,
      1000, 500);
  BOOST_TEST_MESSAGE("deterministic mean return " << eval.meanReturn);
  BOOST_CHECK_GE(eval.meanReturn, 475.0);

  if (mpi.isRoot()) {
    const std::vector<double> returns = readMeanReturns(PpoTrainer::getLogPath(dir.path()));
    BOOST_REQUIRE_EQUAL(returns.size(), 30u);
    BOOST_CHECK_LT(returns.front(), 100.0);  // it had to learn
    const double last3 = (returns[27] + returns[28] + returns[29]) / 3;
    BOOST_TEST_MESSAGE("mean return of the last 3 iterations " << last3);
    BOOST_CHECK_GE(last3, 400.0);
    // The exported policy (float32, Eigen only) gives the same actions as the trained one.
    const ExportedPolicy exported =
        ExportedPolicy::load(PpoTrainer::getExportedPolicyPath(dir.path()).string());
    Eigen::VectorXd o = env.reset(77);
    const double a = policy.calcMean(normalizer.normalize(o))(0);
    const double b = exported.calcAction(Eigen::VectorXf(o.cast<float>()))(0);
    BOOST_CHECK_SMALL(a - b, 1e-4 * (1 + std::abs(a)));
  }
}
