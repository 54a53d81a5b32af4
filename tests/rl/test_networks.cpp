// Unit tests: analytic gradients of the MLP, the Gaussian policy and every PPO loss term equal
// central differences in double precision; float and double networks agree.
#define BOOST_TEST_MODULE rl_networks
#include <boost/test/unit_test.hpp>

#include "rl/gaussian_policy.h"
#include "rl/mlp.h"
#include "rl/ppo_loss.h"
#include "rl/value_network.h"
#include "tests/rl/tolerance.h"

#include <cmath>
#include <functional>
#include <random>

using namespace exoguard::learning;
using exoguard::learning::test::isClose;
using exoguard::learning::test::kFdAbs;
using exoguard::learning::test::kFdRel;
using exoguard::learning::test::kFdStep;

namespace {

Eigen::MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng,
                             double scale = 1.0) {
  std::normal_distribution<double> normal(0.0, scale);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

/// Checks ∂f/∂x (analytic) against central differences for every entry of x; returns the count
/// of entries out of tolerance.
int countGradientMismatches(const std::function<double(const Eigen::VectorXd&)>& f,
                            const Eigen::VectorXd& x, const Eigen::VectorXd& analytic,
                            const std::string& what) {
  int bad = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd xp = x, xm = x;
    xp(i) += kFdStep;
    xm(i) -= kFdStep;
    const double fd = (f(xp) - f(xm)) / (2 * kFdStep);
    if (!isClose(analytic(i), fd, kFdRel, kFdAbs, what + "[" + std::to_string(i) + "]")) ++bad;
  }
  return bad;
}

struct Fixture {
  std::mt19937_64 rng{42};
  static constexpr int n = 5, k = 3, B = 40;
  GaussianPolicy<double> policy{n, {8, 7}, k, -0.3};
  ValueNetwork<double> value{n, {6, 6}};
  PpoMinibatch<double> batch;
  Fixture() {
    policy.initialize(rng);
    // Larger output weights than the 0.01 default, so the mean depends visibly on θ.
    Eigen::VectorXd phi = policy.getParameters() + 0.3 * randomMatrix(policy.getParameterCount(), 1, rng);
    policy.setParameters(phi);
    value.initialize(rng);
    batch.observations = randomMatrix(n, B, rng);
    const Eigen::MatrixXd means = policy.calcMean(batch.observations, nullptr);
    batch.actions = means + randomMatrix(k, B, rng, 0.7);
    // log π_old = log π + noise: ratios spread around 1, some beyond 1 ± ε.
    batch.logProbOld = policy.calcLogProbs(means, batch.actions) + randomMatrix(B, 1, rng, 0.3);
    batch.advantages = randomMatrix(B, 1, rng);
    batch.returns = randomMatrix(B, 1, rng, 2.0);
  }
};

}  // namespace

BOOST_AUTO_TEST_CASE(mlp_parameter_and_input_gradients_equal_central_differences) {
  std::mt19937_64 rng(1);
  Mlp<double> mlp({4, 9, 7, 3});
  mlp.initialize(rng, 1.0);
  const Eigen::MatrixXd X = randomMatrix(4, 6, rng);
  const Eigen::MatrixXd G = randomMatrix(3, 6, rng);  // L = Σ G ⊙ Y
  Mlp<double>::Cache cache;
  mlp.calcForward(X, &cache);
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(mlp.getParameterCount());
  Eigen::MatrixXd dX;
  mlp.calcBackward(cache, G, grad, &dX);
  auto lossOfTheta = [&](const Eigen::VectorXd& theta) {
    Mlp<double> m = mlp;
    m.setParameters(theta);
    return (G.array() * m.calcForward(X).array()).sum();
  };
  BOOST_CHECK_EQUAL(countGradientMismatches(lossOfTheta, mlp.getParameters(), grad, "dL/dθ"), 0);
  auto lossOfX = [&](const Eigen::VectorXd& x) {
    const Eigen::MatrixXd Xm = Eigen::Map<const Eigen::MatrixXd>(x.data(), 4, 6);
    return (G.array() * mlp.calcForward(Xm).array()).sum();
  };
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(X.data(), X.size());
  const Eigen::VectorXd dx = Eigen::Map<const Eigen::VectorXd>(dX.data(), dX.size());
  BOOST_CHECK_EQUAL(countGradientMismatches(lossOfX, x, dx, "dL/dX"), 0);
  // The batch and single-sample paths agree.
  BOOST_CHECK((mlp.calcForward(Eigen::VectorXd(X.col(2))) - mlp.calcForward(X).col(2)).norm() < 1e-14);
}

