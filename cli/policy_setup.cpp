#include "cli/policy_setup.h"

#include "validation/stability_experiment.h"

namespace exoguard::cli {

WalkingPolicy loadWalkingPolicy(const std::string& dir) {
    validation::WalkerPolicy w = validation::loadWalkerPolicy(dir);
    return {std::move(w.policy), std::move(w.task)};
}

}  // namespace exoguard::cli
