#!/usr/bin/env bash
# Builds ExoGuard and runs the whole test suite (unit, regression, validation labels).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --test-dir build --output-on-failure -j2
# The unit tests under ASan and UBSan, then the parsers under libFuzzer, 60 s each
# (tests/fuzz/README.md).
bash tools/run_sanitized_tests.sh 60
