#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/, clang with ASan + UBSan) in build-fuzz/ and runs each
# for SECONDS (default 60) on a working copy of its seed corpus; prints each target's executions.
# Exits non-zero on the first finding (a crash, a leak, a sanitizer report): libFuzzer writes the
# input that caused it into build-fuzz/ and prints how to reproduce it.
#   bash tools/run_fuzzers.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DEXOGUARD_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DEXOGUARD_FUZZ_SECONDS="$seconds" > /dev/null
cmake --build build-fuzz -j2
ctest --test-dir build-fuzz -L fuzz --output-on-failure
bash tools/print_fuzz_executions.sh build-fuzz
