// Writing a trained policy in the deployment format of exported_policy.h.
#pragma once

#include "rl/gaussian_policy.h"
#include "rl/running_normalizer.h"

#include <filesystem>
#include <string>

namespace exoguard::learning {

/// Bytes of the ExportedPolicy format (version 1) for μ of `policy` and `normalizer`
/// (nullptr: identity, mean 0, invStd 1, clip = FLT_MAX). Values are rounded to float32.
template <class Scalar>
std::string encodeExportedPolicy(const GaussianPolicy<Scalar>& policy,
                                 const RunningNormalizer* normalizer);

/// encodeExportedPolicy() written atomically to `path`.
template <class Scalar>
void writeExportedPolicy(const GaussianPolicy<Scalar>& policy, const RunningNormalizer* normalizer,
                         const std::filesystem::path& path);

}  // namespace exoguard::learning
