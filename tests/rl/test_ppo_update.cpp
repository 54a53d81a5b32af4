// Unit tests of runPpoUpdate: minibatch bookkeeping, the target-KL early stop, determinism for a
// seeded shuffle, and the property that the update lowers the PPO loss on its own batch.
#define BOOST_TEST_MODULE rl_ppo_update
#include <boost/test/unit_test.hpp>

#include "rl/ppo_update.h"
#include "tests/rl/tolerance.h"

#include <cmath>

#include <random>

using namespace exoguard::learning;
using exoguard::learning::test::isClose;

namespace {

struct Problem {
  GaussianPolicy<double> policy{4, {16}, 2, -0.5};
  ValueNetwork<double> value{4, {16}};
  PpoMinibatch<double> data;
  PpoConfig config;
  Problem() {
    std::mt19937_64 rng(3);
    std::normal_distribution<double> normal;
    policy.initialize(rng);
    value.initialize(rng);
    const int N = 300;
    data.observations.resize(4, N);
    for (Eigen::Index i = 0; i < data.observations.size(); ++i) data.observations.data()[i] = normal(rng);
    data.actions.resize(2, N);
    data.logProbOld.resize(N);
    data.advantages.resize(N);
    data.returns.resize(N);
    for (int i = 0; i < N; ++i) {
      const Eigen::VectorXd mean = policy.calcMean(Eigen::VectorXd(data.observations.col(i)));
      data.actions.col(i) = policy.sampleAction(mean, rng);
      data.logProbOld(i) = policy.calcLogProb(mean, data.actions.col(i));
      // A learnable signal: actions with a positive first component are good.
      data.advantages(i) = data.actions(0, i) - mean(0);
      data.returns(i) = data.observations(0, i);
    }
    config.samplesPerIteration = N;
    config.epochs = 4;
    config.minibatchSize = 64;
    config.normalizeAdvantages = false;
  }
  Adam<double> makeAdam() const {
    return Adam<double>(policy.getParameterCount() + value.getParameterCount(), AdamSettings{});
  }
  double loss(const GaussianPolicy<double>& p, const ValueNetwork<double>& v) const {
    return calcPpoLoss(p, v, data, PpoLossWeights{config.clipRatio, config.valueLossCoef, 0.0},
                       nullptr, nullptr)
        .total;
  }
};

}  // namespace

BOOST_FIXTURE_TEST_CASE(update_counts_minibatches_and_lowers_the_loss, Problem) {
  GaussianPolicy<double> p = policy;
  ValueNetwork<double> v = value;
  Adam<double> adam = makeAdam();
  std::mt19937_64 rng(1);
  const double before = loss(p, v);
  const PpoUpdateStats stats = runPpoUpdate(p, v, adam, data, config, 1e-3, rng);
  BOOST_CHECK_EQUAL(stats.epochsDone, 4);
  BOOST_CHECK_EQUAL(stats.minibatchSteps, 4 * 5);  // ceil(300 / 64) = 5 per epoch
  BOOST_CHECK_EQUAL(adam.getStepCount(), 20);
  const double after = loss(p, v);
  BOOST_TEST_MESSAGE("loss " << before << " -> " << after);
  BOOST_CHECK_LT(after, before);
  BOOST_CHECK(stats.approxKl > 0 && stats.gradNorm > 0);
}

BOOST_FIXTURE_TEST_CASE(a_seeded_shuffle_gives_identical_updates, Problem) {
  GaussianPolicy<double> p1 = policy, p2 = policy;
  ValueNetwork<double> v1 = value, v2 = value;
  Adam<double> a1 = makeAdam(), a2 = makeAdam();
  std::mt19937_64 r1(9), r2(9);
  runPpoUpdate(p1, v1, a1, data, config, 1e-3, r1);
  runPpoUpdate(p2, v2, a2, data, config, 1e-3, r2);
  BOOST_CHECK(p1.getParameters() == p2.getParameters());
  BOOST_CHECK(v1.getParameters() == v2.getParameters());
}

