// A walking config's [env] (tasks/walk/walk_task.h loadWalkTaskConfig; train walk --config, a trained
// walker's train_config.toml).
#include "tasks/walk/walk_task.h"
#include "tests/fuzz/fuzz_file_input.h"
#include "tests/fuzz/fuzz_target.h"

void fuzzOne(const std::string& bytes) {
    (void)exoguard::learning::loadWalkTaskConfig(writeFuzzFile(bytes, "walk.toml"));
}
