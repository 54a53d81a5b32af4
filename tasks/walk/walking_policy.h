// A trained walking policy directory, DIR/policy.exgp and DIR/train_config.toml: the one loader
// every command, experiment and data set uses.
#pragma once

#include <string>

#include "rl/exported_policy.h"
#include "tasks/walk/walk_task.h"

namespace exoguard::learning {

struct WalkerPolicy {
    std::string dir;
    ExportedPolicy policy;
    WalkTaskConfig task;
};

/// @throws InputError naming @p dir and the file that is missing or wrong.
WalkerPolicy loadWalkerPolicy(const std::string& dir);

}  // namespace exoguard::learning