BOOST_FIXTURE_TEST_CASE(target_kl_stops_the_epochs_early, Problem) {
  config.targetKl = 1e-9;  // any step exceeds 1.5 × this
  GaussianPolicy<double> p = policy;
  ValueNetwork<double> v = value;
  Adam<double> adam = makeAdam();
  std::mt19937_64 rng(1);
  const PpoUpdateStats stats = runPpoUpdate(p, v, adam, data, config, 1e-3, rng);
  BOOST_CHECK_EQUAL(stats.epochsDone, 1);
  BOOST_CHECK_EQUAL(stats.minibatchSteps, 5);
}

BOOST_FIXTURE_TEST_CASE(target_kl_per_minibatch_stops_before_the_step_that_exceeds_it, Problem) {
  config.targetKl = 1e-9;
  config.klStop = KlStop::kMinibatch;
  GaussianPolicy<double> p = policy;
  ValueNetwork<double> v = value;
  Adam<double> adam = makeAdam();
  std::mt19937_64 rng(1);
  const PpoUpdateStats stats = runPpoUpdate(p, v, adam, data, config, 1e-3, rng);
  BOOST_CHECK_EQUAL(stats.minibatchSteps, 1);  // the second minibatch already sees KL > 1.5e-9
  BOOST_CHECK_EQUAL(adam.getStepCount(), 1);
  BOOST_CHECK_EQUAL(stats.epochsDone, 0);
  BOOST_CHECK_GT(stats.maxApproxKl, 1.5e-9);  // the KL that stopped it is reported
  // With a bound that one epoch of steps reaches but the first steps do not, it stops mid-update:
  // more than one step, fewer than all 20, and the steps taken each saw KL <= 1.5 target.
  config.targetKl = 1e-3;
  GaussianPolicy<double> q = policy;
  ValueNetwork<double> w = value;
  Adam<double> adam2 = makeAdam();
  std::mt19937_64 rng2(1);
  const PpoUpdateStats mid = runPpoUpdate(q, w, adam2, data, config, 1e-3, rng2);
  BOOST_TEST_MESSAGE("steps before the KL passed 1.5e-3: " << mid.minibatchSteps);
  BOOST_CHECK(mid.minibatchSteps > 1 && mid.minibatchSteps < 20);
  BOOST_CHECK_LE(mid.approxKl, 1.5 * config.targetKl);
  BOOST_CHECK_GT(mid.maxApproxKl, 1.5 * config.targetKl);
}

BOOST_FIXTURE_TEST_CASE(gradient_clipping_bounds_the_first_step, Problem) {
  // With ‖g‖ clipped to a tiny bound, Adam's first step is still ±α per coordinate (it
  // normalises), so check the clip through the reported pre-clip norm and a changed trajectory.
  config.maxGradNorm = 1e-6;
  config.epochs = 1;
  GaussianPolicy<double> p = policy, q = policy;
  ValueNetwork<double> v = value, w = value;
  Adam<double> a = makeAdam(), b = makeAdam();
  std::mt19937_64 r1(1), r2(1);
  const PpoUpdateStats clipped = runPpoUpdate(p, v, a, data, config, 1e-3, r1);
  config.maxGradNorm = 1e6;
  runPpoUpdate(q, w, b, data, config, 1e-3, r2);
  BOOST_CHECK_GT(clipped.gradNorm, 1e-6);
  BOOST_CHECK(p.getParameters() != q.getParameters());
  BOOST_CHECK_LT(a.getSecondMoment().maxCoeff(), 1e-12);  // v accumulates clipped gradients only
}

