// Loading a trained walking policy directory (policy.exgp + train_config.toml) for the commands.
#pragma once

#include <string>

#include "learning/exported_policy.h"
#include "learning/walk_task.h"

namespace exoguard::cli {

struct WalkingPolicy {
    learning::ExportedPolicy policy;
    learning::WalkTaskConfig task;
};

/// @throws InputError naming `dir` and what is wrong with its files.
WalkingPolicy loadWalkingPolicy(const std::string& dir);

/// The shipped walking policy, trained/walk under the data root, if one is there (its policy.exgp
/// exists), else "": the default walker of simulate, validate, evaluate, dataset and stability.
std::string shippedWalkingPolicy();

}  // namespace exoguard::cli
