#include "config/data_paths.h"

#include <cstdlib>

namespace exoguard {

std::string dataRoot() {
    if (const char* env = std::getenv("EXOGUARD_DATA_DIR"); env && *env) return env;
    return EXOGUARD_SOURCE_DIR;
}

std::string dataPath(const std::string& relative) { return dataRoot() + "/" + relative; }

}  // namespace exoguard
