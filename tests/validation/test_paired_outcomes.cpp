// calcMcNemarExactP: the paired-trial test that evaluate walk --device reports, against binomial
// tails computed by hand.
#define BOOST_TEST_MODULE paired_outcomes
#include <boost/test/unit_test.hpp>

#include <stdexcept>

#include "validation/paired_outcomes.h"

using namespace exoguard::learning;

BOOST_AUTO_TEST_CASE(mcnemar_exact_p_against_hand_computed_binomials) {
    // n = 3 discordant pairs, split 3:0 -> 2 * (1/8) = 0.25; 2:1 -> 2 * (1/8 + 3/8) = 1.
    BOOST_CHECK_CLOSE(calcMcNemarExactP(3, 0), 0.25, 1e-10);
    BOOST_CHECK_CLOSE(calcMcNemarExactP(0, 3), 0.25, 1e-10);
    BOOST_CHECK_EQUAL(calcMcNemarExactP(2, 1), 1.0);
    // 10:0 -> 2 / 1024; 8:2 -> 2 * (1 + 10 + 45) / 1024 = 0.109375.
    BOOST_CHECK_CLOSE(calcMcNemarExactP(10, 0), 2.0 / 1024, 1e-9);
    BOOST_CHECK_CLOSE(calcMcNemarExactP(8, 2), 0.109375, 1e-9);
    BOOST_CHECK_EQUAL(calcMcNemarExactP(0, 0), 1.0);
    BOOST_CHECK_EQUAL(calcMcNemarExactP(1, 1), 1.0);
    // Large n stays finite and symmetric: 600:400 is far from chance.
    const double p = calcMcNemarExactP(600, 400);
    BOOST_CHECK(p > 0 && p < 1e-9);
    BOOST_CHECK_CLOSE(p, calcMcNemarExactP(400, 600), 1e-9);
    BOOST_CHECK_THROW(calcMcNemarExactP(-1, 2), std::invalid_argument);
}
