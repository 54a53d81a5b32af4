// Unit tests: Adam equals steps computed by hand, gradient clipping, LR schedule, running
// observation normaliser against batch statistics.
#define BOOST_TEST_MODULE rl_optim
#include <boost/test/unit_test.hpp>

#include "rl/adam.h"
#include "rl/gradient_clipping.h"
#include "rl/lr_schedule.h"
#include "rl/running_normalizer.h"
#include "tests/rl/tolerance.h"

#include <cmath>
#include <random>

using namespace exoguard::learning;
using exoguard::learning::test::isClose;

BOOST_AUTO_TEST_CASE(adam_two_steps_equal_hand_computation) {
  // θ0 = (1, −2), g1 = (0.5, −0.1), g2 = (−0.2, 0.3), α = 0.1, β1 = 0.9, β2 = 0.999, ε = 1e-8.
  Adam<double> adam(2, AdamSettings{0.9, 0.999, 1e-8});
  Eigen::VectorXd theta(2);
  theta << 1.0, -2.0;
  Eigen::VectorXd g1(2), g2(2);
  g1 << 0.5, -0.1;
  g2 << -0.2, 0.3;
  adam.step(theta, g1, 0.1);
  // t = 1: m = 0.1 g1 = (0.05, −0.01), v = 0.001 g1² = (2.5e-4, 1e-5),
  //        m̂ = m/0.1 = (0.5, −0.1), v̂ = v/0.001 = (0.25, 0.01).
  const double t1a = 1.0 - 0.1 * 0.5 / (0.5 + 1e-8);
  const double t1b = -2.0 - 0.1 * (-0.1) / (0.1 + 1e-8);
  BOOST_CHECK(isClose(theta(0), t1a, 1e-15, 1e-15, "theta1[0]"));
  BOOST_CHECK(isClose(theta(1), t1b, 1e-15, 1e-15, "theta1[1]"));
  adam.step(theta, g2, 0.1);
  // t = 2: m = 0.9 (0.05, −0.01) + 0.1 (−0.2, 0.3) = (0.025, 0.021),
  //        v = 0.999 (2.5e-4, 1e-5) + 0.001 (0.04, 0.09) = (2.8975e-4, 9.999e-5),
  //        m̂ = m/(1 − 0.81) = m/0.19, v̂ = v/(1 − 0.998001) = v/0.001999.
  const double mh0 = 0.025 / 0.19, mh1 = 0.021 / 0.19;
  const double vh0 = 2.8975e-4 / 0.001999, vh1 = 9.999e-5 / 0.001999;
  BOOST_CHECK(isClose(theta(0), t1a - 0.1 * mh0 / (std::sqrt(vh0) + 1e-8), 1e-13, 1e-14, "theta2[0]"));
  BOOST_CHECK(isClose(theta(1), t1b - 0.1 * mh1 / (std::sqrt(vh1) + 1e-8), 1e-13, 1e-14, "theta2[1]"));
  BOOST_CHECK_EQUAL(adam.getStepCount(), 2);
  BOOST_CHECK(isClose(adam.getFirstMoment()(1), 0.021, 1e-14, 1e-16, "m[1]"));
  BOOST_CHECK(isClose(adam.getSecondMoment()(0), 2.8975e-4, 1e-13, 1e-18, "v[0]"));
}

