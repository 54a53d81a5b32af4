#include "tasks/walk/walking_policy.h"

#include <stdexcept>

#include <fmt/format.h>

#include "config/input_error.h"

namespace exoguard::learning {

WalkerPolicy loadWalkerPolicy(const std::string& dir, std::optional<model::HumanProfile> profile) {
    WalkerPolicy w;
    w.dir = dir;
    try {
        w.policy = ExportedPolicy::load(dir + "/policy.exgp");
    } catch (const std::runtime_error& e) {
        throw InputError(fmt::format("--policy {}: {}", dir, e.what()));
    }
    w.task = loadTrainedWalkTaskConfig(dir + "/train_config.toml");
    if (profile) w.task.human_profile = *profile;
    return w;
}

}  // namespace exoguard::learning
