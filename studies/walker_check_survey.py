#!/usr/bin/env python3
"""Issue 5's validation checks over every scored walker snapshot in the repository.

    studies/walker_check_survey.py [TRAINED_DIR]      (default: trained)

Reads TRAINED_DIR/*/snapshots/*/validate_trials4_summary.json (what `exoguard policy score`
writes: `exoguard validate --trials 4`, four start phases) and prints, per training run and over
all of them: the snapshots, the median over snapshots of each leg's median hip range error
(% of Winter's 32.8 deg range), the share of leg-trials inside the check's band, and the share of
snapshots that pass the check on both legs in all four trials. The last line is the clip's own
value, which every summary carries as its "baseline" (the retargeted DeepMimic clip the walkers
imitate). Then, for every check, the share of all snapshots that pass it in every trial, and the
share that pass every check in every trial. Why: the hip range is the check a closer imitation of
the clip fails, and foot placement the one no phase-locked walker passes (learning/README.md,
"Session 26"); this shows them over everything trained, not one snapshot.
Exit 2 when no summary is found or one is malformed (naming it).
"""
import glob
import json
import os
import statistics
import sys

NAMES = ("joint_angles.left.hip_range_error", "joint_angles.right.hip_range_error")


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "trained"
    paths = sorted(glob.glob(os.path.join(root, "*", "snapshots", "*", "validate_trials4_summary.json")))
    if not paths:
        print(f"walker_check_survey: no {root}/*/snapshots/*/validate_trials4_summary.json", file=sys.stderr)
        sys.exit(2)
    runs = {}
    every = {}  # check -> [snapshots passing in every trial, snapshots]
    all_pass = 0
    clip = set()
    band = None
    for p in paths:
        try:
            d = json.load(open(p))
            checks = {c["name"]: c for c in d["checks"]}
            legs = [checks[n] for n in NAMES]
        except (OSError, ValueError, KeyError) as e:
            print(f"walker_check_survey: {p}: {e!r}", file=sys.stderr)
            sys.exit(2)
        band = legs[0]["threshold"]
        n = d["num_trials"]
        for name, c in checks.items():
            e = every.setdefault(name, [0, 0])
            e[0] += c["trials_passed"] == n
            e[1] += 1
        all_pass += all(c["trials_passed"] == n for c in checks.values())
        for c in legs:
            if "baseline" in c:
                clip.add(round(c["baseline"]["value"], 1))
        run = p.split(os.sep)[-4]
        runs.setdefault(run, []).append({
            "medians": [c["median"] for c in legs],
            "passed": sum(c["trials_passed"] for c in legs),
            "evaluated": sum(c["trials_evaluated"] for c in legs),
        })

    def row(name, snaps):
        left = statistics.median(s["medians"][0] for s in snaps)
        right = statistics.median(s["medians"][1] for s in snaps)
        inside = sum(s["passed"] for s in snaps) / sum(s["evaluated"] for s in snaps)
        both = sum(s["passed"] == s["evaluated"] for s in snaps) / len(snaps)
        return f"| {name} | {len(snaps)} | {left:+.1f} / {right:+.1f} % | {100 * inside:.0f} % | {100 * both:.0f} % |"

    print(f"hip range error against Winter's, band {band} %")
    print("| run | snapshots | median hip range error (l / r) | leg-trials inside the band | snapshots passing in every trial |")
    print("|---|---|---|---|---|")
    for run in sorted(runs):
        print(row(run, runs[run]))
    print(row("all", [s for v in runs.values() for s in v]))
    print("the clip's own: " + (", ".join(f"{v:+.1f} %" for v in sorted(clip)) if clip else "not in these summaries"))
    total = sum(len(v) for v in runs.values())
    print()
    print(f"every check over all {total} snapshots")
    print("| check | snapshots passing it in every trial |")
    print("|---|---|")
    for name in sorted(every, key=lambda k: (every[k][0] / every[k][1], k)):
        passed, seen = every[name]
        print(f"| {name} | {passed} of {seen} ({100 * passed / seen:.0f} %) |")
    print(f"| every check | {all_pass} of {total} ({100 * all_pass / total:.0f} %) |")


if __name__ == "__main__":
    main()
