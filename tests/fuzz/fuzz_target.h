// One libFuzzer target per parser (tests/fuzz/README.md). Each defines fuzzOne(), which feeds the
// fuzzer's bytes to one parser; fuzz_main.cpp calls it. The errors a parser documents for bad
// input (InputError, std::runtime_error) are the expected outcome; anything else (a crash, another
// exception, a sanitizer report) is a finding.
#pragma once

#include <string>

void fuzzOne(const std::string& bytes);