BOOST_AUTO_TEST_CASE(gaussian_log_prob_and_entropy_match_closed_form) {
  std::mt19937_64 rng(2);
  GaussianPolicy<double> policy(2, {4}, 2, -0.7);
  policy.initialize(rng);
  const Eigen::Vector2d mean(0.3, -1.1), action(0.9, -0.2);
  const double s = -0.7, sigma = std::exp(s);
  const double expected = -0.5 * (std::pow((0.9 - 0.3) / sigma, 2) + std::pow((-0.2 + 1.1) / sigma, 2)) -
                          2 * s - std::log(2 * M_PI);
  BOOST_CHECK(isClose(policy.calcLogProb(mean, action), expected, 1e-14, 1e-14, "log pi"));
  BOOST_CHECK(isClose(policy.calcEntropy(), 2 * (s + 0.5 * std::log(2 * M_PI * M_E)), 1e-14, 1e-14, "H"));
  // Sample mean and spread follow μ and σ (a property, with 4σ bounds for 20000 draws).
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(2), sumSq = Eigen::VectorXd::Zero(2);
  const int N = 20000;
  for (int i = 0; i < N; ++i) {
    const Eigen::VectorXd a = policy.sampleAction(mean, rng) - mean;
    sum += a;
    sumSq += a.cwiseAbs2();
  }
  BOOST_CHECK(std::abs(sum(0) / N) < 4 * sigma / std::sqrt(N));
  BOOST_CHECK(std::abs(std::sqrt(sumSq(1) / N) - sigma) < 4 * sigma / std::sqrt(2.0 * N));
}

BOOST_FIXTURE_TEST_CASE(clipped_surrogate_gradient_equals_central_differences, Fixture) {
  const double eps = 0.2;
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(policy.getParameterCount());
  SurrogateDiagnostics diag;
  calcClippedSurrogateLoss(policy, batch, eps, &grad, &diag);
  // Both branches of the min are exercised.
  BOOST_TEST_MESSAGE("clip fraction " << diag.clipFraction);
  BOOST_CHECK(diag.clipFraction > 0.1 && diag.clipFraction < 0.9);
  BOOST_CHECK(grad.norm() > 1e-3);
  auto loss = [&](const Eigen::VectorXd& phi) {
    GaussianPolicy<double> p = policy;
    p.setParameters(phi);
    return calcClippedSurrogateLoss(p, batch, eps, nullptr);
  };
  BOOST_CHECK_EQUAL(countGradientMismatches(loss, policy.getParameters(), grad, "dLclip/dφ"), 0);
}

BOOST_FIXTURE_TEST_CASE(value_loss_gradient_equals_central_differences, Fixture) {
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(value.getParameterCount());
  calcValueLoss(value, batch, &grad);
  auto loss = [&](const Eigen::VectorXd& psi) {
    ValueNetwork<double> v = value;
    v.setParameters(psi);
    return calcValueLoss(v, batch, nullptr);
  };
  BOOST_CHECK(grad.norm() > 1e-3);
  BOOST_CHECK_EQUAL(countGradientMismatches(loss, value.getParameters(), grad, "dLV/dψ"), 0);
}

