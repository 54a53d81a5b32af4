#include "validation/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace exoguard::validation {

namespace {

void checkOptions(const BootstrapOptions& o, const char* who) {
    if (!(o.level > 0 && o.level < 1))
        throw std::invalid_argument(fmt::format("{}: level = {}: expected a value in (0, 1)", who, o.level));
    if (o.resamples < 100 || o.resamples > 10000000)
        throw std::invalid_argument(fmt::format("{}: resamples = {}: expected 100..10000000", who, o.resamples));
}

void checkValues(const std::vector<double>& v, const char* who, const char* name, bool nonNegative) {
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]) || (nonNegative && v[i] < 0))
            throw std::invalid_argument(fmt::format("{}: {}[{}] = {}: expected a finite value{}", who, name, i, v[i],
                                                    nonNegative ? " >= 0" : ""));
}

/// An index in [0, n) from one 64-bit draw, by multiply-and-shift: the same on every standard
/// library (std::uniform_int_distribution is not specified bit for bit).
std::size_t drawIndex(std::mt19937_64& rng, std::size_t n) {
    return static_cast<std::size_t>((static_cast<unsigned __int128>(rng()) * n) >> 64);
}

BootstrapInterval finish(double estimate, std::vector<double>& stats, const BootstrapOptions& o, int samples) {
    std::sort(stats.begin(), stats.end());
    BootstrapInterval r;
    r.estimate = estimate;
    r.low = calcSortedQuantile(stats, 0.5 * (1.0 - o.level));
    r.high = calcSortedQuantile(stats, 0.5 * (1.0 + o.level));
    r.level = o.level;
    r.samples = samples;
    r.resamples = o.resamples;
    return r;
}

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
}

}  // namespace

double calcSortedQuantile(const std::vector<double>& sorted, double p) {
    if (sorted.empty()) throw std::invalid_argument("calcSortedQuantile: no values");
    if (!(p >= 0 && p <= 1)) throw std::invalid_argument(fmt::format("calcSortedQuantile: p = {}: expected [0, 1]", p));
    const double h = p * static_cast<double>(sorted.size() - 1);
    const auto k = static_cast<std::size_t>(std::floor(h));
    if (k + 1 >= sorted.size()) return sorted.back();
    return sorted[k] + (h - static_cast<double>(k)) * (sorted[k + 1] - sorted[k]);
}

BootstrapInterval bootstrapMean(const std::vector<double>& values, const BootstrapOptions& o) {
    const char* who = "bootstrapMean";
    checkOptions(o, who);
    if (values.empty()) throw std::invalid_argument("bootstrapMean: no values");
    checkValues(values, who, "values", false);
    const std::size_t n = values.size();
    std::mt19937_64 rng(o.seed);
    std::vector<double> stats(static_cast<std::size_t>(o.resamples));
    for (double& s : stats) {
        double sum = 0;
        for (std::size_t i = 0; i < n; ++i) sum += values[drawIndex(rng, n)];
        s = sum / static_cast<double>(n);
    }
    return finish(mean(values), stats, o, static_cast<int>(n));
}

namespace {

/// Checks one paired set and returns 100 (mean(with) / mean(without) − 1).
double checkedPairedChange(const std::vector<double>& without, const std::vector<double>& with, const char* who) {
    if (without.size() != with.size())
        throw std::invalid_argument(fmt::format("{}: {} values without and {} with: expected pairs", who,
                                                without.size(), with.size()));
    if (without.empty()) throw std::invalid_argument(fmt::format("{}: no pairs", who));
    checkValues(without, who, "without", true);
    checkValues(with, who, "with", true);
    const double m0 = mean(without);
    if (!(m0 > 0)) throw std::invalid_argument(fmt::format("{}: the mean without is {}: expected > 0", who, m0));
    return 100.0 * (mean(with) / m0 - 1.0);
}

/// One replicate of a paired change: the pairs resampled with replacement (redrawn while the
/// resample's sum without is not positive; it terminates, as some pair has without > 0).
double resampledPairedChange(const std::vector<double>& without, const std::vector<double>& with, std::mt19937_64& rng) {
    const std::size_t n = without.size();
    double a = 0, b = 0;
    do {
        a = b = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t k = drawIndex(rng, n);
            a += without[k];
            b += with[k];
        }
    } while (!(a > 0));
    return 100.0 * (b / a - 1.0);
}

}  // namespace

BootstrapInterval bootstrapPairedRelativeChange(const std::vector<double>& without, const std::vector<double>& with,
                                                const BootstrapOptions& o) {
    const char* who = "bootstrapPairedRelativeChange";
    checkOptions(o, who);
    const double estimate = checkedPairedChange(without, with, who);
    std::mt19937_64 rng(o.seed);
    std::vector<double> stats(static_cast<std::size_t>(o.resamples));
    for (double& s : stats) s = resampledPairedChange(without, with, rng);
    return finish(estimate, stats, o, static_cast<int>(without.size()));
}

BootstrapInterval bootstrapChangeDifference(const std::vector<double>& without_a, const std::vector<double>& with_a,
                                            const std::vector<double>& without_b, const std::vector<double>& with_b,
                                            const BootstrapOptions& o) {
    const char* who = "bootstrapChangeDifference";
    checkOptions(o, who);
    const double estimate = checkedPairedChange(without_b, with_b, who) - checkedPairedChange(without_a, with_a, who);
    std::mt19937_64 rng(o.seed);
    std::vector<double> stats(static_cast<std::size_t>(o.resamples));
    for (double& s : stats) {
        const double a = resampledPairedChange(without_a, with_a, rng);
        s = resampledPairedChange(without_b, with_b, rng) - a;
    }
    return finish(estimate, stats, o, static_cast<int>(without_a.size() + without_b.size()));
}

}  // namespace exoguard::validation
