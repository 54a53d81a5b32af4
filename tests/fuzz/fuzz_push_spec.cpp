// The --push string of simulate and evaluate (model/push.h parsePush).
#include "model/push.h"
#include "tests/fuzz/fuzz_target.h"

void fuzzOne(const std::string& bytes) { (void)exoguard::model::parsePush(bytes); }
