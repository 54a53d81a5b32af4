// A human model description TOML (model/model_description.h loadHumanDescription, exoguard model
// --model FILE and exoguard scale's output): every number must be finite and in range, or an InputError.
#include "model/model_description.h"
#include "tests/fuzz/fuzz_file_input.h"
#include "tests/fuzz/fuzz_target.h"

void fuzzOne(const std::string& bytes) {
    (void)exoguard::model::loadHumanDescription(writeFuzzFile(bytes, "human.toml"));
}
