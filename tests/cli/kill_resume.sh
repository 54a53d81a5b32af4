#!/bin/bash
# Kill-and-resume is bit-identical (the README's promise for `exoguard train`): a run killed with
# SIGKILL at each of several iterations and resumed ends with the unbroken run's policy.exgp, the
# same log (every column but the times) and, for the walker, the same curriculum.csv.
#   kill_resume.sh RANKS MPIEXEC EXOGUARD KILL_AT... -- TRAIN_ARGS...
# RANKS 1 runs EXOGUARD directly; RANKS > 1 under MPIEXEC. Each kill lands after the log has the
# row of KILL_AT (or later): the run resumes from its last checkpoint, wherever that is, so every
# KILL_AT must come after the first checkpoint. KILL_AT `random:N:LO:HI` draws N distinct
# iterations in [LO, HI] (printed, so a failure can be rerun with them).
set -u
ranks=$1 mpiexec=$2 exe=$3
shift 3
kills=()
while test "$1" != "--"; do
    if [[ $1 == random:* ]]; then
        IFS=: read -r _ n lo hi <<< "$1"
        kills+=($(shuf -i "$lo-$hi" -n "$n" | sort -n))
    else
        kills+=("$1")
    fi
    shift
done
shift
echo "kill points: ${kills[*]}"
run() {  # run OUT [--resume]: one training run
    local out=$1; shift
    if test "$ranks" -gt 1; then
        "$mpiexec" --allow-run-as-root --oversubscribe -n "$ranks" "$exe" train "${TRAIN[@]}" --out "$out" "$@"
    else
        "$exe" train "${TRAIN[@]}" --out "$out" "$@"
    fi
}
TRAIN=("$@")
# The times (rollout, update, wall) differ between any two runs; everything else must not.
same_log() { diff <(cut -d, -f1-12 "$1") <(cut -d, -f1-12 "$2"); }
# The killed run's folder has a name of its own, so that the kill reaches its processes (every rank)
# and nothing else.
killed=killed_$$
rm -rf straight "$killed"
run straight > straight.txt 2>&1 || { cat straight.txt; echo "the unbroken run failed"; exit 1; }
for k in "${kills[@]}"; do
    rm -rf "$killed"
    run "$killed" > killed.txt 2>&1 &
    pid=$!
    for _ in $(seq 60000); do
        grep -q "^$k," "$killed/log.csv" 2>/dev/null && break
        kill -0 $pid 2>/dev/null || break
        sleep 0.001
    done
    pkill -9 -f -- "--out $killed( |$)"
    wait $pid 2>/dev/null
    at=$(tail -1 "$killed"/log.csv 2>/dev/null | cut -d, -f1)
    if test -z "$at" || test "$at" -lt "$k"; then cat killed.txt; echo "the run ended before iteration $k"; exit 1; fi
    if cmp -s straight/policy.exgp "$killed"/policy.exgp && same_log straight/log.csv "$killed"/log.csv > /dev/null; then
        echo "killed at iteration $at: the run had finished (the kill came too late to test anything)"
        exit 1
    fi
    run "$killed" --resume > resumed.txt 2>&1 || { cat resumed.txt; echo "resume after a kill at $at failed"; exit 1; }
    cmp straight/policy.exgp "$killed"/policy.exgp || { echo "killed at $at: policy.exgp differs"; exit 1; }
    same_log straight/log.csv "$killed"/log.csv || { echo "killed at $at: log.csv differs"; exit 1; }
    if test -e straight/curriculum.csv; then
        diff straight/curriculum.csv "$killed"/curriculum.csv || { echo "killed at $at: curriculum.csv differs"; exit 1; }
    fi
    echo "killed at iteration $at, resumed: bit-identical"
done
