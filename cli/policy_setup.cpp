#include "cli/policy_setup.h"

#include <filesystem>

#include "config/data_paths.h"

namespace exoguard::cli {

std::string shippedWalkingPolicy() {
    const std::string shipped = dataPath("trained/walk");
    return std::filesystem::exists(shipped + "/policy.exgp") ? shipped : "";
}

}  // namespace exoguard::cli
