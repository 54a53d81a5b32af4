#include "rl/ppo_update.h"

#include "rl/gradient_clipping.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace exoguard::learning {

template <class Scalar>
PpoUpdateStats runPpoUpdate(GaussianPolicy<Scalar>& policy, ValueNetwork<Scalar>& value,
                            Adam<Scalar>& adam, const PpoMinibatch<Scalar>& data,
                            const PpoConfig& config, double learningRate, std::mt19937_64& rng) {
  using Vector = typename Mlp<Scalar>::Vector;
  const Eigen::Index N = data.observations.cols();
  const Eigen::Index nPolicy = policy.getParameterCount(), nValue = value.getParameterCount();
  if (adam.getParameterCount() != nPolicy + nValue)
    throw std::invalid_argument("runPpoUpdate: Adam has " +
                                std::to_string(adam.getParameterCount()) +
                                " parameters, expected policy + value = " +
                                std::to_string(nPolicy + nValue));
  if (N == 0) throw std::invalid_argument("runPpoUpdate: no samples");
  const PpoLossWeights weights{config.clipRatio, config.valueLossCoef, config.entropyCoef, config.mirrorLossWeight};
  const bool withMirrorLoss = config.mirrorLossWeight > 0;
  if (withMirrorLoss && data.mirroredObservations.cols() != N)
    throw std::invalid_argument("runPpoUpdate: [ppo] mirror_loss_weight > 0 needs the mirrored observation of every sample");
  const bool privileged = data.criticObservations.size() > 0;
  if (privileged && data.criticObservations.cols() != N)
    throw std::invalid_argument("runPpoUpdate: critic observations for " +
                                std::to_string(data.criticObservations.cols()) + " of " +
                                std::to_string(N) + " samples");
  const Eigen::Index M = std::min<Eigen::Index>(config.minibatchSize, N);

  std::vector<Eigen::Index> order(N);
  PpoMinibatch<Scalar> mb;
  Vector params(nPolicy + nValue), grad(nPolicy + nValue);
  Vector gradPolicy(nPolicy), gradValue(nValue);
  PpoUpdateStats stats;
  const bool adaptive = config.lrSchedule == LrSchedule::kAdaptiveKl && config.lrAdapt == LrAdapt::kMinibatch;
  double rate = learningRate;
  const bool stopPerMinibatch = config.targetKl > 0 && config.klStop == KlStop::kMinibatch;
  bool stopped = false;
  for (int epoch = 0; epoch < config.epochs && !stopped; ++epoch) {
    std::iota(order.begin(), order.end(), Eigen::Index(0));
    std::shuffle(order.begin(), order.end(), rng);
    double epochKl = 0;
    int epochSteps = 0;
    for (Eigen::Index start = 0; start < N; start += M) {
      const Eigen::Index B = std::min(M, N - start);
      mb.observations.resize(data.observations.rows(), B);
      mb.actions.resize(data.actions.rows(), B);
      mb.logProbOld.resize(B);
      mb.advantages.resize(B);
      mb.returns.resize(B);
      if (privileged) mb.criticObservations.resize(data.criticObservations.rows(), B);
      if (withMirrorLoss) {
        mb.mirroredObservations.resize(data.mirroredObservations.rows(), B);
        mb.actionMirror = data.actionMirror;
      }
      for (Eigen::Index i = 0; i < B; ++i) {
        const Eigen::Index j = order[start + i];
        mb.observations.col(i) = data.observations.col(j);
        if (privileged) mb.criticObservations.col(i) = data.criticObservations.col(j);
        mb.actions.col(i) = data.actions.col(j);
        mb.logProbOld(i) = data.logProbOld(j);
        mb.advantages(i) = data.advantages(j);
        mb.returns(i) = data.returns(j);
        if (withMirrorLoss) mb.mirroredObservations.col(i) = data.mirroredObservations.col(j);
      }
      if (config.normalizeAdvantages) {
        const Scalar mean = mb.advantages.mean();
        const Scalar var = (mb.advantages.array() - mean).square().mean();
        mb.advantages = ((mb.advantages.array() - mean) / (std::sqrt(var) + Scalar(1e-8))).matrix();
      }
      gradPolicy.setZero();
      gradValue.setZero();
      const PpoLossValue loss = calcPpoLoss(policy, value, mb, weights, &gradPolicy, &gradValue);
      stats.maxApproxKl = std::max(stats.maxApproxKl, loss.diagnostics.approxKl);
      if (stopPerMinibatch && stats.minibatchSteps > 0 && loss.diagnostics.approxKl > 1.5 * config.targetKl) {
        stopped = true;  // this minibatch already sees a policy too far from the rollout's
        break;
      }
      grad << gradPolicy, gradValue;
      const Scalar norm = clipGradientNorm<Scalar>(grad, Scalar(config.maxGradNorm));
      // The first step of an update sees the rollout policy itself (KL 0): nothing to adapt to.
      if (adaptive && stats.minibatchSteps > 0)
        rate = adaptLearningRate(rate, loss.diagnostics.approxKl, config.adaptiveLr);
      params << policy.getParameters(), value.getParameters();
      adam.step(params, grad, rate);
      policy.setParameters(params.head(nPolicy));
      value.setParameters(params.tail(nValue));

      stats.policyLoss += loss.policy;
      stats.valueLoss += loss.value;
      stats.entropy += loss.entropy;
      stats.approxKl += loss.diagnostics.approxKl;
      stats.clipFraction += loss.diagnostics.clipFraction;
      stats.gradNorm += double(norm);
      ++stats.minibatchSteps;
      epochKl += loss.diagnostics.approxKl;
      ++epochSteps;
    }
    if (stopped) break;
    ++stats.epochsDone;
    if (config.targetKl > 0 && config.klStop == KlStop::kEpoch && epochKl / epochSteps > 1.5 * config.targetKl) break;
  }
  // lr_adapt = "update": one adaptation, on the largest KL this update measured.
  if (config.lrSchedule == LrSchedule::kAdaptiveKl && config.lrAdapt == LrAdapt::kUpdate)
    rate = adaptLearningRate(rate, stats.maxApproxKl, config.adaptiveLr);
  stats.learningRate = rate;
  const double s = 1.0 / stats.minibatchSteps;
  stats.policyLoss *= s;
  stats.valueLoss *= s;
  stats.entropy *= s;
  stats.approxKl *= s;
  stats.clipFraction *= s;
  stats.gradNorm *= s;
  return stats;
}

template PpoUpdateStats runPpoUpdate<float>(GaussianPolicy<float>&, ValueNetwork<float>&,
                                            Adam<float>&, const PpoMinibatch<float>&,
                                            const PpoConfig&, double, std::mt19937_64&);
template PpoUpdateStats runPpoUpdate<double>(GaussianPolicy<double>&, ValueNetwork<double>&,
                                             Adam<double>&, const PpoMinibatch<double>&,
                                             const PpoConfig&, double, std::mt19937_64&);

}  // namespace exoguard::learning
