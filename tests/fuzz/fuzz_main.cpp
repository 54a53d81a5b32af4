// libFuzzer's entry point for every target: the bytes as a string, documented errors swallowed.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        fuzzOne(std::string(reinterpret_cast<const char*>(data), size));
    } catch (const std::runtime_error&) {
        // bad input, reported as the parser documents: the expected outcome
    }
    return 0;
}
