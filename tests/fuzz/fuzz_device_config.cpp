// A recovery device's device.toml, or a recovery training config's [env] (tasks/recovery/recovery_task.h
// loadRecoveryTaskConfig; simulate --device, train recovery --config).
#include "tasks/recovery/recovery_task.h"
#include "tests/fuzz/fuzz_file_input.h"
#include "tests/fuzz/fuzz_target.h"

void fuzzOne(const std::string& bytes) {
    (void)exoguard::learning::loadRecoveryTaskConfig(writeFuzzFile(bytes, "device.toml"));
}
