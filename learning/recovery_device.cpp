#include "learning/recovery_device.h"

#include <filesystem>

#include <fmt/format.h>

#include "model/input_error.h"

namespace exoguard::learning {

RecoveryDevice loadRecoveryDevice(const std::string& dir) {
    RecoveryDevice d;
    if (!std::filesystem::is_directory(dir))
        throw InputError(fmt::format("--device {}: not a directory (expected a `train recovery --out` directory)", dir));
    const std::string cfg = recoveryDeviceConfigPath(dir);
    if (!std::filesystem::exists(cfg))
        throw InputError(fmt::format("--device {}: {} is missing (written by exoguard train recovery)", dir, cfg));
    d.config = loadRecoveryTaskConfig(cfg);
    try {
        d.policy = ExportedPolicy::load(dir + "/policy.exgp");
    } catch (const std::runtime_error& e) {
        throw InputError(fmt::format("--device {}: {}", dir, e.what()));
    }
    if (d.policy.getObservationSize() != d.config.getObservationSize() ||
        d.policy.getActionSize() != d.config.getActionSize())
        throw InputError(fmt::format("--device {}: policy.exgp has {} inputs and {} outputs, device.toml (sensors {}, "
                                     "actuation {}) needs {} and {}",
                                     dir, d.policy.getObservationSize(), d.policy.getActionSize(), d.config.sensors,
                                     d.config.actuation, d.config.getObservationSize(), d.config.getActionSize()));
    if (d.config.gate == GateMode::kPredictor)
        throw InputError(fmt::format("--device {}: gate = \"predictor\" needs the fall predictor of issue 7, which "
                                     "this build does not have yet",
                                     dir));
    return d;
}

}  // namespace exoguard::learning
