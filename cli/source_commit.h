// The git commit of the source tree the data files come from, for artifact metadata.
#pragma once

#include <string>

namespace exoguard::cli {

/// `git rev-parse HEAD` of dataRoot(); "unknown" outside a git checkout.
std::string sourceCommit();

}  // namespace exoguard::cli