BOOST_AUTO_TEST_CASE(adam_rejects_bad_settings_and_sizes) {
  BOOST_CHECK_THROW(Adam<double>(3, AdamSettings{1.0, 0.999, 1e-8}), std::invalid_argument);
  Adam<float> adam(3, AdamSettings{});
  Eigen::VectorXf p = Eigen::VectorXf::Zero(3), g = Eigen::VectorXf::Zero(2);
  BOOST_CHECK_THROW(adam.step(p, g, 1e-3), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(gradient_norm_clipping_keeps_direction) {
  Eigen::VectorXd g(3);
  g << 3.0, 4.0, 12.0;  // ‖g‖ = 13
  const double before = clipGradientNorm<double>(g, 6.5);
  BOOST_CHECK(isClose(before, 13.0, 1e-15, 0, "norm before"));
  BOOST_CHECK(isClose(g.norm(), 6.5, 1e-15, 0, "norm after"));
  BOOST_CHECK(isClose(g(2) / g(0), 4.0, 1e-15, 0, "direction"));
  Eigen::VectorXd small(2);
  small << 0.1, -0.2;
  const Eigen::VectorXd copy = small;
  clipGradientNorm<double>(small, 1.0);
  BOOST_CHECK(small == copy);  // under the bound: untouched, bit for bit
}

BOOST_AUTO_TEST_CASE(learning_rate_schedules) {
  BOOST_CHECK_EQUAL(calcLearningRate(LrSchedule::kConstant, 3e-4, 0.0, 500, 1000), 3e-4);
  BOOST_CHECK(isClose(calcLearningRate(LrSchedule::kLinear, 3e-4, 0.0, 0, 1000), 3e-4, 1e-15, 0));
  BOOST_CHECK(isClose(calcLearningRate(LrSchedule::kLinear, 3e-4, 0.1, 500, 1000), 3e-4 * 0.55, 1e-15, 0));
  BOOST_CHECK(isClose(calcLearningRate(LrSchedule::kLinear, 3e-4, 0.1, 5000, 1000), 3e-5, 1e-15, 0));
}

BOOST_AUTO_TEST_CASE(adaptive_learning_rate_follows_the_kl_within_its_bounds) {
  const AdaptiveLrLimits lim{0.01, 1e-5, 1e-3};
  BOOST_CHECK(isClose(adaptLearningRate(1e-4, 0.05, lim), 1e-4 / 1.5, 1e-15, 0));   // KL > 2 x desired
  BOOST_CHECK(isClose(adaptLearningRate(1e-4, 0.001, lim), 1.5e-4, 1e-15, 0));      // KL < desired / 2
  BOOST_CHECK_EQUAL(adaptLearningRate(1e-4, 0.01, lim), 1e-4);                      // inside the band
  BOOST_CHECK_EQUAL(adaptLearningRate(1e-4, 0.02, lim), 1e-4);                      // its upper edge
  BOOST_CHECK_EQUAL(adaptLearningRate(1e-4, 0.005, lim), 1e-4);                     // its lower edge
  BOOST_CHECK_EQUAL(adaptLearningRate(1e-5, 1.0, lim), 1e-5);                       // clamped below
  BOOST_CHECK_EQUAL(adaptLearningRate(9e-4, 0.0, lim), 1e-3);                       // clamped above
  BOOST_CHECK_EQUAL(adaptLearningRate(1e-4, std::nan(""), lim), 1e-4);              // no information
  BOOST_CHECK_EQUAL(adaptLearningRate(1e-4, -1e-3, lim), 1e-4);
  // The schedule itself starts from the initial rate; the trainer carries the adapted one.
  BOOST_CHECK_EQUAL(calcLearningRate(LrSchedule::kAdaptiveKl, 3e-4, 0.0, 500, 1000), 3e-4);
}

BOOST_AUTO_TEST_CASE(running_normalizer_matches_batch_statistics_and_merges) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> normal(3.0, 2.0);
  Eigen::MatrixXd all(4, 300);
  for (Eigen::Index i = 0; i < all.size(); ++i) all.data()[i] = normal(rng) * (1 + i % 4);
  RunningNormalizer incremental(4, 5.0);
  incremental.update(all.leftCols(17));
  incremental.update(all.middleCols(17, 200));
  incremental.update(all.rightCols(83));
  const Eigen::VectorXd mean = all.rowwise().mean();
  const Eigen::VectorXd var = (all.colwise() - mean).array().square().rowwise().mean();
  for (int j = 0; j < 4; ++j) {
    BOOST_CHECK(isClose(incremental.getMean()(j), mean(j), 1e-12, 1e-12, "mean"));
    BOOST_CHECK(isClose(incremental.calcVariance()(j), var(j) + 1e-8, 1e-12, 1e-12, "var"));
  }
  RunningNormalizer a(4, 5.0), b(4, 5.0);
  a.update(all.leftCols(100));
  b.update(all.rightCols(200));
  a.merge(b);
  BOOST_CHECK(isClose(a.getMean()(2), mean(2), 1e-12, 1e-12, "merged mean"));
  BOOST_CHECK_EQUAL(a.getCount(), 300.0);
  // õ = (o − mean)/σ, clipped at ±5.
  Eigen::VectorXd o = mean;
  o(0) += std::sqrt(var(0) + 1e-8);
  o(1) += 100 * std::sqrt(var(1));
  const Eigen::VectorXd z = incremental.normalize(o);
  BOOST_CHECK(isClose(z(0), 1.0, 1e-10, 1e-10, "z0"));
  BOOST_CHECK_EQUAL(z(1), 5.0);
  BOOST_CHECK(std::abs(z(2)) < 1e-10);
  // No data yet: identity.
  RunningNormalizer fresh(2);
  BOOST_CHECK(isClose(fresh.normalize(Eigen::Vector2d(0.5, -2))(1), -2 / std::sqrt(1 + 1e-8), 1e-15, 0));
}
