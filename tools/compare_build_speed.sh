#!/bin/bash
# Speed of two ExoGuard builds on the same host, interleaved so that a change in the host's speed
# (it moves by up to a third here) falls on both: two rounds of the peer benchmark, a 60 s walk
# and `exoguard bench`, each build in turn, then one stability region each.
#
#   tools/compare_build_speed.sh BASE_BUILD_DIR NEW_BUILD_DIR OUT_DIR
#
# Each build directory must hold cli/exoguard and bench/exoguard_peer_bench (configure with
# DART and MuJoCo installed; see bench/README.md). Run from the source tree, on an idle machine.
# Writes OUT_DIR/{peer,sim60,bench}_{base,new}_{1,2}.json, region_{base,new}.json and the wall
# times (*.time), then prints a summary. bench/README.md, "The lean step", came from this.
set -euo pipefail
if [ $# -ne 3 ]; then
    echo "usage: $0 BASE_BUILD_DIR NEW_BUILD_DIR OUT_DIR" >&2
    exit 2
fi
BASE=$1 NEW=$2 OUT=$3
for d in "$BASE" "$NEW"; do
    for exe in cli/exoguard bench/exoguard_peer_bench; do
        if [ ! -x "$d/$exe" ]; then
            echo "$0: $d/$exe is missing or not executable" >&2
            exit 2
        fi
    done
done
mkdir -p "$OUT"
for r in 1 2; do
    for who in base new; do
        if [ "$who" = base ]; then D=$BASE; else D=$NEW; fi
        "$D/bench/exoguard_peer_bench" --json --rounds 5 > "$OUT/peer_${who}_$r.json"
        { time "$D/cli/exoguard" simulate --duration 60 --json > "$OUT/sim60_${who}_$r.json"; } 2> "$OUT/sim60_${who}_$r.time"
        "$D/cli/exoguard" bench --seconds 4 --json > "$OUT/bench_${who}_$r.json"
        echo "round $r, $who: done $(date +%T)" >&2
    done
done
for who in new base; do
    if [ "$who" = base ]; then D=$BASE; else D=$NEW; fi
    { time "$D/cli/exoguard" stability --json > "$OUT/region_$who.json"; } 2> "$OUT/region_$who.time"
done
python3 - "$OUT" <<'PY'
import json, sys, re
out = sys.argv[1]
def j(name): return json.load(open(f"{out}/{name}.json"))
def wall(name):
    m = re.search(r"real\s+(\d+)m([\d.]+)s", open(f"{out}/{name}.time").read())
    return 60 * int(m.group(1)) + float(m.group(2))
rows = [("peer: human + exo steps/s", lambda w, r: j(f"peer_{w}_{r}")["exoguard_human_exo_steps_per_s"]),
        ("peer: human steps/s", lambda w, r: j(f"peer_{w}_{r}")["exoguard_human_steps_per_s"]),
        ("peer: ratio_vs_dart", lambda w, r: j(f"peer_{w}_{r}")["ratio_vs_dart"]),
        ("peer: ratio_vs_mujoco", lambda w, r: j(f"peer_{w}_{r}")["ratio_vs_mujoco"]),
        ("simulate 60 s: wall s", lambda w, r: wall(f"sim60_{w}_{r}")),
        ("bench: walk_env_control_steps_per_s", lambda w, r: j(f"bench_{w}_{r}")["walk_env_control_steps_per_s"])]
for label, get in rows:
    print(f"{label:40s} base {get('base', 1):10.3f} / {get('base', 2):10.3f}   new {get('new', 1):10.3f} / {get('new', 2):10.3f}")
for w in ("base", "new"):
    d = j(f"region_{w}")
    print(f"stability region, {w}: {wall('region_' + w):.1f} s, area {d['area_N2']:.6e} N^2, {d['evaluations']} simulations")
PY
