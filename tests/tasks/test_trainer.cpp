// Unit tests of PpoTrainer in one process: the same seed gives bit-identical weights after N
// iterations (double and float), a different seed does not; output files; start-mode errors;
// deterministic policy evaluation.
#define BOOST_TEST_MODULE tasks_trainer
#include <boost/test/unit_test.hpp>

#include "rl/checkpoint.h"
#include "tasks/cartpole/cartpole_env.h"
#include "rl/exported_policy.h"
#include "rl/gaussian_policy.h"
#include "rl/policy_evaluation.h"
#include "rl/ppo_config_toml.h"
#include "rl/ppo_trainer.h"
#include "tests/scratch_dir.h"

#include <fstream>
#include <sstream>
#include <random>

using namespace exoguard::learning;
using exoguard::learning::test::contains;
using exoguard::learning::test::ScratchDir;

namespace {

PpoConfig smallConfig(std::uint64_t seed, Precision precision = Precision::kDouble) {
  PpoConfig c;
  c.seed = seed;
  c.samplesPerIteration = 512;
  c.totalSamples = 4 * 512;
  c.checkpointEvery = 2;
  c.epochs = 3;
  c.minibatchSize = 128;
  c.policyHidden = {16, 16};
  c.valueHidden = {16, 16};
  c.precision = precision;
  return c;
}

EnvironmentFactory cartPole() {
  return [](int) { return std::make_unique<CartPoleEnv>(); };
}

struct RunResult {
  Eigen::VectorXd policy, value, normalizerMean;
};

RunResult train(const PpoConfig& config, const std::filesystem::path& dir) {
  TrainerOptions options;
  options.outputDir = dir;
  options.progress = ProgressOutput::kSilent;
  PpoTrainer trainer(cartPole(), config, options);
  trainer.run();
  return {trainer.getPolicyParameters(), trainer.getValueParameters(),
          trainer.getNormalizer().getMean()};
}

std::string errorOfTrainer(const PpoConfig& config, const std::filesystem::path& dir, StartMode mode) {
  try {
    TrainerOptions options;
    options.outputDir = dir;
    options.start = mode;
    options.progress = ProgressOutput::kSilent;
    PpoTrainer trainer(cartPole(), config, options);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

std::string head(const std::filesystem::path& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), std::streamsize(n));
  return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(same_seed_gives_bit_identical_weights_after_n_iterations) {
  ScratchDir a("det_a"), b("det_b"), c("det_c");
  const RunResult ra = train(smallConfig(3), a.path());
  const RunResult rb = train(smallConfig(3), b.path());
  BOOST_CHECK(ra.policy == rb.policy);  // exact, every bit
  BOOST_CHECK(ra.value == rb.value);
  BOOST_CHECK(ra.normalizerMean == rb.normalizerMean);
  const RunResult rc = train(smallConfig(4), c.path());
  BOOST_CHECK(ra.policy != rc.policy);  // the seed matters
  // Training moved the weights (the test would pass vacuously otherwise).
  ScratchDir d("det_d");
  PpoConfig none = smallConfig(3);
  none.totalSamples = 512;
  BOOST_CHECK(train(none, d.path()).policy != ra.policy);
}

BOOST_AUTO_TEST_CASE(float_precision_is_deterministic_too) {
  ScratchDir a("detf_a"), b("detf_b");
  const RunResult ra = train(smallConfig(5, Precision::kFloat), a.path());
  const RunResult rb = train(smallConfig(5, Precision::kFloat), b.path());
  BOOST_CHECK(ra.policy == rb.policy);
  BOOST_CHECK(ra.value == rb.value);
  BOOST_CHECK(ra.policy.allFinite());
}

BOOST_AUTO_TEST_CASE(a_run_writes_log_checkpoint_figure_and_exported_policy) {
  ScratchDir dir("outputs");
  const RunResult r = train(smallConfig(6), dir.path());
  // log.csv: header plus one row per iteration.
  std::ifstream log(PpoTrainer::getLogPath(dir.path()));
  std::string line;
  std::getline(log, line);
  BOOST_CHECK_EQUAL(line, TrainingLog::getHeader());
  int rows = 0;
  while (std::getline(log, line)) ++rows;
  BOOST_CHECK_EQUAL(rows, 4);
  const TrainingCheckpoint c = readCheckpoint(PpoTrainer::getCheckpointPath(dir.path()));
  BOOST_CHECK_EQUAL(c.iteration, 4);
  BOOST_CHECK_EQUAL(c.samplesDone, 4 * 512);
  BOOST_CHECK(c.policyParameters == r.policy);
  BOOST_CHECK_EQUAL(loadPpoConfig(dir.path() / "config.toml").seed, 6u);
  BOOST_CHECK_EQUAL(head(dir.path() / "learning_curve.png", 4), std::string("\x89PNG"));
  BOOST_CHECK(contains(head(dir.path() / "learning_curve.svg", 400), "<svg"));
  std::ifstream summary(dir.path() / "summary.json");
  const std::string json((std::istreambuf_iterator<char>(summary)), {});
  BOOST_CHECK(contains(json, "\"iterations\": 4") && contains(json, "\"samples\": 2048"));
  const ExportedPolicy exported =
      ExportedPolicy::load(PpoTrainer::getExportedPolicyPath(dir.path()).string());
  BOOST_CHECK_EQUAL(exported.getObservationSize(), 4);
  BOOST_CHECK_EQUAL(exported.getActionSize(), 1);
}

BOOST_AUTO_TEST_CASE(keep_policy_every_keeps_the_policies_of_those_checkpoints) {
  ScratchDir dir("kept"), plain("kept_off");
  PpoConfig c = smallConfig(6);
  c.totalSamples = 6 * 512;
  c.checkpointEvery = 1;
  c.keepPolicyEvery = 2;
  train(c, dir.path());
  for (int i = 1; i <= 6; ++i)
    BOOST_TEST(std::filesystem::exists(PpoTrainer::getKeptPolicyPath(dir.path(), i)) == (i % 2 == 0), "iteration " << i);
  BOOST_TEST(PpoTrainer::getKeptPolicyPath(dir.path(), 4).filename() == "iteration-000004.exgp");
  // The last one kept is the run's final export, byte for byte; earlier ones differ from it.
  auto bytes = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  const std::string last = bytes(PpoTrainer::getExportedPolicyPath(dir.path()));
  BOOST_TEST(bytes(PpoTrainer::getKeptPolicyPath(dir.path(), 6)) == last);
  BOOST_TEST(bytes(PpoTrainer::getKeptPolicyPath(dir.path(), 2)) != last);
  ExportedPolicy::load(PpoTrainer::getKeptPolicyPath(dir.path(), 2).string());  // a deployable policy
  // Off by default: no policies/ folder.
  c.keepPolicyEvery = 0;
  train(c, plain.path());
  BOOST_TEST(!std::filesystem::exists(plain.path() / "policies"));
}

BOOST_AUTO_TEST_CASE(start_mode_errors_name_the_file) {
  ScratchDir dir("start_modes");
  const std::string none = errorOfTrainer(smallConfig(1), dir.path(), StartMode::kResume);
  BOOST_CHECK(contains(none, "cannot resume") && contains(none, "checkpoint.bin"));
  train(smallConfig(1), dir.path());
  const std::string exists = errorOfTrainer(smallConfig(1), dir.path(), StartMode::kFresh);
  BOOST_CHECK(contains(exists, "exists") && contains(exists, "--resume"));
  PpoConfig wider = smallConfig(1);
  wider.policyHidden = {32, 16};
  const std::string shape = errorOfTrainer(wider, dir.path(), StartMode::kResume);
  BOOST_TEST_MESSAGE(shape);
  BOOST_CHECK(contains(shape, "checkpoint.bin") && contains(shape, "'policy_hidden'"));
  PpoConfig single = smallConfig(1);
  single.precision = Precision::kFloat;
  BOOST_CHECK(contains(errorOfTrainer(single, dir.path(), StartMode::kResume), "'precision'"));
}

BOOST_AUTO_TEST_CASE(evaluation_runs_fixed_seed_episodes_and_caps_their_length) {
  CartPoleEnv env;
  const PolicyFunction zero = [](const Eigen::VectorXd&) { return Eigen::VectorXd::Zero(1); };
  const EvaluationResult free = evaluatePolicy(env, zero, 3, 10, 1000);
  BOOST_CHECK_EQUAL(free.returns.size(), 3u);
  BOOST_CHECK(free.meanReturn > 5 && free.meanReturn < 100);  // the pole falls without control
  BOOST_CHECK(free.returns == evaluatePolicy(env, zero, 3, 10, 1000).returns);  // seeded
  const EvaluationResult capped = evaluatePolicy(env, zero, 2, 10, 7);
  BOOST_CHECK(capped.lengths == (std::vector<int>{7, 7}));
  BOOST_CHECK_THROW(evaluatePolicy(env, zero, 0, 10, 7), std::invalid_argument);
}

namespace {

// One-step task seen only from one side: o uniform in [0.5, 1.5], reward -(a - o)^2. Its mirror
// (o -> -o, a -> -a) is a state the rollouts never visit.
class OneSidedTargetEnv : public Environment {
 public:
  int getObservationSize() const override { return 1; }
  int getActionSize() const override { return 1; }
  Eigen::VectorXd reset(std::uint64_t seed) override {
    std::mt19937_64 rng(seed);
    m_o = 0.5 + std::uniform_real_distribution<double>(0, 1)(rng);
    return Eigen::VectorXd::Constant(1, m_o);
  }
  StepResult step(const Eigen::VectorXd& a) override {
    StepResult r;
    r.reward = -(a[0] - m_o) * (a[0] - m_o);
    r.end = StepEnd::kTerminated;
    r.observation = Eigen::VectorXd::Constant(1, m_o);
    return r;
  }

 private:
  double m_o = 1;
};

double meanActionAt(const std::filesystem::path& dir, double o) {
  const ExportedPolicy p = ExportedPolicy::load(PpoTrainer::getExportedPolicyPath(dir).string());
  return double(p.calcAction(Eigen::VectorXf::Constant(1, float(o)))[0]);
}

double trainOneSided(const std::filesystem::path& dir, bool mirror, double mirrorLossWeight = 0) {
  PpoConfig c = smallConfig(11);
  c.totalSamples = 40 * 512;
  c.learningRate = 3e-3;
  c.mirrorAugmentation = mirror;
  c.mirrorLossWeight = mirrorLossWeight;
  TrainerOptions options;
  options.outputDir = dir;
  options.progress = ProgressOutput::kSilent;
  if (mirror || mirrorLossWeight > 0) {
    options.mirrorObservation = [](const Eigen::VectorXd& o) -> Eigen::VectorXd { return -o; };
    options.mirrorAction = [](const Eigen::VectorXd& a) -> Eigen::VectorXd { return -a; };
  }
  PpoTrainer trainer([](int) { return std::make_unique<OneSidedTargetEnv>(); }, c, options);
  trainer.run();
  return meanActionAt(dir, -1.0);
}

}  // namespace

BOOST_AUTO_TEST_CASE(mirror_augmentation_teaches_the_mirrored_states_it_never_visits) {
  ScratchDir with("mirror_on"), without("mirror_off");
  const double mirrored = trainOneSided(with.path(), true);
  const double plain = trainOneSided(without.path(), false);
  BOOST_TEST_MESSAGE("mean action at o = -1: " << mirrored << " with mirroring, " << plain << " without");
  BOOST_CHECK_CLOSE(meanActionAt(with.path(), 1.0), 1.0, 15.0);  // the visited side is learned
  BOOST_CHECK_SMALL(mirrored + 1.0, 0.15);                      // and its mirror image
  BOOST_CHECK_GT(std::abs(plain + 1.0), 0.5);                   // which plain PPO does not learn
}

// The symmetry loss (Yu, Turk & Liu 2018) reaches the unvisited mirror states through the policy
// mean alone: no mirrored samples enter the surrogate.
BOOST_AUTO_TEST_CASE(mirror_loss_teaches_the_mirrored_states_it_never_visits) {
  ScratchDir with("mirror_loss_on");
  const double mirrored = trainOneSided(with.path(), false, 1.0);
  BOOST_TEST_MESSAGE("mean action at o = -1 with the mirror loss: " << mirrored);
  BOOST_CHECK_CLOSE(meanActionAt(with.path(), 1.0), 1.0, 15.0);
  BOOST_CHECK_SMALL(mirrored + 1.0, 0.15);
  // The same run without the loss: see mirror_augmentation_teaches_... (|μ(-1) + 1| > 0.5).
}

BOOST_AUTO_TEST_CASE(mirror_loss_needs_maps_and_a_linear_action_mirror) {
  ScratchDir dir("mirror_loss_bad");
  PpoConfig c = smallConfig(1);
  c.mirrorLossWeight = 0.5;
  TrainerOptions options;
  options.outputDir = dir.path();
  options.progress = ProgressOutput::kSilent;
  try {
    PpoTrainer trainer(cartPole(), c, options);
    BOOST_ERROR("no error without maps");
  } catch (const std::runtime_error& e) {
    BOOST_CHECK(contains(e.what(), "mirror_loss_weight"));
  }
  options.mirrorObservation = [](const Eigen::VectorXd& o) -> Eigen::VectorXd { return -o; };
  options.mirrorAction = [](const Eigen::VectorXd& a) -> Eigen::VectorXd { return -a.array().cube().matrix(); };
  try {
    PpoTrainer trainer([](int) { return std::make_unique<OneSidedTargetEnv>(); }, c, options);
    BOOST_ERROR("no error with a non-linear action mirror");
  } catch (const std::runtime_error& e) {
    BOOST_CHECK(contains(e.what(), "linear action mirror"));
  }
}

BOOST_AUTO_TEST_CASE(mirror_augmentation_without_the_task_maps_is_an_error) {
  ScratchDir dir("mirror_nomaps");
  PpoConfig c = smallConfig(1);
  c.mirrorAugmentation = true;
  TrainerOptions options;
  options.outputDir = dir.path();
  options.progress = ProgressOutput::kSilent;
  try {
    PpoTrainer trainer(cartPole(), c, options);
    BOOST_ERROR("no error");
  } catch (const std::runtime_error& e) {
    BOOST_CHECK(contains(e.what(), "mirror_augmentation"));
  }
}

// lr_adapt = "update": one adaptation per iteration, on the update's largest minibatch KL. With a
// desired KL no update comes near (1.0: every KL < 0.5), the rate grows by 1.5 each iteration up
// to lr_max; with a tiny one (every KL > 2e-12) it shrinks by 1.5 each iteration to lr_min.
BOOST_AUTO_TEST_CASE(the_update_adaptive_rate_moves_once_per_iteration) {
  auto ratesOf = [](const PpoConfig& c, const std::filesystem::path& dir) {
    train(c, dir);
    std::ifstream log(PpoTrainer::getLogPath(dir));
    std::string line;
    std::getline(log, line);
    std::vector<double> rates;
    while (std::getline(log, line)) {
      std::stringstream row(line);
      std::string cell;
      for (int k = 0; k < 12; ++k) std::getline(row, cell, ',');  // learning_rate is column 12
      rates.push_back(std::stod(cell));
    }
    return rates;
  };
  {
    std::stringstream header(TrainingLog::getHeader());
    std::string cell;
    for (int k = 0; k < 12; ++k) std::getline(header, cell, ',');
    BOOST_REQUIRE_EQUAL(cell, "learning_rate");
  }
  PpoConfig c = smallConfig(4);
  c.lrSchedule = LrSchedule::kAdaptiveKl;
  c.lrAdapt = LrAdapt::kUpdate;
  c.learningRate = 1e-4;
  c.adaptiveLr = AdaptiveLrLimits{1.0, 1e-6, 2e-4};
  ScratchDir up("adapt_update_up"), down("adapt_update_down");
  const std::vector<double> rising = ratesOf(c, up.path());
  BOOST_REQUIRE_EQUAL(rising.size(), 4u);
  BOOST_CHECK_CLOSE(rising[0], 1e-4, 1e-6);  // percent: log.csv keeps 10 digits
  BOOST_CHECK_CLOSE(rising[1], 1.5e-4, 1e-6);
  BOOST_CHECK_CLOSE(rising[2], 2e-4, 1e-6);  // clamped at lr_max
  BOOST_CHECK_CLOSE(rising[3], 2e-4, 1e-6);
  c.adaptiveLr = AdaptiveLrLimits{1e-12, 5e-5, 1e-3};
  const std::vector<double> falling = ratesOf(c, down.path());
  BOOST_CHECK_CLOSE(falling[1], 1e-4 / 1.5, 1e-6);
  BOOST_CHECK_CLOSE(falling[2], 5e-5, 1e-6);  // clamped at lr_min
}

// ---- The asymmetric critic ([ppo] asymmetric_critic) ------------------------------------------

namespace {

// Episodes of 8 steps whose reward h = ±1 (drawn at reset) the observation (the step count) does
// not show; the critic's privileged input is h itself. Actions cost −0.1 a², so the policy learns.
class HiddenSignEnv : public Environment {
 public:
  int getObservationSize() const override { return 1; }
  int getActionSize() const override { return 1; }
  int getCriticObservationSize() const override { return 1; }
  Eigen::VectorXd reset(std::uint64_t seed) override {
    std::mt19937_64 rng(seed);
    m_sign = std::uniform_int_distribution<int>(0, 1)(rng) ? 1.0 : -1.0;
    m_step = 0;
    return Eigen::VectorXd::Constant(1, 0.0);
  }
  StepResult step(const Eigen::VectorXd& a) override {
    StepResult r;
    ++m_step;
    r.reward = m_sign - 0.1 * a[0] * a[0];
    r.end = m_step == 8 ? StepEnd::kTerminated : StepEnd::kContinue;
    r.observation = Eigen::VectorXd::Constant(1, double(m_step));
    return r;
  }
  Eigen::VectorXd getCriticObservation() const override { return Eigen::VectorXd::Constant(1, m_sign); }

 private:
  double m_sign = 1;
  int m_step = 0;
};

PpoConfig hiddenSignConfig(bool asymmetric) {
  PpoConfig c = smallConfig(21);
  c.totalSamples = 24 * 512;
  c.learningRate = 3e-3;
  c.asymmetricCritic = asymmetric;
  return c;
}

// Trains on HiddenSignEnv; returns the value loss of the last iteration.
double trainHiddenSign(const PpoConfig& c, const std::filesystem::path& dir, StartMode start = StartMode::kFresh,
                       RunResult* result = nullptr) {
  TrainerOptions options;
  options.outputDir = dir;
  options.progress = ProgressOutput::kSilent;
  options.start = start;
  double valueLoss = 0;
  options.onIterationEnd = [&](const IterationLog& row) { valueLoss = row.valueLoss; };
  PpoTrainer trainer([](int) { return std::make_unique<HiddenSignEnv>(); }, c, options);
  trainer.run();
  if (result) *result = {trainer.getPolicyParameters(), trainer.getValueParameters(), trainer.getNormalizer().getMean()};
  return valueLoss;
}

}  // namespace

// The point of the privileged inputs: returns that the observation cannot tell apart become
// predictable, so the value loss (and the noise in the advantages) falls.
BOOST_AUTO_TEST_CASE(an_asymmetric_critic_predicts_returns_the_observation_cannot_tell) {
  ScratchDir plainDir("asym_plain"), asymDir("asym_on");
  const double plain = trainHiddenSign(hiddenSignConfig(false), plainDir.path());
  const double asymmetric = trainHiddenSign(hiddenSignConfig(true), asymDir.path());
  BOOST_TEST_MESSAGE("last value loss: plain " << plain << ", asymmetric " << asymmetric);
  // Returns Σ h over the steps left: the plain critic is left with their variance, about 10.
  BOOST_CHECK_GT(plain, 3.0);
  BOOST_CHECK_LT(asymmetric, 0.2 * plain);
}

// The policy and its export see the observation alone: the exported policy has the task's 1 input
// and the normaliser of that input, and the checkpoint records the critic's extra input.
BOOST_AUTO_TEST_CASE(an_asymmetric_run_exports_the_policy_with_its_own_normaliser) {
  ScratchDir dir("asym_export");
  PpoConfig c = hiddenSignConfig(true);
  c.totalSamples = 2 * 512;
  TrainerOptions options;
  options.outputDir = dir.path();
  options.progress = ProgressOutput::kSilent;
  PpoTrainer trainer([](int) { return std::make_unique<HiddenSignEnv>(); }, c, options);
  trainer.run();
  BOOST_REQUIRE_EQUAL(trainer.getNormalizer().getSize(), 2);  // [o; c]
  BOOST_CHECK_GT(trainer.getNormalizer().calcVariance()(1), 0.5);  // c = ±1 was seen
  const ExportedPolicy exported = ExportedPolicy::load(PpoTrainer::getExportedPolicyPath(dir.path()).string());
  BOOST_REQUIRE_EQUAL(exported.getObservationSize(), 1);
  GaussianPolicy<double> policy(1, c.policyHidden, 1, 0.0);
  policy.setParameters(trainer.getPolicyParameters());
  const RunningNormalizer own = trainer.getNormalizer().head(1);
  for (double o : {0.0, 3.0, 7.0}) {
    const double expected = policy.calcMean(own.normalize(Eigen::VectorXd::Constant(1, o)))(0);
    BOOST_CHECK_SMALL(double(exported.calcAction(Eigen::VectorXf::Constant(1, float(o)))(0)) - expected, 1e-5);
  }
  const TrainingCheckpoint ckpt = readCheckpoint(PpoTrainer::getCheckpointPath(dir.path()));
  BOOST_CHECK_EQUAL(ckpt.observationSize, 1);
  BOOST_CHECK_EQUAL(ckpt.criticObservationSize, 1);
  BOOST_CHECK_EQUAL(ckpt.normalizerMean.size(), 2);
  BOOST_CHECK_EQUAL(trainer.getValueParameters().size(), (2 * 16 + 16) + (16 * 16 + 16) + (16 + 1));
  std::ifstream summary(dir.path() / "summary.json");
  const std::string json((std::istreambuf_iterator<char>(summary)), {});
  BOOST_CHECK(contains(json, "\"critic_observation_size\": 1"));
}

// A resumed asymmetric run ends where the uninterrupted one does, bit for bit; resuming it with the
// critic switched off is bad input naming the field.
BOOST_AUTO_TEST_CASE(an_asymmetric_run_resumes_bit_for_bit_and_only_as_one) {
  ScratchDir whole("asym_whole"), split("asym_split");
  PpoConfig c = hiddenSignConfig(true);
  c.lrSchedule = LrSchedule::kConstant;  // so that the shorter first half changes nothing
  c.totalSamples = 4 * 512;
  RunResult all, resumed;
  trainHiddenSign(c, whole.path(), StartMode::kFresh, &all);
  PpoConfig half = c;
  half.totalSamples = 2 * 512;
  trainHiddenSign(half, split.path());
  trainHiddenSign(c, split.path(), StartMode::kResume, &resumed);
  BOOST_CHECK(all.policy == resumed.policy);
  BOOST_CHECK(all.value == resumed.value);
  BOOST_CHECK(all.normalizerMean == resumed.normalizerMean);
  PpoConfig off = c;
  off.asymmetricCritic = false;
  try {
    trainHiddenSign(off, split.path(), StartMode::kResume);
    BOOST_ERROR("no error");
  } catch (const std::runtime_error& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_CHECK(contains(e.what(), "'critic_observation_size'") && contains(e.what(), "asymmetric_critic = false"));
  }
}

BOOST_AUTO_TEST_CASE(an_asymmetric_critic_needs_a_task_with_privileged_inputs) {
  ScratchDir dir("asym_cartpole");
  PpoConfig c = smallConfig(1);
  c.asymmetricCritic = true;
  const std::string e = errorOfTrainer(c, dir.path(), StartMode::kFresh);
  BOOST_CHECK(contains(e, "asymmetric_critic = true") && contains(e, "no privileged"));
  c.mirrorAugmentation = true;
  try {
    validatePpoConfig(c, "test.toml");
    BOOST_ERROR("no error");
  } catch (const std::runtime_error& err) {
    BOOST_CHECK(contains(err.what(), "'test.toml'") && contains(err.what(), "mirror_augmentation"));
  }
}

// [training] init_checkpoint: a fresh run starts from another run's weights and observation
// statistics (the older walker from the young one's), at iteration 0 with its own random streams;
// networks of other sizes and a missing file are bad input naming the key.
BOOST_AUTO_TEST_CASE(a_fresh_run_starts_from_another_runs_weights) {
  ScratchDir dir("init_checkpoint");
  const PpoConfig a = smallConfig(6);
  const RunResult first = train(a, dir.path() / "a");
  const TrainingCheckpoint saved = readCheckpoint(dir.path() / "a" / "checkpoint.bin");
  PpoConfig b = smallConfig(7);
  b.initCheckpoint = (dir.path() / "a" / "checkpoint.bin").string();
  {
    TrainerOptions options;
    options.outputDir = dir.path() / "b";
    options.progress = ProgressOutput::kSilent;
    PpoTrainer trainer(cartPole(), b, options);
    BOOST_CHECK_EQUAL(trainer.getIteration(), 0);
    BOOST_CHECK(trainer.getPolicyParameters() == saved.policyParameters);
    BOOST_CHECK(trainer.getPolicyParameters() == first.policy);
    BOOST_CHECK(trainer.getValueParameters() == saved.valueParameters);
    BOOST_CHECK(trainer.getNormalizer().getMean() == first.normalizerMean);
    BOOST_CHECK_EQUAL(trainer.getNormalizer().getCount(), saved.normalizerCount);
    trainer.run();  // and it trains on from there
    BOOST_CHECK(trainer.getPolicyParameters() != saved.policyParameters);
  }
  // The config records it, and reads back.
  const std::string text = formatPpoConfig(b);
  BOOST_CHECK(contains(text, "init_checkpoint = "));
  BOOST_CHECK_EQUAL(parsePpoConfig(toml::parse(text), "b.toml").initCheckpoint, b.initCheckpoint);
  PpoConfig wrong = b;
  wrong.policyHidden = {8, 8};
  BOOST_CHECK(contains(errorOfTrainer(wrong, dir.path() / "c", StartMode::kFresh), "init_checkpoint"));
  BOOST_CHECK(contains(errorOfTrainer(wrong, dir.path() / "c", StartMode::kFresh), "policy [16, 16]"));
  PpoConfig missing = b;
  missing.initCheckpoint = (dir.path() / "nothing.bin").string();
  BOOST_CHECK(contains(errorOfTrainer(missing, dir.path() / "d", StartMode::kFresh), "no such file"));
}
