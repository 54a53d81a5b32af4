// Unit tests: GAE against a hand-computed example with a time-limit truncation, a termination
// and the end of the buffer; Monte Carlo returns at γ = λ = 1.
#define BOOST_TEST_MODULE rl_gae
#include <boost/test/unit_test.hpp>

#include "rl/gae.h"
#include "tests/rl/tolerance.h"

using namespace exoguard::learning;
using exoguard::learning::test::isClose;

BOOST_AUTO_TEST_CASE(gae_equals_hand_computed_example_with_truncation) {
  // γ = 0.9, λ = 0.8 (γλ = 0.72). Episode 1 = steps 0–1, cut by a time limit at step 1 with
  // V(s_2') = 10; episode 2 = steps 2–3, terminated at step 3; episode 3 = step 4, cut by the
  // end of the buffer with V(s_5) = 3.
  const std::vector<double> r{1, 2, 3, 4, 5}, V{0.5, 1.0, 1.5, 2.0, 2.5};
  const std::vector<StepEnd> ends{StepEnd::kContinue, StepEnd::kTruncated, StepEnd::kContinue,
                                  StepEnd::kTerminated, StepEnd::kTruncated};
  const std::vector<double> boot{99, 10, 99, 99, 3};  // 99: must not be read
  const GaeResult g = calcGae(r, V, ends, boot, 0.9, 0.8);
  // t=4: δ = 5 + 0.9·3 − 2.5 = 5.2                Â = 5.2
  // t=3: δ = 4 − 2.0 = 2.0 (terminal)             Â = 2.0
  // t=2: δ = 3 + 0.9·2.0 − 1.5 = 3.3              Â = 3.3 + 0.72·2.0 = 4.74
  // t=1: δ = 2 + 0.9·10 − 1.0 = 10.0 (truncated)  Â = 10.0
  // t=0: δ = 1 + 0.9·1.0 − 0.5 = 1.4              Â = 1.4 + 0.72·10.0 = 8.6
  const std::vector<double> A{8.6, 10.0, 4.74, 2.0, 5.2};
  for (int t = 0; t < 5; ++t) {
    BOOST_CHECK(isClose(g.advantages[t], A[t], 1e-14, 1e-14, "A" + std::to_string(t)));
    BOOST_CHECK(isClose(g.returns[t], A[t] + V[t], 1e-14, 1e-14, "R" + std::to_string(t)));
  }
  // Treating the truncation as a termination would give Â_1 = 2 − 1 = 1: the two differ.
  std::vector<StepEnd> wrong = ends;
  wrong[1] = StepEnd::kTerminated;
  BOOST_CHECK(isClose(calcGae(r, V, wrong, boot, 0.9, 0.8).advantages[1], 1.0, 1e-14, 1e-14));
}

BOOST_AUTO_TEST_CASE(gae_with_unit_gamma_lambda_gives_monte_carlo_returns) {
  const std::vector<double> r{1, -2, 0.5, 3}, V{7, -1, 4, 0.25};
  const std::vector<StepEnd> ends{StepEnd::kContinue, StepEnd::kTerminated, StepEnd::kContinue,
                                  StepEnd::kTerminated};
  const GaeResult g = calcGae(r, V, ends, std::vector<double>(4, 0.0), 1.0, 1.0);
  const std::vector<double> mc{-1, -2, 3.5, 3};
  for (int t = 0; t < 4; ++t) BOOST_CHECK(isClose(g.returns[t], mc[t], 1e-14, 1e-14));
}

BOOST_AUTO_TEST_CASE(gae_rejects_an_open_last_step_and_bad_sizes) {
  BOOST_CHECK_EXCEPTION(calcGae({1}, {0}, {StepEnd::kContinue}, {0}, 0.99, 0.95),
                        std::invalid_argument, [](const std::exception& e) {
                          return std::string(e.what()).find("kTruncated") != std::string::npos;
                        });
  BOOST_CHECK_THROW(calcGae({1, 2}, {0}, {StepEnd::kTerminated}, {0}, 0.99, 0.95),
                    std::invalid_argument);
  BOOST_CHECK_THROW(calcGae({1}, {0}, {StepEnd::kTerminated}, {0}, 1.5, 0.95),
                    std::invalid_argument);
}
