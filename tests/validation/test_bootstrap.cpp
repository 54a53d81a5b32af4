// Unit tests of the bootstrap intervals (validation/bootstrap.h): exact cases, determinism, the
// coverage of the percentile interval on normal samples, and the errors.
#define BOOST_TEST_MODULE validation_bootstrap
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "validation/bootstrap.h"

using namespace exoguard::validation;

BOOST_AUTO_TEST_CASE(quantiles_interpolate_between_order_statistics) {
    const std::vector<double> s{1, 2, 3, 4, 5};
    BOOST_TEST(calcSortedQuantile(s, 0.0) == 1.0);
    BOOST_TEST(calcSortedQuantile(s, 1.0) == 5.0);
    BOOST_TEST(calcSortedQuantile(s, 0.5) == 3.0);
    BOOST_TEST(calcSortedQuantile(s, 0.125) == 1.5);
    BOOST_TEST(calcSortedQuantile({7.0}, 0.3) == 7.0);
    BOOST_CHECK_THROW(calcSortedQuantile({}, 0.5), std::invalid_argument);
    BOOST_CHECK_THROW(calcSortedQuantile(s, 1.5), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(equal_values_give_an_interval_of_zero_width) {
    const BootstrapInterval r = bootstrapMean({2.5, 2.5, 2.5, 2.5});
    BOOST_TEST(r.estimate == 2.5);
    BOOST_TEST(r.low == 2.5);
    BOOST_TEST(r.high == 2.5);
    BOOST_TEST(r.samples == 4);
    BOOST_TEST(r.resamples == 10000);
}

BOOST_AUTO_TEST_CASE(two_values_resample_to_their_extremes) {
    // Means of resamples of {0, 1}: 0, 0.5 and 1 with probabilities 1/4, 1/2, 1/4, so the 2.5 % and
    // 97.5 % quantiles are the values themselves.
    const BootstrapInterval r = bootstrapMean({0.0, 1.0});
    BOOST_TEST(r.estimate == 0.5);
    BOOST_TEST(r.low == 0.0);
    BOOST_TEST(r.high == 1.0);
    // At a 40 % level the quantiles are at 30 % and 70 %: inside the middle half, at 0.5.
    BootstrapOptions o;
    o.level = 0.4;
    const BootstrapInterval m = bootstrapMean({0.0, 1.0}, o);
    BOOST_TEST(m.low == 0.5);
    BOOST_TEST(m.high == 0.5);
}

BOOST_AUTO_TEST_CASE(the_same_seed_gives_the_same_interval_and_another_seed_another) {
    const std::vector<double> x{3.1, 4.7, 2.2, 5.9, 4.4, 3.8, 6.0, 2.9};
    const BootstrapInterval a = bootstrapMean(x), b = bootstrapMean(x);
    BOOST_TEST(a.low == b.low);
    BOOST_TEST(a.high == b.high);
    BootstrapOptions o;
    o.seed = 2;
    const BootstrapInterval c = bootstrapMean(x, o);
    BOOST_TEST((c.low != a.low || c.high != a.high));
    BOOST_TEST(a.low < a.estimate);
    BOOST_TEST(a.estimate < a.high);
}

BOOST_AUTO_TEST_CASE(the_percentile_interval_covers_a_normal_mean_near_its_level) {
    // 400 samples of 20 from N(10, 2): the 95 % percentile interval should cover 10 in about 93 % of
    // them (it is known to undercover slightly at this size); 0.88..0.98 is wide enough for 400.
    std::mt19937_64 rng(12345);
    std::normal_distribution<double> normal(10.0, 2.0);
    int covered = 0;
    const int trials = 400;
    BootstrapOptions o;
    o.resamples = 2000;
    for (int t = 0; t < trials; ++t) {
        std::vector<double> x(20);
        for (double& v : x) v = normal(rng);
        o.seed = static_cast<std::uint64_t>(t + 1);
        const BootstrapInterval r = bootstrapMean(x, o);
        if (r.low <= 10.0 && 10.0 <= r.high) ++covered;
        // The interval's half width is near 1.96 sigma / sqrt(n) = 0.88.
        BOOST_TEST_REQUIRE(r.high - r.low > 0.8);
        BOOST_TEST_REQUIRE(r.high - r.low < 2.8);
    }
    const double coverage = static_cast<double>(covered) / trials;
    BOOST_TEST_INFO("coverage " << coverage);
    BOOST_TEST(coverage > 0.88);
    BOOST_TEST(coverage < 0.98);
}

BOOST_AUTO_TEST_CASE(a_constant_paired_ratio_is_its_own_interval) {
    // Every pair's ratio is 1.35: every resample's change is +35 %, whatever it draws.
    const std::vector<double> without{1000, 1800, 1200, 2600, 900, 1500, 2100, 1750};
    std::vector<double> with;
    for (double a : without) with.push_back(1.35 * a);
    const BootstrapInterval r = bootstrapPairedRelativeChange(without, with);
    BOOST_TEST(r.estimate == 35.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r.low == 35.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r.high == 35.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r.samples == 8);
}

BOOST_AUTO_TEST_CASE(pairing_keeps_what_the_pairs_share_out_of_the_interval) {
    // Areas that vary a lot between onsets but change by +30 % +-5 % within each pair: the paired
    // interval stays near +25..+35 %, much narrower than the areas' own spread would allow.
    const std::vector<double> without{500, 3000, 1200, 4500, 800, 2500, 3600, 1000};
    const std::vector<double> ratio{1.30, 1.25, 1.35, 1.28, 1.33, 1.31, 1.27, 1.32};
    std::vector<double> with;
    for (std::size_t i = 0; i < without.size(); ++i) with.push_back(ratio[i] * without[i]);
    const BootstrapInterval r = bootstrapPairedRelativeChange(without, with);
    BOOST_TEST(r.low > 25.0);
    BOOST_TEST(r.high < 35.0);
    BOOST_TEST(r.low <= r.estimate);
    BOOST_TEST(r.estimate <= r.high);
    // Unpaired, the with-areas' own mean interval spans more than the whole change.
    const BootstrapInterval w = bootstrapMean(with);
    BOOST_TEST((w.high - w.low) / r.estimate > 1.0);
}

BOOST_AUTO_TEST_CASE(the_difference_of_two_constant_changes_is_exact) {
    // +50 % on one set, +20 % on another: every replicate's difference is 30 points.
    const std::vector<double> a{1000, 2000, 1500}, b{800, 1200, 900, 1100};
    std::vector<double> a2, b2;
    for (double x : a) a2.push_back(1.2 * x);
    for (double x : b) b2.push_back(1.5 * x);
    const BootstrapInterval d = bootstrapChangeDifference(a, a2, b, b2);
    BOOST_TEST(d.estimate == 30.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(d.low == 30.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(d.high == 30.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(d.samples == 7);
    // Noisy changes: the interval holds the estimate and is wider than either set's own interval.
    const std::vector<double> n0{1000, 1100, 900, 1050, 950, 1000}, n1{1300, 1250, 1100, 1400, 1150, 1200};
    const BootstrapInterval one = bootstrapPairedRelativeChange(n0, n1);
    const BootstrapInterval diff = bootstrapChangeDifference(n0, n1, n0, n1);
    BOOST_TEST(diff.estimate == 0.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(diff.low < 0.0);
    BOOST_TEST(diff.high > 0.0);
    BOOST_TEST(diff.high - diff.low > one.high - one.low);
    BOOST_CHECK_THROW(bootstrapChangeDifference(a, a2, b, {1.0}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(bad_inputs_are_named) {
    const auto says = [](const std::string& part) {
        return [part](const std::invalid_argument& e) { return std::string(e.what()).find(part) != std::string::npos; };
    };
    BOOST_CHECK_EXCEPTION(bootstrapMean({}), std::invalid_argument, says("no values"));
    BOOST_CHECK_EXCEPTION(bootstrapMean({1.0, NAN}), std::invalid_argument, says("values[1]"));
    BootstrapOptions o;
    o.level = 1.0;
    BOOST_CHECK_EXCEPTION(bootstrapMean({1.0}, o), std::invalid_argument, says("level"));
    o = {};
    o.resamples = 10;
    BOOST_CHECK_EXCEPTION(bootstrapMean({1.0}, o), std::invalid_argument, says("resamples"));
    BOOST_CHECK_EXCEPTION(bootstrapPairedRelativeChange({1.0, 2.0}, {1.0}), std::invalid_argument, says("pairs"));
    BOOST_CHECK_EXCEPTION(bootstrapPairedRelativeChange({}, {}), std::invalid_argument, says("no pairs"));
    BOOST_CHECK_EXCEPTION(bootstrapPairedRelativeChange({0.0, 0.0}, {1.0, 1.0}), std::invalid_argument,
                          says("mean without"));
    BOOST_CHECK_EXCEPTION(bootstrapPairedRelativeChange({1.0, -1.0}, {1.0, 1.0}), std::invalid_argument,
                          says("without[1]"));
}
