// The git commit the program was built from, for artifact metadata.
#pragma once

#include <string>

namespace exoguard::cli {

/// The commit of the source tree at build time (cmake/SourceCommit.cmake), with "-dirty" when its
/// tracked files differed from it; "unknown" when built outside a git checkout. It names the code
/// that ran: a copy of the program run later in a changed checkout still reports its own commit.
std::string sourceCommit();

}  // namespace exoguard::cli
