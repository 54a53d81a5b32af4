#include "cli/policy_setup.h"

#include <fmt/format.h>

#include "model/input_error.h"

namespace exoguard::cli {

WalkingPolicy loadWalkingPolicy(const std::string& dir) {
    WalkingPolicy w;
    try {
        w.policy = learning::ExportedPolicy::load(dir + "/policy.exgp");
    } catch (const std::runtime_error& e) {
        throw InputError(fmt::format("--policy {}: {}", dir, e.what()));
    }
    w.task = learning::loadWalkTaskConfig(dir + "/train_config.toml");
    return w;
}

}  // namespace exoguard::cli
