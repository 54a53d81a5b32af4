// A model config TOML (model/model_config.h readModelConfigFile, --model-config FILE).
#include "model/model_config.h"
#include "tests/fuzz/fuzz_file_input.h"
#include "tests/fuzz/fuzz_target.h"

void fuzzOne(const std::string& bytes) {
    exoguard::model::ModelConfig c;
    exoguard::model::readModelConfigFile(writeFuzzFile(bytes, "model_config.toml"), c);
}
