// Paired trials (the same push without and with a device): is the difference more than chance?
#pragma once

namespace exoguard::learning {

/// Exact two-sided McNemar test of paired binary outcomes: the probability, if the device made no
/// difference (each discordant pair equally likely to go either way), of a split of the
/// saved + lost discordant pairs at least as uneven as the one observed. 1 when there are none.
/// Sums binomial(n, 1/2) terms in log space, so it is exact to rounding for any n.
/// @throws std::invalid_argument if saved or lost is negative.
double calcMcNemarExactP(int saved, int lost);

}  // namespace exoguard::learning
