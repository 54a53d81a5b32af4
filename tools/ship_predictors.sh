#!/usr/bin/env bash
# Trains the three shipped fall predictors (issue 7) on the committed fall dataset and scores each
# with the command a user runs, so every number in trained/predictor-*/evaluate.json comes from
# exoguard itself:
#   tools/ship_predictors.sh [EXOGUARD=build/cli/exoguard] [MAX_TRAIN=0] [SETS="imu+encoder encoder imu"] [DATA_DIR=trained/fall-data]
# DATA_DIR holds the dataset's parts (tools/pack_fall_data.sh); they are joined into
# DATA_DIR/falls_seed1.csv (not committed). Two predictors train at a time (one libsvm fit per core).
set -euo pipefail
exe=${1:-build/cli/exoguard}
max_train=${2:-0}
sets=${3:-"imu+encoder encoder imu"}
data_dir=${4:-trained/fall-data}
compgen -G "$data_dir/part*.csv.gz" > /dev/null || { echo "ship_predictors: $data_dir: no part*.csv.gz (tools/pack_fall_data.sh)" >&2; exit 2; }
data=$data_dir/falls_seed1.csv
zcat "$data_dir"/part*.csv.gz > "$data.tmp"
mv "$data.tmp" "$data"
ship() {
    local set=$1 dest=trained/predictor-$1
    local tmp
    tmp=$(mktemp -d "trained/.predictor-$set.XXXXXX")
    "$exe" train predictor --sensors "$set" --data "$data" --out "$tmp" --max-train "$max_train" > "$tmp/train.log"
    # The evaluation reads the directory it is given; it is renamed afterwards.
    "$exe" evaluate predictor "$tmp" --json > "$tmp/evaluate.json.tmp"
    python3 - "$tmp" "$dest" <<'PY'
import json, sys
tmp, dest = sys.argv[1:3]
j = json.load(open(f"{tmp}/evaluate.json.tmp"))
j["predictor"] = dest
json.dump(j, open(f"{tmp}/evaluate.json", "w"), indent=2)
open(f"{tmp}/evaluate.json", "a").write("\n")
m = json.load(open(f"{tmp}/metadata.json"))
m["shipped_by"] = ("tools/ship_predictors.sh: trained and evaluated in a temporary directory under trained/ "
                   f"(the --out of \"command\"), then renamed to {dest}")
json.dump(m, open(f"{tmp}/metadata.json", "w"), indent=2)
open(f"{tmp}/metadata.json", "a").write("\n")
PY
    rm "$tmp/evaluate.json.tmp"
    rm -rf "$dest"
    mv "$tmp" "$dest"
    echo "shipped $dest"
}
pids=()
for set in $sets; do
    ship "$set" &
    pids+=($!)
    if ((${#pids[@]} == 2)); then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p"; done
