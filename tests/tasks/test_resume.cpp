// Unit test: a training run killed with SIGKILL after a checkpoint and resumed ends with the
// same weights, Adam state, normaliser and RNG states, bit for bit, as a run never killed; two
// uninterrupted runs in separate processes agree bit for bit; an env failing on one rank stops
// all ranks with an error instead of a hang. The runs are child processes
// (learning_train_helper); with EXOGUARD_TEST_MPI_RANKS = N > 1 they run under mpiexec -np N.
#define BOOST_TEST_MODULE tasks_resume
#include <boost/test/unit_test.hpp>

#include "rl/checkpoint.h"
#include "tests/scratch_dir.h"

#include <spawn.h>
#include <sys/wait.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <vector>

extern char** environ;

using namespace exoguard::learning;
using exoguard::learning::test::ScratchDir;

namespace {

int rankCount() {
  const char* v = std::getenv("EXOGUARD_TEST_MPI_RANKS");
  return v ? std::atoi(v) : 1;
}

/// Runs the helper; returns the raw wait status.
int runHelper(const std::vector<std::string>& args) {
  std::vector<std::string> argv;
  if (rankCount() > 1) {
    argv = {EXOGUARD_MPIEXEC, "--allow-run-as-root", "--oversubscribe", "-np",
            std::to_string(rankCount())};
  }
  argv.push_back(EXOGUARD_TRAIN_HELPER);
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  pid_t pid;
  BOOST_REQUIRE_EQUAL(posix_spawn(&pid, cargv[0], nullptr, nullptr, cargv.data(), environ), 0);
  int status = 0;
  BOOST_REQUIRE_EQUAL(waitpid(pid, &status, 0), pid);
  return status;
}

std::filesystem::path writeConfig(const ScratchDir& dir) {
  return dir.write("ppo.toml", R"([training]
seed = 11
total_samples = 3072
samples_per_iteration = 512
checkpoint_every = 2
[ppo]
epochs = 3
minibatch_size = 128
[optimizer]
learning_rate = 3e-4
lr_schedule = "adaptive_kl"   # its rate is state: the resumed run must restore it
[network]
policy_hidden = [16, 16]
value_hidden = [16, 16]
)");
}

int countLogRows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  int rows = -1;  // header
  while (std::getline(in, line)) ++rows;
  return rows;
}

void checkSameState(const TrainingCheckpoint& a, const TrainingCheckpoint& b) {
  BOOST_CHECK_EQUAL(a.iteration, b.iteration);
  BOOST_CHECK_EQUAL(a.samplesDone, b.samplesDone);
  BOOST_CHECK(a.policyParameters == b.policyParameters);  // exact, every bit
  BOOST_CHECK(a.valueParameters == b.valueParameters);
  BOOST_CHECK(a.adamFirstMoment == b.adamFirstMoment);
  BOOST_CHECK(a.adamSecondMoment == b.adamSecondMoment);
  BOOST_CHECK_EQUAL(a.adamStepCount, b.adamStepCount);
  BOOST_CHECK_EQUAL(a.adaptiveLearningRate, b.adaptiveLearningRate);
  BOOST_CHECK_EQUAL(a.normalizerCount, b.normalizerCount);
  BOOST_CHECK(a.normalizerMean == b.normalizerMean);
  BOOST_CHECK(a.normalizerM2 == b.normalizerM2);
  BOOST_CHECK_EQUAL(a.updateRngState, b.updateRngState);
  BOOST_CHECK(a.rolloutRngStates == b.rolloutRngStates);
}

}  // namespace

BOOST_AUTO_TEST_CASE(killed_and_resumed_run_ends_with_the_same_weights) {
  BOOST_TEST_MESSAGE("MPI ranks: " << rankCount());
  ScratchDir dir("resume");
  const auto config = writeConfig(dir);
  const auto straight = dir.path() / "straight", again = dir.path() / "again",
             killed = dir.path() / "killed";
  const std::string cfg = config.string();

  BOOST_REQUIRE_EQUAL(runHelper({"--config", cfg, "--out", straight.string()}), 0);
  BOOST_REQUIRE_EQUAL(runHelper({"--config", cfg, "--out", again.string()}), 0);
  const TrainingCheckpoint s = readCheckpoint(straight / "checkpoint.bin");
  BOOST_CHECK_EQUAL(s.iteration, 6);
  BOOST_CHECK_EQUAL(s.rankCount, rankCount());
  BOOST_TEST_MESSAGE("adapted learning rate after 6 iterations: " << s.adaptiveLearningRate);
  BOOST_CHECK(std::isfinite(s.adaptiveLearningRate) && s.adaptiveLearningRate != 3e-4);
  checkSameState(s, readCheckpoint(again / "checkpoint.bin"));  // same seed, same ranks

  // Killed at the end of iteration 3, one iteration after the checkpoint of iteration 2.
  const int status = runHelper({"--config", cfg, "--out", killed.string(),
                                "--kill-after-iteration", "3"});
  if (rankCount() == 1) {
    BOOST_CHECK(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  } else {
    BOOST_CHECK(!(WIFEXITED(status) && WEXITSTATUS(status) == 0));  // mpiexec reports the kill
  }
  BOOST_REQUIRE(std::filesystem::exists(killed / "checkpoint.bin"));
  BOOST_CHECK_EQUAL(readCheckpoint(killed / "checkpoint.bin").iteration, 2);
  BOOST_CHECK_EQUAL(countLogRows(killed / "log.csv"), 3);  // iteration 3 was logged, not saved
  // Every checkpoint exports the deployable policy: the killed run has that of iteration 2.
  BOOST_CHECK(std::filesystem::exists(killed / "policy.exgp"));
  std::ifstream early(killed / "policy.exgp", std::ios::binary), final(straight / "policy.exgp", std::ios::binary);
  const std::string e2((std::istreambuf_iterator<char>(early)), {}), e6((std::istreambuf_iterator<char>(final)), {});
  BOOST_CHECK(!e2.empty() && e2 != e6);

  // A kill in the middle of a checkpoint write leaves a partial temp file; it must not matter.
  dir.write("killed/checkpoint.bin.tmp", "EXGCKPT\n partial");
  BOOST_REQUIRE_EQUAL(runHelper({"--config", cfg, "--out", killed.string(), "--resume"}), 0);
  const TrainingCheckpoint k = readCheckpoint(killed / "checkpoint.bin");
  checkSameState(s, k);
  BOOST_CHECK_EQUAL(countLogRows(killed / "log.csv"), 6);  // row 3 replaced, not duplicated
  // The exported policies agree byte for byte too.
  std::ifstream pa(straight / "policy.exgp", std::ios::binary), pb(killed / "policy.exgp", std::ios::binary);
  const std::string ea((std::istreambuf_iterator<char>(pa)), {}), eb((std::istreambuf_iterator<char>(pb)), {});
  BOOST_CHECK(!ea.empty() && ea == eb);
}

BOOST_AUTO_TEST_CASE(a_failing_environment_on_the_last_rank_stops_every_rank) {
  // Without the collective error check the other ranks would wait forever in a gather.
  ScratchDir dir("failure");
  const auto config = writeConfig(dir);
  const int status = runHelper({"--config", config.string(), "--out", (dir.path() / "out").string(),
                                "--fail-on-rank", std::to_string(rankCount() - 1)});
  BOOST_CHECK(WIFEXITED(status) && WEXITSTATUS(status) != 0);
  BOOST_CHECK(!std::filesystem::exists(dir.path() / "out" / "checkpoint.bin"));
}
