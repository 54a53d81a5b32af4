#pragma once
/// @file poincare_fit.h
/// Orbital stability from data: the linear Poincaré map fitted to many strides of a walker, as on
/// people (Hurmuzlu & Basdogan 1994; Dingwell & Kang 2007). With x_k the state at the k-th crossing
/// of the section (e.g. a heel strike) and x* their mean, the deviations d_k = x_k − x* are
/// fitted by d_{k+1} = J d_k (least squares over all consecutive pairs); the eigenvalues of J are
/// the estimated Floquet multipliers. It needs the strides to vary (people do; a deterministic
/// walker needs small perturbations) and more pairs than state dimensions.

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace exoguard::validation {

struct PoincareFit {
    Eigen::MatrixXd J;                              ///< the fitted map of deviations
    std::vector<std::complex<double>> multipliers;  ///< eigenvalues of J, largest magnitude first
    double max_multiplier = 0;                      ///< |largest|
    int pairs = 0;                                  ///< consecutive crossings fitted
    double r_squared = 0;  ///< share of the next deviations' variance the fit explains (0..1)
};

/// @param sections x_k, each of the same size n; consecutive ones are strides in sequence.
/// @throws InputError with fewer than n + 2 crossings (the fit would be underdetermined) or states of
///         different sizes.
PoincareFit fitPoincareMap(const std::vector<std::vector<double>>& sections);

/// {"max_floquet_multiplier", "multipliers": [{"re", "im", "abs"}], "pairs", "r_squared"}.
nlohmann::json toJson(const PoincareFit& fit);

}  // namespace exoguard::validation
