#!/usr/bin/env bash
# Prints each fuzz target's executions from the last ctest run in BUILD_DIR (its LastTest.log).
# A summary only: it never fails the run that calls it.
#   bash tools/print_fuzz_executions.sh BUILD_DIR
log="${1:?usage: print_fuzz_executions.sh BUILD_DIR}/Testing/Temporary/LastTest.log"
grep -E "^[0-9]+/[0-9]+ Testing: |stat::number_of_executed_units" "$log" | paste - - | \
  sed -E 's/^[0-9]+\/[0-9]+ Testing: ([a-z_]+).*stat::number_of_executed_units: *([0-9]+)/\1: \2 executions/' || true
