// Unit tests of rollout collection: episode ends are recorded as the env reports them, the open
// episode at the end of the buffer becomes a truncation, bootstrap values are V of the final
// observation, resets draw seeds from the RNG, the policy's log-probabilities are stored, and a
// worker continues its open episode into the next collection.
#define BOOST_TEST_MODULE learning_rollout
#include <boost/test/unit_test.hpp>

#include "learning/rollout.h"

#include <random>

using namespace exoguard::learning;

namespace {

/// Episodes of exactly `length` steps, ended by `end`. o = (steps so far, seed mod 1000), r = 1.
class FixedLengthEnv final : public Environment {
 public:
  FixedLengthEnv(int length, StepEnd end) : m_length(length), m_end(end) {}
  int getObservationSize() const override { return 2; }
  int getActionSize() const override { return 1; }
  Eigen::VectorXd reset(std::uint64_t seed) override {
    m_step = 0;
    m_seed = double(seed % 1000);
    seeds.push_back(seed);
    return observe();
  }
  StepResult step(const Eigen::VectorXd&) override {
    ++m_step;
    StepResult r;
    r.observation = observe();
    r.reward = 1.0;
    r.end = m_step == m_length ? m_end : StepEnd::kContinue;
    return r;
  }
  std::vector<std::uint64_t> seeds;

 private:
  Eigen::VectorXd observe() const { return Eigen::Vector2d(m_step, m_seed); }
  int m_length;
  StepEnd m_end;
  int m_step = 0;
  double m_seed = 0;
};

struct Nets {
  GaussianPolicy<double> policy{2, {4}, 1, -1.0};
  ValueNetwork<double> value{2, {4}};
  Nets() {
    std::mt19937_64 rng(1);
    policy.initialize(rng);
    value.initialize(rng);
  }
};

}  // namespace

BOOST_FIXTURE_TEST_CASE(time_limits_and_buffer_end_are_truncations_with_bootstrap, Nets) {
  FixedLengthEnv env(3, StepEnd::kTruncated);
  std::mt19937_64 rng(5);
  const RolloutBuffer<double> b = collectRollout(env, policy, value, nullptr, 8, rng);
  const std::vector<StepEnd> expected{StepEnd::kContinue, StepEnd::kContinue, StepEnd::kTruncated,
                                      StepEnd::kContinue, StepEnd::kContinue, StepEnd::kTruncated,
                                      StepEnd::kContinue, StepEnd::kTruncated};
  BOOST_CHECK(b.ends == expected);
  // The two episodes the env ended count; the one cut by the buffer does not.
  BOOST_CHECK((b.episodeReturns == std::vector<double>{3, 3}));
  BOOST_CHECK((b.episodeLengths == std::vector<double>{3, 3}));
  // Bootstrap V(final observation): (3, seed) after a time limit, (2, seed) at the buffer end.
  const double seed0 = double(env.seeds[0] % 1000), seed2 = double(env.seeds[2] % 1000);
  BOOST_CHECK_EQUAL(b.bootstrapValues[2], value.calcValue(Eigen::Vector2d(3, seed0)));
  BOOST_CHECK_EQUAL(b.bootstrapValues[7], value.calcValue(Eigen::Vector2d(2, seed2)));
  BOOST_CHECK_EQUAL(b.bootstrapValues[0], 0.0);
  // Three resets, seeds from the RNG (distinct), observations restart at 0.
  BOOST_REQUIRE_EQUAL(env.seeds.size(), 3u);
  BOOST_CHECK(env.seeds[0] != env.seeds[1]);
  BOOST_CHECK_EQUAL(b.rawObservations(0, 3), 0.0);
  BOOST_CHECK_EQUAL(b.rawObservations(1, 3), double(env.seeds[1] % 1000));
  // Stored log π and V match the networks at the stored observation and action.
  const Eigen::VectorXd o4 = b.observations.col(4), a4 = b.actions.col(4);
  BOOST_CHECK_EQUAL(b.logProbs[4], policy.calcLogProb(policy.calcMean(o4), a4));
  BOOST_CHECK_EQUAL(b.values[4], value.calcValue(o4));
}

