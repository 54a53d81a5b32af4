// A trained walking policy directory, DIR/policy.exgp and DIR/train_config.toml: the one loader
// every command, experiment and data set uses.
#pragma once

#include <optional>
#include <string>

#include "rl/exported_policy.h"
#include "tasks/walk/walk_task.h"

namespace exoguard::learning {

struct WalkerPolicy {
    std::string dir;
    ExportedPolicy policy;
    /// The task the policy acts in: [env] of its train_config.toml with the config's [schedule]
    /// (servo gains, pose kernel, target lead) read at the iteration the policy was written.
    WalkTaskConfig task;
    /// That iteration; -1 when the config has no [schedule]. A policy file that does not say its
    /// iteration (version 1) is read at the schedule's end, where a finished run's walker is.
    long long schedule_iteration = -1;
};

/// @param profile  the person to run the walker on instead of the one it was trained on (its
///                 [env] human_profile), e.g. a young walker on the older person.
/// @throws InputError naming @p dir and the file that is missing or wrong.
WalkerPolicy loadWalkerPolicy(const std::string& dir, std::optional<model::HumanProfile> profile = std::nullopt);

}  // namespace exoguard::learning
