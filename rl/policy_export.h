// Writing a trained policy in the deployment format of exported_policy.h.
#pragma once

#include "rl/gaussian_policy.h"
#include "rl/running_normalizer.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace exoguard::learning {

/// Bytes of the ExportedPolicy format (version 2) for μ of `policy` and `normalizer`
/// (nullptr: identity, mean 0, invStd 1, clip = FLT_MAX). Values are rounded to float32.
/// @param trainingIteration  PPO iterations done when the policy was written (≥ 0), or -1 when
///                           it has no training history (a test's or a hand-made policy).
template <class Scalar>
std::string encodeExportedPolicy(const GaussianPolicy<Scalar>& policy,
                                 const RunningNormalizer* normalizer,
                                 std::int64_t trainingIteration = -1);

/// encodeExportedPolicy() written atomically to `path`.
template <class Scalar>
void writeExportedPolicy(const GaussianPolicy<Scalar>& policy, const RunningNormalizer* normalizer,
                         const std::filesystem::path& path, std::int64_t trainingIteration = -1);

}  // namespace exoguard::learning
