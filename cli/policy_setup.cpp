#include "cli/policy_setup.h"

#include <filesystem>

#include "model/data_paths.h"

#include "validation/stability_experiment.h"

namespace exoguard::cli {

WalkingPolicy loadWalkingPolicy(const std::string& dir) {
    validation::WalkerPolicy w = validation::loadWalkerPolicy(dir);
    return {std::move(w.policy), std::move(w.task)};
}

std::string shippedWalkingPolicy() {
    const std::string shipped = dataPath("trained/walk");
    return std::filesystem::exists(shipped + "/policy.exgp") ? shipped : "";
}

}  // namespace exoguard::cli
