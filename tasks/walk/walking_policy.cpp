#include "tasks/walk/walking_policy.h"

#include <stdexcept>

#include <fmt/format.h>

#include "config/input_error.h"
#include "tasks/walk/walk_schedule.h"

namespace exoguard::learning {

WalkerPolicy loadWalkerPolicy(const std::string& dir, std::optional<model::HumanProfile> profile) {
    WalkerPolicy w;
    w.dir = dir;
    try {
        w.policy = ExportedPolicy::load(dir + "/policy.exgp");
    } catch (const std::runtime_error& e) {
        throw InputError(fmt::format("--policy {}: {}", dir, e.what()));
    }
    const std::string config = dir + "/train_config.toml";
    w.task = loadTrainedWalkTaskConfig(config);
    const WalkSchedule schedule = loadWalkSchedule(config);
    if (!schedule.empty()) {
        const std::int64_t written = w.policy.getTrainingIteration();
        w.schedule_iteration = written >= 0 ? written : schedule.endIteration();
        w.task = schedule.apply(w.task, w.schedule_iteration);
    }
    if (profile) w.task.human_profile = *profile;
    return w;
}

}  // namespace exoguard::learning
