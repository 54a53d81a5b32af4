#include "rl/bench.h"

#include "rl/exported_policy.h"
#include "rl/gaussian_policy.h"
#include "rl/policy_export.h"
#include "rl/ppo_update.h"
#include "rl/running_normalizer.h"
#include "rl/value_network.h"

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

namespace exoguard::learning {
namespace {
constexpr int kObs = 53, kAct = 23;
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

BenchResult benchMlpInference(int repeats, int callsPerRepeat) {
  std::mt19937_64 rng(20200601);
  GaussianPolicy<float> policy(kObs, {128, 128}, kAct, -0.5f);
  policy.initialize(rng);
  RunningNormalizer normalizer(kObs);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd samples(kObs, 64);
  for (Eigen::Index i = 0; i < samples.size(); ++i) samples.data()[i] = normal(rng);
  normalizer.update(samples);
  const ExportedPolicy exported =
      ExportedPolicy::parse(encodeExportedPolicy(policy, &normalizer), "benchmark");
  Eigen::VectorXf obs = samples.col(0).cast<float>(), act(kAct);
  std::vector<double> times;
  float sink = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int c = 0; c < callsPerRepeat; ++c) {
      obs(c % kObs) += 1e-3f;  // keep the compiler from hoisting the call
      exported.calcAction(obs.data(), act.data());
      sink += act(0);
    }
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                        .count() / callsPerRepeat);
  }
  volatile float keep = sink;
  (void)keep;
  return {"mlp_inference_us", median(times), "us",
          "deployed policy 53-128-128-23 tanh, float32, one call"};
}

namespace {
template <class Scalar>
double timePpoUpdate(int repeats) {
  constexpr int N = 4096;
  std::mt19937_64 rng(20200602);
  std::normal_distribution<double> normal;
  GaussianPolicy<Scalar> policy(kObs, {128, 128}, kAct, Scalar(-0.5));
  ValueNetwork<Scalar> value(kObs, {128, 128});
  policy.initialize(rng);
  value.initialize(rng);
  PpoMinibatch<Scalar> data;
  data.observations.resize(kObs, N);
  data.actions.resize(kAct, N);
  for (Eigen::Index i = 0; i < data.observations.size(); ++i)
    data.observations.data()[i] = Scalar(normal(rng));
  data.logProbOld.resize(N);
  data.advantages.resize(N);
  data.returns.resize(N);
  for (int i = 0; i < N; ++i) {
    const typename Mlp<Scalar>::Vector mean = policy.calcMean(
        typename Mlp<Scalar>::Vector(data.observations.col(i)));
    data.actions.col(i) = policy.sampleAction(mean, rng);
    data.logProbOld(i) = policy.calcLogProb(mean, data.actions.col(i));
    data.advantages(i) = Scalar(normal(rng));
    data.returns(i) = Scalar(normal(rng));
  }
  PpoConfig config;
  config.samplesPerIteration = N;
  config.epochs = 10;
  config.minibatchSize = 256;
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    GaussianPolicy<Scalar> p = policy;
    ValueNetwork<Scalar> v = value;
    Adam<Scalar> adam(p.getParameterCount() + v.getParameterCount(), AdamSettings{});
    std::mt19937_64 shuffle(7);
    const auto t0 = std::chrono::steady_clock::now();
    runPpoUpdate(p, v, adam, data, config, 3e-4, shuffle);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return median(times);
}
}  // namespace

BenchResult benchPpoUpdate(Precision precision, int repeats) {
  const bool isFloat = precision == Precision::kFloat;
  return {"ppo_update_s_per_4096_samples",
          isFloat ? timePpoUpdate<float>(repeats) : timePpoUpdate<double>(repeats), "s",
          std::string("PPO update of 4096 samples: 10 epochs x 16 minibatches of 256, 2x128 "
                      "policy and value, ") + (isFloat ? "float" : "double")};
}

}  // namespace exoguard::learning
