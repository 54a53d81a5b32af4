#!/usr/bin/env bash
# Copies a training run's resumable state and its record into the repository (trained/NAME/) with
# metadata, so that a run that outlives a session can be resumed from the committed files:
#   studies/snapshot_training.sh RUN_DIR trained/NAME "the command that runs it"
set -euo pipefail
run=$1; dest=$2; cmd=$3
mkdir -p "$dest"
for f in checkpoint.bin config.toml train_config.toml log.csv learning_curve.png learning_curve.svg policy.exgp summary.json curriculum.csv; do
  [ -f "$run/$f" ] && cp "$run/$f" "$dest/$f.tmp" && mv "$dest/$f.tmp" "$dest/$f"
done
last=$(tail -1 "$run/log.csv")
python3 - "$dest" "$cmd" "$last" "$(git rev-parse HEAD)" <<'PY'
import json, sys, datetime
dest, cmd, last, commit = sys.argv[1:5]
cols = "iteration,samples,mean_return,mean_episode_length,episodes,policy_loss,value_loss,entropy,approx_kl,clip_fraction,grad_norm,learning_rate,rollout_time_s,update_time_s,wall_time_s".split(",")
row = dict(zip(cols, last.split(",")))
meta = {
  "status": "in progress: resume with --resume --out " + dest,
  "command": cmd,
  "commit_at_snapshot": commit,
  "snapshot_utc": datetime.datetime.utcnow().isoformat(timespec="seconds") + "Z",
  "iterations": int(row["iteration"]), "samples": int(row["samples"]),
  "last_mean_return": float(row["mean_return"]), "last_mean_episode_length_steps": float(row["mean_episode_length"]),
  "wall_time_s": float(row["wall_time_s"]),
  "config": "train_config.toml (the run's whole config; config.toml is its PPO part as parsed)",
}
import re, os
cfg = open(os.path.join(dest, "config.toml")).read() if os.path.exists(os.path.join(dest, "config.toml")) else ""
m = re.search(r"^seed\s*=\s*(\d+)", cfg, re.M)
meta["seed"] = int(m.group(1)) if m else None
json.dump(meta, open(dest + "/metadata.json", "w"), indent=2)
print(json.dumps(meta, indent=2))
PY
