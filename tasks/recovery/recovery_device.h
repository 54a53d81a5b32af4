// A trained recovery device on disk: what `exoguard train recovery --out DIR` writes and
// `exoguard simulate --device DIR` reads.
//
//   DIR/policy.exgp    the recovery policy (exported_policy.h)
//   DIR/device.toml    [env] of the task as trained: sensors, actuation, gate, thresholds, rates
//   DIR/predictor/     a copy of the fall predictor directory (gate = "predictor" only)
#pragma once

#include <memory>
#include <string>

#include "rl/exported_policy.h"
#include "tasks/recovery/recovery_task.h"

namespace exoguard::learning {

struct RecoveryDevice {
    ExportedPolicy policy;
    RecoveryTaskConfig config;
    FallProbabilityFunction predictor;  ///< empty for gate = "always"
};

/// The device file names inside DIR.
inline std::string recoveryDeviceConfigPath(const std::string& dir) { return dir + "/device.toml"; }
inline std::string recoveryDevicePredictorDir(const std::string& dir) { return dir + "/predictor"; }

/// The fall predictor of `dir` (issue 7: learning/fall_predictor.h, `exoguard train predictor`) as
/// the gate's probability function (it owns the loaded predictor; thread-safe as the predictor).
/// @throws InputError naming `dir` if it cannot be read or was trained on other sensors than
/// `sensors` (the gate and the policy see the same features).
FallProbabilityFunction loadFallProbabilityFunction(const std::string& dir, model::SensorSet sensors);

/// @throws InputError naming DIR and the file that is missing or wrong.
RecoveryDevice loadRecoveryDevice(const std::string& dir);

}  // namespace exoguard::learning
