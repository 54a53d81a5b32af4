#include "validation/paired_outcomes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace exoguard::learning {

double calcMcNemarExactP(int saved, int lost) {
    if (saved < 0 || lost < 0)
        throw std::invalid_argument("calcMcNemarExactP: saved = " + std::to_string(saved) + ", lost = " +
                                    std::to_string(lost) + ": expected counts >= 0");
    const int n = saved + lost;
    if (n == 0) return 1.0;
    const int k = std::min(saved, lost);
    // P(X <= k) for X ~ Binomial(n, 1/2), doubled (the distribution is symmetric), at most 1.
    double tail = 0;
    for (int i = 0; i <= k; ++i)
        tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
    return std::min(1.0, 2.0 * tail);
}

}  // namespace exoguard::learning
