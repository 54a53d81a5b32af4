// Bootstrap confidence intervals over a few samples (e.g. a stability region's area at 8 push
// onsets), so that a suite reports an effect with the interval a reader can judge it by.
#pragma once

#include <cstdint>
#include <vector>

namespace exoguard::validation {

/// A statistic and its percentile bootstrap interval.
struct BootstrapInterval {
    double estimate = 0;   ///< the statistic of the samples themselves
    double low = 0;        ///< the (1 − level)/2 quantile of the resampled statistics
    double high = 0;       ///< the (1 + level)/2 quantile
    double level = 0.95;   ///< nominal coverage, in (0, 1)
    int samples = 0;       ///< how many samples (or pairs) stand behind it
    int resamples = 0;     ///< bootstrap resamples drawn
};

/// Options shared by the bootstrap functions.
struct BootstrapOptions {
    double level = 0.95;       ///< in (0, 1)
    int resamples = 10000;     ///< in [100, 10^7]
    std::uint64_t seed = 1;    ///< the same seed gives the same interval, bit for bit, on every platform
};

/// The mean of @p values with its percentile bootstrap interval (Efron & Tibshirani 1993, ch. 13):
/// resample the values with replacement, take the mean of each resample, and read the quantiles
/// (linear interpolation between order statistics). With few samples the percentile interval
/// covers somewhat less than its nominal level (about 93 % for 20 normal samples at 95 %).
/// @throws std::invalid_argument on no values, a value that is not finite, or bad options.
BootstrapInterval bootstrapMean(const std::vector<double>& values, const BootstrapOptions& options = {});

/// The paired relative change 100 (mean(with) / mean(without) − 1) [%], with its percentile
/// bootstrap interval from resampling the pairs (without[i], with[i]) together, so that what the
/// pairs share (the same walking state, the same pushes) does not widen the interval. A resample
/// whose mean of @p without is not positive is redrawn.
/// @throws std::invalid_argument on sizes that differ, fewer than one pair, a value that is not
///         finite or negative, a mean of @p without that is not positive, or bad options.
BootstrapInterval bootstrapPairedRelativeChange(const std::vector<double>& without, const std::vector<double>& with,
                                                const BootstrapOptions& options = {});

/// The difference of two paired relative changes from independent samples (e.g. the device's gain
/// on the older walker minus its gain on the young one, each over its own onsets):
/// change(b) − change(a) [percentage points], each resampled on its own pairs in every replicate.
/// @throws std::invalid_argument as bootstrapPairedRelativeChange for either set.
BootstrapInterval bootstrapChangeDifference(const std::vector<double>& without_a, const std::vector<double>& with_a,
                                            const std::vector<double>& without_b, const std::vector<double>& with_b,
                                            const BootstrapOptions& options = {});

/// The quantile @p p in [0, 1] of @p sorted (ascending, non-empty), interpolating linearly between
/// order statistics (R's type 7).
double calcSortedQuantile(const std::vector<double>& sorted, double p);

}  // namespace exoguard::validation