BOOST_FIXTURE_TEST_CASE(adaptive_kl_rate_falls_after_big_steps_and_rises_after_small_ones, Problem) {
  config.lrSchedule = LrSchedule::kAdaptiveKl;
  config.adaptiveLr = AdaptiveLrLimits{1e-3, 1e-6, 1e-1};
  // A large rate moves the policy far from the rollout policy: the KL passes 2e-3 and α falls.
  {
    GaussianPolicy<double> p = policy;
    ValueNetwork<double> v = value;
    Adam<double> adam = makeAdam();
    std::mt19937_64 rng(1);
    const PpoUpdateStats stats = runPpoUpdate(p, v, adam, data, config, 5e-2, rng);
    BOOST_TEST_MESSAGE("alpha 5e-2 -> " << stats.learningRate << ", mean KL " << stats.approxKl);
    BOOST_CHECK_LT(stats.learningRate, 5e-2 / 1.5);
  }
  // A tiny rate barely moves it: the KL stays under 5e-4 and α grows by 1.5 per step (19 steps
  // after the first), up to the bound.
  {
    GaussianPolicy<double> p = policy;
    ValueNetwork<double> v = value;
    Adam<double> adam = makeAdam();
    std::mt19937_64 rng(1);
    config.adaptiveLr.maxRate = 1e-5;
    const PpoUpdateStats stats = runPpoUpdate(p, v, adam, data, config, 1e-7, rng);
    BOOST_CHECK_EQUAL(stats.learningRate, 1e-5);
    config.adaptiveLr.maxRate = 1.0;
    config.adaptiveLr.minRate = 1e-12;  // else 1e-9 is first raised to the bound
    GaussianPolicy<double> q = policy;
    ValueNetwork<double> w = value;
    Adam<double> adam2 = makeAdam();
    std::mt19937_64 rng2(1);
    const PpoUpdateStats free = runPpoUpdate(q, w, adam2, data, config, 1e-9, rng2);
    BOOST_CHECK(isClose(free.learningRate, 1e-9 * std::pow(1.5, 19), 1e-12, 0));
  }
  // Other schedules leave α alone.
  config.lrSchedule = LrSchedule::kConstant;
  GaussianPolicy<double> p = policy;
  ValueNetwork<double> v = value;
  Adam<double> adam = makeAdam();
  std::mt19937_64 rng(1);
  BOOST_CHECK_EQUAL(runPpoUpdate(p, v, adam, data, config, 5e-2, rng).learningRate, 5e-2);
}

// The asymmetric critic's update: the value network is fitted on batch.criticObservations (here
// the observations plus the return itself, which they do not contain), the policy on the
// observations; the value loss is the plain loss evaluated on those inputs.
BOOST_FIXTURE_TEST_CASE(the_value_network_is_fitted_on_the_critic_observations, Problem) {
  const Eigen::Index N = data.observations.cols();
  std::mt19937_64 rng(8);
  std::normal_distribution<double> normal;
  for (Eigen::Index i = 0; i < N; ++i) data.returns(i) = 2.0 * normal(rng);  // unseen by o
  PpoMinibatch<double> privileged = data;
  privileged.criticObservations.resize(5, N);
  privileged.criticObservations << data.observations, data.returns.transpose();
  ValueNetwork<double> wide(5, {16});
  wide.initialize(rng);
  // calcValueLoss of the critic inputs is the loss of a batch whose observations they are.
  PpoMinibatch<double> asObservations = data;
  asObservations.observations = privileged.criticObservations;
  Eigen::VectorXd g1 = Eigen::VectorXd::Zero(wide.getParameterCount()), g2 = g1;
  BOOST_CHECK_EQUAL(calcValueLoss(wide, privileged, &g1), calcValueLoss(wide, asObservations, &g2));
  BOOST_CHECK(g1 == g2);
  // Fitted for 30 epochs: the critic that sees the return explains it; the plain one cannot.
  auto fittedValueLoss = [&](const PpoMinibatch<double>& batch, ValueNetwork<double> v) {
    GaussianPolicy<double> p = policy;
    Adam<double> adam(p.getParameterCount() + v.getParameterCount(), AdamSettings{});
    PpoConfig c = config;
    c.epochs = 30;
    std::mt19937_64 shuffle(1);
    runPpoUpdate(p, v, adam, batch, c, 3e-3, shuffle);
    return calcValueLoss(v, batch, nullptr);
  };
  const double plain = fittedValueLoss(data, value), asymmetric = fittedValueLoss(privileged, wide);
  BOOST_TEST_MESSAGE("value loss after fitting: plain " << plain << ", with the critic inputs " << asymmetric);
  BOOST_CHECK_GT(plain, 1.0);              // about half the returns' variance (4) is left
  BOOST_CHECK_LT(asymmetric, 0.1 * plain);
  // Critic inputs for another number of samples are an error.
  PpoMinibatch<double> bad = privileged;
  bad.criticObservations.conservativeResize(5, N - 1);
  GaussianPolicy<double> p = policy;
  ValueNetwork<double> v = wide;
  Adam<double> adam(p.getParameterCount() + v.getParameterCount(), AdamSettings{});
  std::mt19937_64 shuffle(1);
  BOOST_CHECK_THROW(runPpoUpdate(p, v, adam, bad, config, 1e-3, shuffle), std::invalid_argument);
}
