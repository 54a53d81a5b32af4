#include "tasks/recovery/recovery_device.h"

#include <filesystem>

#include <fmt/format.h>

#include "predictor/fall_predictor.h"
#include "config/input_error.h"
#include "config/strict_toml.h"

namespace exoguard::learning {

FallProbabilityFunction loadFallProbabilityFunction(const std::string& dir, model::SensorSet sensors) {
    auto predictor = std::make_shared<const FallPredictor>(FallPredictor::load(dir));
    if (predictor->sensors() != sensors)
        throw InputError(fmt::format("fall predictor {}: trained on sensors {}, but the device has {}", dir,
                                     model::toString(predictor->sensors()), model::toString(sensors)));
    return [predictor](const std::vector<double>& features) { return predictor->fallProbability(features); };
}

RecoveryDevice loadRecoveryDevice(const std::string& dir) {
    RecoveryDevice d;
    if (!std::filesystem::is_directory(dir))
        throw InputError(fmt::format("--device {}: not a directory (expected a `train recovery --out` directory)", dir));
    const std::string cfg = recoveryDeviceConfigPath(dir);
    if (!std::filesystem::exists(cfg))
        throw InputError(fmt::format("--device {}: {} is missing (written by exoguard train recovery)", dir, cfg));
    {
        // A device.toml as train recovery writes it names what the device is; an empty or truncated
        // one would otherwise read as the defaults and change the device without a word.
        const toml::table t = parseTomlFile(cfg);
        for (const char* key : {"sensors", "actuation", "torque_limit", "sensor_delay"})
            if (!t["env"][key])
                throw InputError(fmt::format("--device {}: {}: [env] {} is missing: expected the device.toml that "
                                             "exoguard train recovery wrote (empty or truncated?)",
                                             dir, cfg, key));
    }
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
    if (d.config.gate == GateMode::kPredictor) {
        const std::string p = recoveryDevicePredictorDir(dir);
        if (!std::filesystem::is_directory(p))
            throw InputError(fmt::format("--device {}: gate = \"predictor\" but {} is missing", dir, p));
        d.predictor = loadFallProbabilityFunction(p, d.config.getSensorSet());
    }
    return d;
}

}  // namespace exoguard::learning
