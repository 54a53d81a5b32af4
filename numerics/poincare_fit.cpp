#include "numerics/poincare_fit.h"

#include <algorithm>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "config/input_error.h"

namespace exoguard::validation {

PoincareFit fitPoincareMap(const std::vector<std::vector<double>>& x) {
    const int m = static_cast<int>(x.size());
    const int n = m ? static_cast<int>(x.front().size()) : 0;
    if (n == 0 || m < n + 2)
        throw InputError(fmt::format("a Poincaré map of {} states needs at least {} crossings; got {}", n, n + 2, m));
    Eigen::MatrixXd X(n, m);
    for (int k = 0; k < m; ++k) {
        if (static_cast<int>(x[k].size()) != n)
            throw InputError(fmt::format("crossing {} has {} values, the first {}", k, x[k].size(), n));
        for (int i = 0; i < n; ++i) X(i, k) = x[k][i];
    }
    const Eigen::VectorXd mean = X.rowwise().mean();
    const Eigen::MatrixXd D = X.colwise() - mean;
    const Eigen::MatrixXd D0 = D.leftCols(m - 1), D1 = D.rightCols(m - 1);
    // J D0 = D1 in least squares: J^T = (D0^T)^+ D1^T, by a rank-revealing QR.
    PoincareFit fit;
    fit.pairs = m - 1;
    fit.J = D0.transpose().colPivHouseholderQr().solve(D1.transpose()).transpose();
    const Eigen::MatrixXd residual = D1 - fit.J * D0;
    const double total = D1.squaredNorm();
    fit.r_squared = total > 0 ? 1.0 - residual.squaredNorm() / total : 0.0;
    Eigen::EigenSolver<Eigen::MatrixXd> es(fit.J, false);
    for (int i = 0; i < n; ++i) fit.multipliers.push_back(es.eigenvalues()[i]);
    std::sort(fit.multipliers.begin(), fit.multipliers.end(),
              [](const auto& a, const auto& b) { return std::abs(a) > std::abs(b); });
    fit.max_multiplier = std::abs(fit.multipliers.front());
    return fit;
}

nlohmann::json toJson(const PoincareFit& fit) {
    nlohmann::json j;
    j["max_floquet_multiplier"] = fit.max_multiplier;
    j["orbitally_stable"] = fit.max_multiplier < 1;
    j["pairs"] = fit.pairs;
    j["r_squared"] = fit.r_squared;
    for (const auto& z : fit.multipliers) j["multipliers"].push_back({{"re", z.real()}, {"im", z.imag()}, {"abs", std::abs(z)}});
    return j;
}

}  // namespace exoguard::validation
