// checkpoint.bin (rl/checkpoint.h).
#include "rl/checkpoint.h"
#include "tests/fuzz/fuzz_target.h"

void fuzzOne(const std::string& bytes) {
    (void)exoguard::learning::decodeCheckpoint(bytes, "fuzz.bin");
}