BOOST_FIXTURE_TEST_CASE(entropy_gradient_equals_central_differences, Fixture) {
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(policy.getParameterCount());
  calcEntropy(policy, &grad);
  auto entropy = [&](const Eigen::VectorXd& phi) {
    GaussianPolicy<double> p = policy;
    p.setParameters(phi);
    return calcEntropy(p, nullptr);
  };
  BOOST_CHECK_EQUAL(countGradientMismatches(entropy, policy.getParameters(), grad, "dH/dφ"), 0);
}

BOOST_FIXTURE_TEST_CASE(total_ppo_loss_gradient_equals_central_differences, Fixture) {
  const PpoLossWeights w{0.2, 0.7, 0.05};
  Eigen::VectorXd gp = Eigen::VectorXd::Zero(policy.getParameterCount());
  Eigen::VectorXd gv = Eigen::VectorXd::Zero(value.getParameterCount());
  const PpoLossValue total = calcPpoLoss(policy, value, batch, w, &gp, &gv);
  BOOST_CHECK(isClose(total.total, total.policy + 0.7 * total.value - 0.05 * total.entropy, 1e-14,
                      1e-14, "L"));
  auto lossPolicy = [&](const Eigen::VectorXd& phi) {
    GaussianPolicy<double> p = policy;
    p.setParameters(phi);
    return calcPpoLoss(p, value, batch, w, nullptr, nullptr).total;
  };
  auto lossValue = [&](const Eigen::VectorXd& psi) {
    ValueNetwork<double> v = value;
    v.setParameters(psi);
    return calcPpoLoss(policy, v, batch, w, nullptr, nullptr).total;
  };
  BOOST_CHECK_EQUAL(countGradientMismatches(lossPolicy, policy.getParameters(), gp, "dL/dφ"), 0);
  BOOST_CHECK_EQUAL(countGradientMismatches(lossValue, value.getParameters(), gv, "dL/dψ"), 0);
}

namespace {
// A permutation with signs, its own inverse, as the walking task's action mirror is: swaps
// actions 0 and 1 and flips the sign of action 2.
Eigen::MatrixXd swapAndFlip() {
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(3, 3);
  P(0, 1) = P(1, 0) = 1;
  P(2, 2) = -1;
  return P;
}
}  // namespace

BOOST_FIXTURE_TEST_CASE(mirror_loss_gradient_equals_central_differences, Fixture) {
  batch.mirroredObservations = randomMatrix(n, B, rng);
  batch.actionMirror = swapAndFlip();
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(policy.getParameterCount());
  const double l = calcMirrorLoss(policy, batch, &grad);
  BOOST_CHECK(l > 1e-3);
  BOOST_CHECK(grad.norm() > 1e-3);
  // σ does not enter the loss: its gradient entries stay exactly zero.
  BOOST_CHECK_EQUAL(grad.tail(k).cwiseAbs().maxCoeff(), 0.0);
  auto loss = [&](const Eigen::VectorXd& phi) {
    GaussianPolicy<double> p = policy;
    p.setParameters(phi);
    return calcMirrorLoss(p, batch, nullptr);
  };
  BOOST_CHECK_EQUAL(countGradientMismatches(loss, policy.getParameters(), grad, "dLsym/dφ"), 0);
}