BOOST_FIXTURE_TEST_CASE(terminations_are_not_bootstrapped_and_normaliser_is_applied, Nets) {
  FixedLengthEnv env(2, StepEnd::kTerminated);
  std::mt19937_64 rng(6);
  RunningNormalizer normalizer(2, 10.0);
  Eigen::MatrixXd data(2, 3);
  data << 0, 1, 2, 100, 300, 500;
  normalizer.update(data);
  const RolloutBuffer<double> b = collectRollout(env, policy, value, &normalizer, 4, rng);
  BOOST_CHECK(b.ends[1] == StepEnd::kTerminated && b.ends[3] == StepEnd::kTerminated);
  BOOST_CHECK_EQUAL(b.bootstrapValues[1], 0.0);
  BOOST_CHECK((b.observations.col(2) - normalizer.normalize(b.rawObservations.col(2))).norm() == 0);
  // Same RNG seed, same buffer, bit for bit.
  FixedLengthEnv env2(2, StepEnd::kTerminated);
  std::mt19937_64 rng2(6);
  const RolloutBuffer<double> c = collectRollout(env2, policy, value, &normalizer, 4, rng2);
  BOOST_CHECK(b.actions == c.actions);
}

BOOST_FIXTURE_TEST_CASE(wrong_sized_environments_are_rejected, Nets) {
  FixedLengthEnv env(2, StepEnd::kTerminated);
  GaussianPolicy<double> wide(3, {4}, 1, -1.0);
  ValueNetwork<double> wideValue(3, {4});
  std::mt19937_64 rng(7);
  BOOST_CHECK_EXCEPTION(collectRollout(env, wide, wideValue, nullptr, 4, rng), std::runtime_error,
                        [](const std::exception& e) {
                          return std::string(e.what()).find("differ from the policy") != std::string::npos;
                        });
}

BOOST_FIXTURE_TEST_CASE(a_worker_continues_the_open_episode_into_the_next_buffer, Nets) {
  FixedLengthEnv env(3, StepEnd::kTruncated);
  RolloutWorker<double> worker(env);
  std::mt19937_64 rng(8);
  const RolloutBuffer<double> first = worker.collect(policy, value, nullptr, 2, rng, EpisodeStart::kReset);
  BOOST_CHECK(first.ends.back() == StepEnd::kTruncated);  // bootstrapped in GAE…
  BOOST_CHECK(worker.hasOpenEpisode());                   // …but not over
  BOOST_CHECK(first.episodeReturns.empty());
  const RolloutBuffer<double> second = worker.collect(policy, value, nullptr, 2, rng, EpisodeStart::kContinue);
  BOOST_CHECK_EQUAL(second.rawObservations(0, 0), 2.0);  // step 2 of the same episode
  BOOST_CHECK_EQUAL(env.seeds.size(), 2u);               // one reset after the episode ended
  BOOST_CHECK((second.episodeReturns == std::vector<double>{3}));  // counts the earlier steps
  BOOST_CHECK(second.ends[0] == StepEnd::kTruncated && second.ends[1] == StepEnd::kTruncated);
  // kReset starts over even with an open episode.
  const RolloutBuffer<double> third = worker.collect(policy, value, nullptr, 2, rng, EpisodeStart::kReset);
  BOOST_CHECK_EQUAL(third.rawObservations(0, 0), 0.0);
  BOOST_CHECK_EQUAL(env.seeds.size(), 3u);
}

namespace {
/// z_t = (a_t − μ(õ_t)) / σ of a one-action buffer: the exploration noise the worker drew.
std::vector<double> noiseOf(const RolloutBuffer<double>& b, const GaussianPolicy<double>& policy) {
  std::vector<double> z;
  const double sigma = std::exp(policy.getLogStd()(0));
  for (Eigen::Index t = 0; t < b.actions.cols(); ++t) {
    const Eigen::VectorXd o = b.observations.col(t);
    z.push_back((b.actions(0, t) - policy.calcMean(o)(0)) / sigma);
  }
  return z;
}
/// Pearson correlation of the pairs (x[i], y[i]).
double correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxy / std::sqrt(sxx * syy);
}
}  // namespace

