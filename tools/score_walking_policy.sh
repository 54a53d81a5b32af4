#!/usr/bin/env bash
# Measures a walking policy directory against issue 5's checks with the commands a user runs, and
# writes the scores into it: simulate_60s.json, evaluate_walk_200_seed1.json,
# validate_trials4_summary.json, and "scores", "score_commands", "scoring_wall_time_s" and
# "scored_at_commit" of its metadata.json (other keys are kept; the file is created if missing).
#   tools/score_walking_policy.sh POLICY_DIR [EXOGUARD]
# EXOGUARD defaults to build/cli/exoguard. Used by tools/ship_walking_policy.sh, and alone to
# re-score a shipped policy after a change to the measuring code.
set -euo pipefail
dir=$1; exe=${2:-build/cli/exoguard}
[ -f "$dir/policy.exgp" ] || { echo "score_walking_policy: $dir/policy.exgp: no such file" >&2; exit 2; }
work=$(mktemp -d "$dir/.score.XXXXXX")
trap 'rm -rf "$work"' EXIT
t0=$(date +%s)
"$exe" simulate --policy "$dir" --duration 60 --json > "$work/simulate_60s.json"
"$exe" evaluate walk --policy "$dir" --pushes 200 --seed 1 --json > "$work/evaluate_walk_200_seed1.json"
set +e
"$exe" validate --policy "$dir" --trials 4 --suite gait_cycle --suite joint_angles --suite hip_loop \
  --suite foot_placement --no-figures --out "$work/validate_trials4" > "$work/validate_trials4.log" 2>&1
rc=$?
set -e
[ $rc -le 1 ] || { cat "$work/validate_trials4.log"; exit 1; }
cp "$work/validate_trials4/trials_summary.json" "$work/validate_trials4_summary.json"
python3 - "$dir" "$work" "$(git rev-parse HEAD)" "$(( $(date +%s) - t0 ))" <<'PY'
import json, os, sys
dir, work, commit, score_s = sys.argv[1:5]
path = os.path.join(dir, "metadata.json")
meta = json.load(open(path)) if os.path.exists(path) else {}
sim = json.load(open(os.path.join(work, "simulate_60s.json")))
push = json.load(open(os.path.join(work, "evaluate_walk_200_seed1.json")))
val = json.load(open(os.path.join(work, "validate_trials4_summary.json")))
n = val["num_trials"]
checks = val["checks"]
meta["scores"] = {
    "simulate_60s": {k: sim.get(k) for k in ("exo", "fell", "fall_time_s", "gait")},
    "evaluate_walk_200_seed1": {k: push.get(k) for k in ("survival_rate", "survival_rate_by_magnitude")},
    "validate_trials4": {
        "checks": len(checks),
        "checks_passed_per_trial": sum(c["trials_passed"] for c in checks) / n,
        "failing_in_some_trial": [c["name"] for c in checks if c["trials_passed"] < n],
    },
}
meta["score_commands"] = [
    "exoguard simulate --policy DIR --duration 60 --json",
    "exoguard evaluate walk --policy DIR --pushes 200 --seed 1 --json",
    "exoguard validate --policy DIR --trials 4 --suite gait_cycle --suite joint_angles --suite hip_loop --suite foot_placement --no-figures",
]
meta["scoring_wall_time_s"] = int(score_s)
meta["scored_at_commit"] = commit
tmp = path + ".tmp"
json.dump(meta, open(tmp, "w"), indent=2)
os.replace(tmp, path)
print(json.dumps(meta["scores"], indent=2))
PY
for f in simulate_60s.json evaluate_walk_200_seed1.json validate_trials4_summary.json; do mv "$work/$f" "$dir/$f"; done
