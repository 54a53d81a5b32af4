#!/usr/bin/env bash
# Ships a recovery device run as trained/recovery-SENSORS-ACTUATION/ and scores it against issue 8's
# checks with the commands a user runs, so every number in its metadata.json comes from exoguard:
#   tools/ship_recovery_device.sh RUN_DIR "training command" [EXOGUARD] [PUSHES]
# RUN_DIR is what `exoguard train recovery --out RUN_DIR` wrote (policy.exgp, device.toml, predictor/,
# log.csv, metadata.json); EXOGUARD defaults to build/cli/exoguard, PUSHES (paired trials) to 200.
# The paired trials run twice: on the walking policy's training pushes (issue 5's distribution) and
# on the device's own (push_* of its device.toml; near its boundary if it holds push_boundary_*).
set -euo pipefail
run=$1; cmd=$2; exe=${3:-build/cli/exoguard}; pushes=${4:-200}
sensors=$(sed -n 's/^sensors = "\(.*\)"$/\1/p' "$run/device.toml")
actuation=$(sed -n 's/^actuation = "\(.*\)"$/\1/p' "$run/device.toml")
[ -n "$sensors" ] && [ -n "$actuation" ] || { echo "$run/device.toml: no sensors or actuation" >&2; exit 2; }
# A number of device.toml, in 6 significant digits (0.04, not 0.040000000000000001).
key() { sed -n "s/^$1 = \(.*\)$/\1/p" "$run/device.toml" | awk '{print $1 + 0}'; }
own_pushes=(--push-min "$(key push_min)" --push-max "$(key push_max)" --direction-max "$(key push_direction_max)"
            --push-duration "$(key push_duration)")
