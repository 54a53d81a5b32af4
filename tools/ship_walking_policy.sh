#!/usr/bin/env bash
# Ships a walking policy snapshot as trained/walk/ and measures it against issue 5's checks with
# the commands a user runs, so every number in its metadata.json comes from exoguard itself:
#   tools/ship_walking_policy.sh SNAPSHOT_DIR RUN_DIR ITERATION "training command" [EXOGUARD]
# SNAPSHOT_DIR holds policy.exgp and train_config.toml (exported at ITERATION of the run whose
# log.csv is in RUN_DIR); EXOGUARD defaults to build/cli/exoguard.
set -euo pipefail
snap=$1; run=$2; iter=$3; cmd=$4; exe=${5:-build/cli/exoguard}
dest=trained/walk
tmp=$(mktemp -d trained/.walk.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cp "$snap/policy.exgp" "$snap/train_config.toml" "$tmp/"
t0=$(date +%s)
"$exe" simulate --policy "$tmp" --duration 60 --json > "$tmp/simulate_60s.json"
"$exe" evaluate walk --policy "$tmp" --pushes 200 --seed 1 --json > "$tmp/evaluate_walk_200_seed1.json"
set +e
"$exe" validate --policy "$tmp" --trials 4 --suite gait_cycle --suite joint_angles --suite hip_loop \
  --suite foot_placement --no-figures --out "$tmp/validate_trials4" > "$tmp/validate_trials4.log" 2>&1
rc=$?
set -e
[ $rc -le 1 ] || { cat "$tmp/validate_trials4.log"; exit 1; }
cp "$tmp/validate_trials4/trials_summary.json" "$tmp/validate_trials4_summary.json"
rm -rf "$tmp/validate_trials4"
python3 - "$tmp" "$run" "$iter" "$cmd" "$(git rev-parse HEAD)" "$(( $(date +%s) - t0 ))" <<'PY'
import csv, json, os, sys, datetime
tmp, run, it, cmd, commit, score_s = sys.argv[1:7]
it = int(it)
row = None
with open(os.path.join(run, "log.csv")) as f:
    for r in csv.DictReader(f):
        if int(r["iteration"]) == it:
            row = r
if row is None:
    sys.exit(f"{run}/log.csv: no row for iteration {it}")
sim = json.load(open(os.path.join(tmp, "simulate_60s.json")))
push = json.load(open(os.path.join(tmp, "evaluate_walk_200_seed1.json")))
val = json.load(open(os.path.join(tmp, "validate_trials4_summary.json")))
n = val["num_trials"]
checks = val["checks"]
meta = {
    "what": "the shipped human walking policy (issue 5): MLP 2x128 on the 53-D state, PD target offsets on the 23 actuated joints",
    "training_command": cmd,
    "iteration": it,
    "samples": int(row["samples"]),
    "training_wall_time_s": float(row["wall_time_s"]),
    "training_wall_time_note": "summed over the whole lineage of resumed runs, from iteration 0",
    "seed": 1,
    "commit_at_shipping": commit,
    "shipped_utc": datetime.datetime.utcnow().isoformat(timespec="seconds") + "Z",
    "train_config": "train_config.toml ([env] exo: the exo it walks wearing)",
    "scores": {
        "simulate_60s": {k: sim.get(k) for k in ("exo", "fell", "fall_time_s", "gait")},
        "evaluate_walk_200_seed1": {k: push.get(k) for k in ("survival_rate", "survival_rate_by_magnitude")},
        "validate_trials4": {
            "checks": len(checks),
            "checks_passed_per_trial": sum(c["trials_passed"] for c in checks) / n,
            "failing_in_some_trial": [c["name"] for c in checks if c["trials_passed"] < n],
        },
    },
    "score_commands": [
        "exoguard simulate --policy trained/walk --duration 60 --json",
        "exoguard evaluate walk --policy trained/walk --pushes 200 --seed 1 --json",
        "exoguard validate --policy trained/walk --trials 4 --suite gait_cycle --suite joint_angles --suite hip_loop --suite foot_placement --no-figures",
    ],
    "scoring_wall_time_s": int(score_s),
}
json.dump(meta, open(os.path.join(tmp, "metadata.json"), "w"), indent=2)
print(json.dumps(meta["scores"], indent=2))
PY
rm -f "$tmp/validate_trials4.log"
rm -rf "$dest.old"
[ -d "$dest" ] && mv "$dest" "$dest.old"
mv "$tmp" "$dest"
trap - EXIT
rm -rf "$dest.old"
echo "shipped $snap as $dest"
