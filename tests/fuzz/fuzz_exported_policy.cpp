// policy.exgp (rl/exported_policy.h): parse, then act once on zeros.
#include <vector>

#include "rl/exported_policy.h"
#include "tests/fuzz/fuzz_target.h"

void fuzzOne(const std::string& bytes) {
    const auto p = exoguard::learning::ExportedPolicy::parse(bytes, "fuzz.exgp");
    std::vector<float> o(p.getObservationSize(), 0.0f), a(p.getActionSize());
    p.calcAction(o.data(), a.data());
}