dest=trained/recovery-$sensors-$actuation
tmp=$(mktemp -d "trained/.recovery.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
# A device trained near the walker's boundary (push_boundary_* in device.toml, which holds the
# boundary itself) is scored on the same pushes: the boundary is written back as a region's JSON.
if grep -q '^push_boundary_N = ' "$run/device.toml"; then
    python3 - "$run/device.toml" "$tmp/own_push_boundary.json" <<'PY'
import json, sys, tomllib
env = tomllib.load(open(sys.argv[1], "rb"))["env"]
rows = [{"direction_deg": d, "max_survived_N": n}
        for d, n in zip(env["push_boundary_directions_deg"], env["push_boundary_N"], strict=True)]
json.dump({"source": f"{sys.argv[1]}: push_boundary_directions_deg, push_boundary_N",
           "max_survived_N_by_direction": rows}, open(sys.argv[2], "w"), indent=1)
PY
    own_pushes+=(--push-boundary "$tmp/own_push_boundary.json" --boundary-scale-min "$(key push_boundary_scale_min)"
                 --boundary-scale-max "$(key push_boundary_scale_max)")
fi
cp "$run/policy.exgp" "$run/device.toml" "$run/train_config.toml" "$run/log.csv" "$tmp/"
cp "$run/metadata.json" "$tmp/training_metadata.json"
for f in learning_curve.png learning_curve.svg; do [ -f "$run/$f" ] && cp "$run/$f" "$tmp/"; done
[ -d "$run/predictor" ] && cp -r "$run/predictor" "$tmp/predictor"
t0=$(date +%s)
"$exe" evaluate walk --device "$tmp" --pushes "$pushes" --seed 1 --json > "$tmp/evaluate_walk_device_seed1.json"
"$exe" evaluate walk --device "$tmp" --pushes "$pushes" --seed 1 "${own_pushes[@]}" --json \
    > "$tmp/evaluate_walk_device_own_pushes_seed1.json"
set +e
"$exe" validate --device "$tmp" --suite torques --out "$tmp/validate_torques" > "$tmp/validate_torques.log" 2>&1
rc=$?
set -e
[ $rc -le 1 ] || { cat "$tmp/validate_torques.log"; exit 1; }
python3 - "$tmp" "$cmd" "$(git rev-parse HEAD)" "$(( $(date +%s) - t0 ))" "$pushes" "$dest" "${own_pushes[*]}" <<'PY'
import csv, json, os, sys, datetime
tmp, cmd, commit, score_s, pushes, dest, own = sys.argv[1:8]
own = own.replace(tmp, dest)  # the boundary file is renamed with the directory
# The scores name the directory they were made in; name the shipped one instead.
for root, _, files in os.walk(tmp):
    for name in files:
        path = os.path.join(root, name)
        scored = os.path.relpath(path, tmp).startswith(("evaluate_walk_", "validate_torques"))
        if scored and name.endswith((".json", ".html", ".gp", ".log", ".csv", ".txt", ".svg")):
            text = open(path).read()
            if tmp in text:
                open(path, "w").write(text.replace(tmp, dest))
train = json.load(open(os.path.join(tmp, "training_metadata.json")))
ev = json.load(open(os.path.join(tmp, "evaluate_walk_device_seed1.json")))
ev_own = json.load(open(os.path.join(tmp, "evaluate_walk_device_own_pushes_seed1.json")))
def paired(ev):
    d = ev["with_device"]
    return {
        "pushes": ev["pushes"], "push_distribution": ev["push_distribution"],
        "survival_rate_without_device": ev["survival_rate"],
        "survival_rate_with_device": d["survival_rate"],
        # Near a boundary the bins are of the boundary's scale, else of the magnitude.
        "by_magnitude_without": ev.get("survival_rate_by_magnitude"),
        "by_magnitude_with": d.get("survival_rate_by_magnitude"),
        "by_boundary_scale_without": ev.get("survival_rate_by_boundary_scale"),
        "by_boundary_scale_with": d.get("survival_rate_by_boundary_scale"),
        "saved_by_device": len(d["saved_by_device"]), "lost_with_device": len(d["lost_with_device"]),
        "mcnemar_exact_p": d["mcnemar_exact_p"],
        "max_exo_torque_Nm": d["max_exo_torque_Nm"],
        "trials_device_switched_on": d["trials_device_switched_on"],
        "trials_with_more_than_one_switch_on": d["trials_with_more_than_one_switch_on"],
    }
rep = os.path.join(tmp, "validate_torques", "metrics.json")
torques = json.load(open(rep)) if os.path.exists(rep) else None
meta = {
    "what": "a trained recovery device (issue 8): MLP 2x64 from the device's delayed sensors to hip torques, gated by its fall predictor",
    "sensors": train["sensors"], "actuation": train["actuation"], "gate": train["gate"],
    "walking_policy": train["walking_policy"], "fall_predictor": train["fall_predictor"],
    "training_command": cmd, "training": {k: train.get(k) for k in ("samples", "iterations", "seed", "commit", "ranks", "last_mean_return")},
    "training_wall_time_s": float(list(csv.DictReader(open(os.path.join(tmp, "log.csv"))))[-1]["wall_time_s"]),
    "commit_at_shipping": commit,
    "shipped_utc": datetime.datetime.utcnow().isoformat(timespec="seconds") + "Z",
    "scores": {
        "evaluate_walk_device_seed1": paired(ev),
        "evaluate_walk_device_own_pushes_seed1": paired(ev_own),
        "validate_torques": None if torques is None else {
            "passed": torques["passed"],
            "checks": [{k: c.get(k) for k in ("name", "value", "comparison", "threshold", "unit", "pass")} for c in torques["checks"]],
            "metrics": torques["metrics"],
        },
    },
    "score_commands": [
        f"exoguard evaluate walk --device {dest} --pushes {pushes} --seed 1 --json",
        f"exoguard evaluate walk --device {dest} --pushes {pushes} --seed 1 {own} --json",
        f"exoguard validate --device {dest} --suite torques",
    ],
    "score_wall_time_s": int(score_s),
    "score_note": "scored in a temporary directory under trained/ that was then renamed to the shipped one",
}
json.dump(meta, open(os.path.join(tmp, "metadata.json"), "w"), indent=2)
PY
rm -rf "$dest"
mv "$tmp" "$dest"
trap - EXIT
echo "shipped $dest"
