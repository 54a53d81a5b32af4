#include "tasks/walk/walking_policy.h"

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "config/input_error.h"
#include "tasks/walk/walk_schedule.h"

namespace exoguard::learning {

WalkerPolicy loadWalkerPolicy(const std::string& dir, std::optional<model::HumanProfile> profile) {
    WalkerPolicy w;
    w.dir = dir;
    // Another kind of trained folder given where a walker was expected: say which it is.
    namespace fs = std::filesystem;
    if (fs::exists(fs::path(dir) / "device.toml"))
        throw InputError(fmt::format("--policy {}: a recovery device (it has device.toml), not a walking policy: pass it "
                                     "as --device, and a walker (e.g. trained/walk) as --policy",
                                     dir));
    if (fs::exists(fs::path(dir) / "model.svm"))
        throw InputError(fmt::format("--policy {}: a fall predictor (it has model.svm), not a walking policy: a walker "
                                     "is a folder with policy.exgp and train_config.toml (e.g. trained/walk)",
                                     dir));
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
