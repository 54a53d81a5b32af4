#!/usr/bin/env bash
# How much a held device torque moves a walking policy's hips (issue 8's device authority):
#   studies/hip_authority.sh POLICY_DIR [EXOGUARD] [DEVICE] [TORQUE_NM]
# The walker walks 8 s twice wearing DEVICE's gate, predictor and delays (default
# trained/recovery-imu+encoder-sagittal) with a policy that holds TORQUE_NM (default 30) at both
# hips from the first switch-on, and with one that holds 0 N m (studies/constant_torque_device.py; the
# gate opens at once). Over the 0.3 s after the switch-on it prints, as JSON, per hip: the mean and
# final extra hip flexion (deg), the mean change of the walker's own hip flexion torque (N m; about
# -TORQUE_NM when its servos cancel the device) and the device's mean torque; and whether each walk fell.
set -euo pipefail
policy=$1; exe=${2:-build/cli/exoguard}; device=${3:-trained/recovery-imu+encoder-sagittal}; tau=${4:-30}
[ -f "$policy/policy.exgp" ] || { echo "hip_authority: $policy/policy.exgp: no such file" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/hip_authority.XXXXXX")
trap 'rm -rf "$work"' EXIT
python3 "$here/constant_torque_device.py" "$device" "$work/dev-hold" "$tau" "$tau" 0.000001 > /dev/null
python3 "$here/constant_torque_device.py" "$device" "$work/dev-zero" 0 0 0.000001 > /dev/null
for d in hold zero; do
    "$exe" simulate --policy "$policy" --device "$work/dev-$d" --duration 8 --out "$work/$d" --json > "$work/$d.json"
done
python3 - "$work" "$policy" "$device" "$tau" <<'PY'
import csv, json, math, sys
work, policy, device, tau = sys.argv[1:5]
def load(d):
    return list(csv.DictReader(open(f"{work}/{d}/trajectory.csv"))), json.load(open(f"{work}/{d}.json"))
hold, jh = load("hold")
zero, jz = load("zero")
iv = jh.get("device_active_intervals") or []
if not iv:
    sys.exit(f"hip_authority: the device never switched on in the {jh.get('duration_s', 8)} s walk")
t_on = iv[0][0] if isinstance(iv[0], list) else iv[0]["start_s"]
out = {"policy": policy, "device": device, "held_torque_Nm": float(tau), "switch_on_s": t_on, "window_s": 0.3,
       "fell_holding": jh["fell"], "fall_time_holding_s": jh.get("fall_time_s"), "fell_at_zero": jz["fell"]}
for side in "lr":
    dq, dtau, exo = [], [], []
    for a, b in zip(hold, zero):
        if t_on <= float(a["time_s"]) <= t_on + 0.3:
            dq.append(math.degrees(float(a[f"hip_flexion_{side}_rad"]) - float(b[f"hip_flexion_{side}_rad"])))
            dtau.append(float(a[f"hip_flexion_{side}_torque_Nm"]) - float(b[f"hip_flexion_{side}_torque_Nm"]))
            exo.append(float(a[f"exo_flexion_{side}_Nm"]))
    out[f"hip_{side}"] = {"dq_mean_deg": sum(dq) / len(dq), "dq_end_deg": dq[-1],
                          "own_torque_change_mean_Nm": sum(dtau) / len(dtau), "exo_mean_Nm": sum(exo) / len(exo)}
print(json.dumps(out, indent=1))
PY
