#!/usr/bin/env python3
"""A Markdown table of a walking run's scored snapshots, one row per snapshot.

    studies/snapshot_scores_table.py RUN/snapshots [--reference POLICY_DIR]...

Each SNAPSHOT directory (named by its iteration) holds what `exoguard policy score SNAPSHOT`
wrote: metadata.json ("scores"), validate_trials4_summary.json; and, if present,
authority_hold30.json (the hips' response to a held 30 N m device torque: "hip_l"/"hip_r" with
"dq_mean_deg" and "own_torque_change_mean_Nm"). A --reference row (e.g. trained/walk) is scored the
same way and comes first. The columns are issue 5's: the 60 s unpushed walk, the pushes survived
overall and at 0-200 N, the validation checks passed per trial, and the medians over the trials of
the checks that fail most (hip angle range, hip moment range, ankle r, foot placement).
A snapshot without scores is listed as not scored; a malformed file is an error naming it (exit 2).
"""
import json
import os
import sys


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        sys.exit(f"snapshot_scores_table: {path}: {e}")


def median_of(checks, name):
    c = checks.get(name)
    return c["median"] if c else float("nan")


def row(label, d):
    meta_path = os.path.join(d, "metadata.json")
    val_path = os.path.join(d, "validate_trials4_summary.json")
    if not (os.path.exists(meta_path) and os.path.exists(val_path)):
        return f"| {label} | not scored | | | | | | | | |"
    meta = load(meta_path)
    if "scores" not in meta:
        sys.exit(f"snapshot_scores_table: {meta_path}: field 'scores' missing (run exoguard policy score)")
    s = meta["scores"]
    checks = {c["name"]: c for c in load(val_path)["checks"]}
    sim = s["simulate_60s"]
    walk = "60 s" if not sim["fell"] else f"fell {sim['fall_time_s']:.1f} s"
    ev = s["evaluate_walk_200_seed1"]
    low = ev["survival_rate_by_magnitude"]["0-200"]
    v = s["validate_trials4"]
    auth = ""
    a_path = os.path.join(d, "authority_hold30.json")
    if os.path.exists(a_path):
        a = load(a_path)
        auth = (f"{a['hip_l']['dq_mean_deg']:.1f} / {a['hip_r']['dq_mean_deg']:.1f}")
    return (f"| {label} | {walk} | {100 * ev['survival_rate']:.1f} % | {100 * low:.1f} % "
            f"| {v['checks_passed_per_trial']:.2f} "
            f"| {median_of(checks, 'joint_angles.left.hip_range_error'):+.0f} / "
            f"{median_of(checks, 'joint_angles.right.hip_range_error'):+.0f} % "
            f"| {median_of(checks, 'hip_loop.left.moment_range_error'):+.0f} / "
            f"{median_of(checks, 'hip_loop.right.moment_range_error'):+.0f} % "
            f"| {median_of(checks, 'joint_angles.left.ankle_pearson_r'):.2f} / "
            f"{median_of(checks, 'joint_angles.right.ankle_pearson_r'):.2f} "
            f"| {median_of(checks, 'foot_placement.wang_max_error'):.1f} cm | {auth} |")


def main(argv):
    refs = []
    args = []
    i = 0
    while i < len(argv):
        if argv[i] == "--reference":
            if i + 1 >= len(argv):
                sys.exit("snapshot_scores_table: --reference needs a directory")
            refs.append(argv[i + 1])
            i += 2
        else:
            args.append(argv[i])
            i += 1
    if len(args) != 1:
        sys.exit(__doc__)
    root = args[0]
    if not os.path.isdir(root):
        print(f"snapshot_scores_table: {root}: not a directory", file=sys.stderr)
        return 2
    snaps = sorted((n for n in os.listdir(root) if n.isdigit()), key=int)
    print("| policy | 60 s walk | pushes survived | 0-200 N | checks per trial | hip range error (l / r) "
          "| hip moment range error | ankle r | foot placement (Wang, worst) | hip flexion under 30 N m (l / r, deg) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in refs:
        print(row(r, r))
    for n in snaps:
        print(row(n, os.path.join(root, n)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
