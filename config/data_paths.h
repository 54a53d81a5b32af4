// Where ExoGuard finds its shipped data (model descriptions, reference data, trained policies).
#pragma once

#include <string>

namespace exoguard {

/// The data root: $EXOGUARD_DATA_DIR if set, else the source tree the binary was built from.
std::string dataRoot();
/// dataRoot() + "/" + relative.
std::string dataPath(const std::string& relative);

}  // namespace exoguard