BOOST_FIXTURE_TEST_CASE(correlated_noise_is_ar1_with_a_unit_marginal_and_restarts_each_episode, Nets) {
  constexpr int kLength = 50, kEpisodes = 400;
  FixedLengthEnv env(kLength, StepEnd::kTerminated);
  RolloutWorker<double> worker(env, 0.9);
  std::mt19937_64 rng(11);
  const RolloutBuffer<double> b = worker.collect(policy, value, nullptr, kLength * kEpisodes, rng, EpisodeStart::kReset);
  const std::vector<double> z = noiseOf(b, policy);
  // The stored log π is the policy's Gaussian at the stored action (the marginal of ε is N(0, 1)).
  const Eigen::VectorXd o7 = b.observations.col(7), a7 = b.actions.col(7);
  BOOST_CHECK_EQUAL(b.logProbs[7], policy.calcLogProb(policy.calcMean(o7), a7));
  double mean = 0, var = 0;
  for (double v : z) mean += v / double(z.size());
  for (double v : z) var += (v - mean) * (v - mean) / double(z.size());
  // 20 000 draws of an AR(1) at 0.9 are worth ~1 000 independent ones: mean ±0.03, variance ±0.05 (1 σ).
  BOOST_TEST(std::abs(mean) < 0.15);
  BOOST_TEST(std::abs(var - 1.0) < 0.2);  // without the √(1 − ρ²) it would be 1 / (1 − ρ²) = 5.3
  std::vector<double> x, y, last, first;
  for (int e = 0; e < kEpisodes; ++e)
    for (int t = 0; t + 1 < kLength; ++t) {
      x.push_back(z[e * kLength + t]);
      y.push_back(z[e * kLength + t + 1]);
    }
  BOOST_TEST(std::abs(correlation(x, y) - 0.9) < 0.03);
  // Across an episode boundary the noise is fresh: 399 pairs, 1 σ = 0.05.
  for (int e = 0; e + 1 < kEpisodes; ++e) {
    last.push_back(z[e * kLength + kLength - 1]);
    first.push_back(z[(e + 1) * kLength]);
  }
  BOOST_TEST(std::abs(correlation(last, first)) < 0.2);
}

BOOST_FIXTURE_TEST_CASE(uncorrelated_noise_is_independent_and_the_same_as_before, Nets) {
  FixedLengthEnv env(50, StepEnd::kTerminated), env2(50, StepEnd::kTerminated);
  RolloutWorker<double> worker(env, 0.0);
  std::mt19937_64 rng(12), rng2(12);
  const RolloutBuffer<double> b = worker.collect(policy, value, nullptr, 5000, rng, EpisodeStart::kReset);
  const RolloutBuffer<double> c = collectRollout(env2, policy, value, nullptr, 5000, rng2);
  BOOST_CHECK(b.actions == c.actions);  // the default worker's draws, bit for bit
  const std::vector<double> z = noiseOf(b, policy);
  std::vector<double> x(z.begin(), z.end() - 1), y(z.begin() + 1, z.end());
  BOOST_TEST(std::abs(correlation(x, y)) < 0.06);  // 1 σ = 0.014
}

BOOST_AUTO_TEST_CASE(a_noise_correlation_outside_0_to_1_is_rejected) {
  FixedLengthEnv env(3, StepEnd::kTerminated);
  BOOST_CHECK_THROW(RolloutWorker<double>(env, 1.0), std::invalid_argument);
  BOOST_CHECK_THROW(RolloutWorker<double>(env, -0.1), std::invalid_argument);
  BOOST_CHECK_NO_THROW(RolloutWorker<double>(env, 0.999));
}
