#!/usr/bin/env bash
# Ships a walking policy snapshot as trained/walk/ and measures it against issue 5's checks with
# the commands a user runs (tools/score_walking_policy.sh), so every number in its metadata.json
# comes from exoguard itself:
#   tools/ship_walking_policy.sh SNAPSHOT_DIR RUN_DIR ITERATION "training command" [EXOGUARD]
# SNAPSHOT_DIR holds policy.exgp and train_config.toml (exported at ITERATION of the run whose
# log.csv is in RUN_DIR); EXOGUARD defaults to build/cli/exoguard.
set -euo pipefail
snap=$1; run=$2; iter=$3; cmd=$4; exe=${5:-build/cli/exoguard}
dest=trained/walk
tmp=$(mktemp -d trained/.walk.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cp "$snap/policy.exgp" "$snap/train_config.toml" "$tmp/"
# The run's log must have the iteration before minutes of scoring are spent.
grep -q "^$iter," "$run/log.csv" || { echo "$run/log.csv: no row for iteration $iter" >&2; exit 2; }
"$(dirname "$0")/score_walking_policy.sh" "$tmp" "$exe" > /dev/null
python3 - "$tmp" "$run" "$iter" "$cmd" "$(git rev-parse HEAD)" <<'PY'
import csv, json, os, sys, datetime
tmp, run, it, cmd, commit = sys.argv[1:6]
it = int(it)
row = None
with open(os.path.join(run, "log.csv")) as f:
    for r in csv.DictReader(f):
        if int(r["iteration"]) == it:
            row = r
if row is None:
    sys.exit(f"{run}/log.csv: no row for iteration {it}")
scored = json.load(open(os.path.join(tmp, "metadata.json")))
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
}
meta.update(scored)
json.dump(meta, open(os.path.join(tmp, "metadata.json"), "w"), indent=2)
print(json.dumps(meta["scores"], indent=2))
PY
rm -rf "$dest.old"
[ -d "$dest" ] && mv "$dest" "$dest.old"
mv "$tmp" "$dest"
trap - EXIT
rm -rf "$dest.old"
echo "shipped $snap as $dest"