BOOST_FIXTURE_TEST_CASE(mirror_loss_matches_its_definition_and_vanishes_for_a_symmetric_pair, Fixture) {
  batch.mirroredObservations = randomMatrix(n, B, rng);
  batch.actionMirror = swapAndFlip();
  const Eigen::MatrixXd mu = policy.calcMean(batch.observations, nullptr);
  const Eigen::MatrixXd muM = policy.calcMean(batch.mirroredObservations, nullptr);
  double expected = 0;
  for (int i = 0; i < B; ++i) {
    const Eigen::Vector3d m = muM.col(i);
    const Eigen::Vector3d pm(m(1), m(0), -m(2));  // P μ(õ'), written out
    expected += (Eigen::Vector3d(mu.col(i)) - pm).squaredNorm();
  }
  BOOST_CHECK(isClose(calcMirrorLoss(policy, batch, nullptr), expected / B, 1e-13, 1e-13, "Lsym"));
  // With P = I and õ' = õ the policy is its own mirror: L_sym = 0 and so is its gradient.
  batch.mirroredObservations = batch.observations;
  batch.actionMirror = Eigen::MatrixXd::Identity(k, k);
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(policy.getParameterCount());
  BOOST_CHECK_EQUAL(calcMirrorLoss(policy, batch, &grad), 0.0);
  BOOST_CHECK_LT(grad.norm(), 1e-14);
}

BOOST_FIXTURE_TEST_CASE(total_loss_adds_the_weighted_mirror_loss_and_its_gradient, Fixture) {
  batch.mirroredObservations = randomMatrix(n, B, rng);
  batch.actionMirror = swapAndFlip();
  const PpoLossWeights w{0.2, 0.7, 0.05, 3.0};
  Eigen::VectorXd gp = Eigen::VectorXd::Zero(policy.getParameterCount());
  const PpoLossValue total = calcPpoLoss(policy, value, batch, w, &gp, nullptr);
  BOOST_CHECK(total.mirror > 0);
  BOOST_CHECK(isClose(total.total, total.policy + 0.7 * total.value - 0.05 * total.entropy + 3.0 * total.mirror,
                      1e-14, 1e-14, "L"));
  auto lossPolicy = [&](const Eigen::VectorXd& phi) {
    GaussianPolicy<double> p = policy;
    p.setParameters(phi);
    return calcPpoLoss(p, value, batch, w, nullptr, nullptr).total;
  };
  BOOST_CHECK_EQUAL(countGradientMismatches(lossPolicy, policy.getParameters(), gp, "dL/dφ with Lsym"), 0);
  // Without mirrored observations the loss refuses rather than reading past the batch.
  batch.mirroredObservations.resize(n, B - 1);
  BOOST_CHECK_EXCEPTION(calcPpoLoss(policy, value, batch, w, &gp, nullptr), std::invalid_argument,
                        [](const std::exception& e) { return std::string(e.what()).find("mirroredObservations") != std::string::npos; });
}

BOOST_AUTO_TEST_CASE(float_network_agrees_with_double) {
  std::mt19937_64 rng(3);
  Mlp<double> md({53, 128, 128, 23});
  md.initialize(rng, 1.0);
  Mlp<float> mf({53, 128, 128, 23});
  mf.setParameters(md.getParameters().cast<float>());
  const Eigen::MatrixXd X = randomMatrix(53, 8, rng);
  const Eigen::MatrixXd yd = md.calcForward(X);
  const Eigen::MatrixXd yf = mf.calcForward(Eigen::MatrixXf(X.cast<float>())).cast<double>();
  // float32 rounding (2^-24 ≈ 6e-8) accumulated over ~180-term sums and three layers.
  BOOST_CHECK_LT((yd - yf).cwiseAbs().maxCoeff(), 1e-4 * (1 + yd.cwiseAbs().maxCoeff()));
}

BOOST_AUTO_TEST_CASE(bad_shapes_are_rejected_with_a_message) {
  BOOST_CHECK_EXCEPTION(Mlp<double>({3}), std::invalid_argument, [](const std::exception& e) {
    return std::string(e.what()).find("at least {inputs, outputs}") != std::string::npos;
  });
  Mlp<double> mlp({3, 4, 2});
  BOOST_CHECK_EXCEPTION(mlp.calcForward(Eigen::MatrixXd(Eigen::MatrixXd::Zero(4, 2))), std::invalid_argument,
                        [](const std::exception& e) {
                          return std::string(e.what()).find("expected 3") != std::string::npos;
                        });
}
