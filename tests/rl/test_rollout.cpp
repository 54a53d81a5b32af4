// Unit tests of rollout collection: episode ends are recorded as the env reports them, the open
// episode at the end of the buffer becomes a truncation, bootstrap values are V of the final
// observation, resets draw seeds from the RNG, the policy's log-probabilities are stored, and a
// worker continues its open episode into the next collection.
#define BOOST_TEST_MODULE rl_rollout
#include <boost/test/unit_test.hpp>

#include "rl/rollout.h"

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

namespace {

/// FixedLengthEnv with privileged critic inputs c = (10·steps + 1, seed mod 7, −steps): known to the
/// test, invisible in o. `badCritic` makes it return a wrong-sized (1) or non-finite (2) c.
class PrivilegedEnv final : public Environment {
 public:
  explicit PrivilegedEnv(int length, int badCritic = 0) : m_inner(length, StepEnd::kTerminated), m_bad(badCritic) {}
  int getObservationSize() const override { return m_inner.getObservationSize(); }
  int getActionSize() const override { return m_inner.getActionSize(); }
  int getCriticObservationSize() const override { return 3; }
  Eigen::VectorXd reset(std::uint64_t seed) override {
    m_step = 0;
    m_seed = double(seed % 7);
    ++criticCallsExpected;
    return m_inner.reset(seed);
  }
  StepResult step(const Eigen::VectorXd& a) override {
    ++m_step;
    ++criticCallsExpected;
    return m_inner.step(a);
  }
  Eigen::VectorXd getCriticObservation() const override {
    ++criticCalls;
    if (m_bad == 1) return Eigen::VectorXd::Zero(2);
    if (m_bad == 2) return Eigen::Vector3d(0, std::nan(""), 0);
    return Eigen::Vector3d(10.0 * m_step + 1, m_seed, -m_step);
  }
  mutable int criticCalls = 0;
  int criticCallsExpected = 0;

 private:
  FixedLengthEnv m_inner;
  int m_bad;
  int m_step = 0;
  double m_seed = 0;
};

/// A normaliser of `n` components with made-up statistics, and its extension by `m` more.
RunningNormalizer statsNormalizer(int n, int m) {
  RunningNormalizer r(n + m, 5.0);
  Eigen::VectorXd mean(n + m), m2(n + m);
  for (int i = 0; i < n + m; ++i) {
    mean(i) = 0.5 * i - 1.0;
    m2(i) = 40.0 * (i + 1);
  }
  r.setState(20, mean, m2);
  return r;
}

}  // namespace

// The asymmetric critic: the value network sees [õ; c̃], the policy õ alone, and the policy's side
// of the collection (observations, actions, log π) is bit for bit that of a plain critic.
BOOST_FIXTURE_TEST_CASE(a_privileged_critic_leaves_what_the_policy_sees_and_does_unchanged, Nets) {
  ValueNetwork<double> wide(2 + 3, {4});
  std::mt19937_64 init(2);
  wide.initialize(init);
  const RunningNormalizer both = statsNormalizer(2, 3), own = both.head(2);
  PrivilegedEnv envA(4), envB(4);
  std::mt19937_64 rngA(9), rngB(9);
  const RolloutBuffer<double> a = collectRollout(envA, policy, wide, &both, 10, rngA);
  const RolloutBuffer<double> b = collectRollout(envB, policy, value, &own, 10, rngB);
  BOOST_CHECK(a.observations == b.observations);
  BOOST_CHECK(a.actions == b.actions);
  BOOST_CHECK(a.logProbs == b.logProbs);
  BOOST_CHECK(a.ends == b.ends);
  BOOST_CHECK(a.rewards == b.rewards);
  BOOST_CHECK(b.criticObservations.size() == 0);  // a plain critic stores none
  BOOST_CHECK(envB.criticCalls == 0);              // and asks for none
  BOOST_CHECK_EQUAL(envA.criticCalls, envA.criticCallsExpected);  // one per reset and step
  // The critic's inputs: [õ; c̃] of the raw [o; c], through the one normaliser.
  BOOST_REQUIRE_EQUAL(a.criticObservations.rows(), 5);
  BOOST_REQUIRE_EQUAL(a.rawObservations.rows(), 5);
  for (int t = 0; t < 10; ++t) {
    const Eigen::VectorXd raw = a.rawObservations.col(t);
    const double step = raw(0);
    BOOST_CHECK_EQUAL(raw(2), 10.0 * step + 1);  // c of the same state as o
    BOOST_CHECK_EQUAL(raw(4), -step);
    BOOST_CHECK(Eigen::VectorXd(a.criticObservations.col(t)) == both.normalize(raw));
    BOOST_CHECK(Eigen::VectorXd(a.criticObservations.col(t).head(2)) == Eigen::VectorXd(a.observations.col(t)));
    BOOST_CHECK_EQUAL(a.values[t], wide.calcValue(both.normalize(raw)));
  }
  // The buffer's last step is cut: bootstrapped with V of [õ_T; c̃_T] (step 2 of the third episode).
  BOOST_CHECK(a.ends[9] == StepEnd::kTruncated);
  const Eigen::VectorXd last = a.rawObservations.col(9);
  Eigen::VectorXd next(5);
  next << last(0) + 1, last(1), 10.0 * (last(0) + 1) + 1, last(3), -(last(0) + 1);
  BOOST_CHECK_EQUAL(a.bootstrapValues[9], wide.calcValue(both.normalize(next)));
}

BOOST_FIXTURE_TEST_CASE(wrong_critic_sizes_and_bad_critic_inputs_are_errors, Nets) {
  auto errorOf = [&](Environment& env, const ValueNetwork<double>& v, const RunningNormalizer* nz) {
    std::mt19937_64 rng(1);
    try {
      collectRollout(env, policy, v, nz, 6, rng);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  ValueNetwork<double> wide(5, {4}), tooWide(6, {4});
  std::mt19937_64 init(2);
  wide.initialize(init);
  tooWide.initialize(init);
  PrivilegedEnv env(4), shortCritic(4, 1), nanCritic(4, 2);
  FixedLengthEnv plain(4, StepEnd::kTerminated);
  const RunningNormalizer both = statsNormalizer(2, 3), own = both.head(2);
  auto has = [](const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; };
  BOOST_CHECK(has(errorOf(env, tooWide, nullptr), "value network takes 6 inputs"));
  BOOST_CHECK(has(errorOf(plain, wide, nullptr), "the environment's 0 critic inputs"));
  BOOST_CHECK(has(errorOf(env, wide, &own), "normaliser has 2 components, expected 5"));
  BOOST_CHECK(has(errorOf(shortCritic, wide, &both), "critic observation of size 2, expected 3"));
  BOOST_CHECK(has(errorOf(nanCritic, wide, &both), "non-finite critic observation"));
  BOOST_CHECK_EQUAL(errorOf(env, wide, &both), "(no error)");
}
