// A fall data set (tasks/falls/fall_dataset.h readFallDataset; train predictor --data, evaluate
// predictor, and a resumed dataset falls --out).
#include "tasks/falls/fall_dataset.h"
#include "tests/fuzz/fuzz_file_input.h"
#include "tests/fuzz/fuzz_target.h"

void fuzzOne(const std::string& bytes) {
    (void)exoguard::learning::readFallDataset(writeFuzzFile(bytes, "falls.csv"));
}
