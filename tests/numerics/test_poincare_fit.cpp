// The data-driven Floquet estimate (numerics/poincare_fit.h): strides of a known linear map with
// noise give back its eigenvalues; too few strides are refused.
#define BOOST_TEST_MODULE poincare_fit
#include <boost/test/unit_test.hpp>

#include <random>

#include <Eigen/Dense>

#include "config/input_error.h"
#include "numerics/poincare_fit.h"

using namespace exoguard;

BOOST_AUTO_TEST_CASE(a_noisy_linear_map_gives_back_its_multipliers) {
    // A = V diag(0.7, 0.4 +- 0.3i, -0.2) V^-1 about a fixed point, driven by small noise each stride.
    const int n = 4;
    Eigen::MatrixXd B(n, n);
    B << 0.7, 0, 0, 0,  //
        0, 0.4, -0.3, 0,  //
        0, 0.3, 0.4, 0,  //
        0, 0, 0, -0.2;
    Eigen::MatrixXd V(n, n);
    V << 1, 0.2, -0.1, 0.3,  //
        0.1, 1, 0.4, 0,  //
        -0.3, 0, 1, 0.2,  //
        0.2, -0.1, 0.1, 1;
    const Eigen::MatrixXd A = V * B * V.inverse();
    const Eigen::VectorXd xs = (Eigen::VectorXd(n) << 0.3, -1.2, 2.0, 0.05).finished();
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.01);
    std::vector<std::vector<double>> sections;
    Eigen::VectorXd x = xs;
    for (int k = 0; k < 3000; ++k) {
        sections.emplace_back(x.data(), x.data() + n);
        Eigen::VectorXd e(n);
        for (int i = 0; i < n; ++i) e[i] = noise(rng);
        x = xs + A * (x - xs) + e;
    }
    const validation::PoincareFit fit = validation::fitPoincareMap(sections);
    BOOST_TEST(fit.pairs == 2999);
    BOOST_TEST(fit.max_multiplier == 0.7, boost::test_tools::tolerance(0.05));
    BOOST_TEST(std::abs(fit.multipliers[1]) == 0.5, boost::test_tools::tolerance(0.1));  // |0.4 +- 0.3i|
    BOOST_TEST(std::abs(fit.multipliers[1].imag()) > 0.2);
    BOOST_TEST(fit.r_squared > 0.3);
    BOOST_TEST(validation::toJson(fit)["orbitally_stable"].get<bool>());
    // An unstable map is found unstable.
    std::vector<std::vector<double>> grow;
    double y = 1e-3;
    for (int k = 0; k < 30; ++k) {
        grow.push_back({y + 0.001 * noise(rng), 0.5 * y + 0.001 * noise(rng)});
        y *= 1.2;
    }
    BOOST_TEST(validation::fitPoincareMap(grow).max_multiplier > 1.0);
}

BOOST_AUTO_TEST_CASE(too_few_strides_are_refused) {
    std::vector<std::vector<double>> four(4, std::vector<double>(3, 0.0));
    BOOST_CHECK_THROW(validation::fitPoincareMap(four), InputError);
    std::vector<std::vector<double>> ragged(10, std::vector<double>(2, 0.0));
    ragged[5].push_back(1.0);
    BOOST_CHECK_THROW(validation::fitPoincareMap(ragged), InputError);
}
