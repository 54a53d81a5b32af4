// validation/thresholds.toml (validation/thresholds.h).
#include "tests/fuzz/fuzz_target.h"
#include "validation/thresholds.h"

void fuzzOne(const std::string& bytes) {
    (void)exoguard::validation::Thresholds::parse(bytes, "fuzz.toml");
}
