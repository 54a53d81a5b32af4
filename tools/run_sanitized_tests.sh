#!/usr/bin/env bash
# The sanitizer stage of the test command: builds the project, its C++ tests and the fuzz targets
# with clang, AddressSanitizer and UndefinedBehaviorSanitizer in build-sanitize/ (one compile for
# both), runs the unit-labelled tests there, then each fuzz target for SECONDS (default 60), two at
# a time. Any sanitizer report fails the test it happens in.
#   bash tools/run_sanitized_tests.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
# -O1: the sanitizers' usual level, and the compile is the larger part of this stage's time.
CC=clang CXX=clang++ cmake -S . -B build-sanitize -DEXOGUARD_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -DEXOGUARD_FUZZ_SECONDS="$seconds" > /dev/null
cmake --build build-sanitize -j2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# The first report ends the process (the test fails); leaks are reported, except those of the
# uninstrumented libraries named in tools/lsan_suppressions.txt.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1
export LSAN_OPTIONS=suppressions=$PWD/tools/lsan_suppressions.txt:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# Two unit tests are left to the optimised build: under the sanitizers they take 20-40x as long
# (experiments_stability_experiment over 600 s, cli_scale_winter_table_a1 455 s, against 10-12 s),
# which is more than the rest of the unit tests together; their code is run by the others too.
ctest --test-dir build-sanitize -L unit -E '^(experiments_stability_experiment|cli_scale_winter_table_a1)$' \
  --output-on-failure -j2
ctest --test-dir build-sanitize -L fuzz --output-on-failure -j2
bash tools/print_fuzz_executions.sh build-sanitize
