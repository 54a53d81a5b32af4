#!/usr/bin/env python3
"""A Markdown table of walker snapshots scored over several start phases.

    studies/trials8_table.py SUMMARY.json [SUMMARY.json ...]

Each SUMMARY is the trials_summary.json that `exoguard validate --policy P --trials 8 --suite
gait_cycle --suite joint_angles --suite hip_loop --suite foot_placement --no-figures --out DIR`
writes (committed as SNAPSHOT/validate_trials8_summary.json). A row each, named by the snapshot's
directory: checks passed per trial, trials passing every check, foot placement (trials passed,
median error) against the Wang-type model and Hof's rule, the hip angle and hip moment range
errors (medians; in brackets the trials passing the angle's), and the trial-failures of the knee and
ankle checks together. Then the mean checks per trial over the rows. Exit 2 on a malformed file.
"""
import json
import os
import statistics
import sys


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    print("| policy | checks per trial (of 20) | trials passing all | foot placement, Wang-type | Hof | "
          "hip range error l / r (trials passing) | hip moment range error l / r | knee and ankle trial-failures |")
    print("|---|---|---|---|---|---|---|---|")
    scores = []
    for p in sys.argv[1:]:
        try:
            d = json.load(open(p))
            n = d["num_trials"]
            c = {x["name"]: x for x in d["checks"]}
            per_trial = sum(x["trials_passed"] for x in d["checks"]) / n
            w, h = c["foot_placement.wang_max_error"], c["foot_placement.hof_max_error"]
            hl, hr = c["joint_angles.left.hip_range_error"], c["joint_angles.right.hip_range_error"]
            ml, mr = c["hip_loop.left.moment_range_error"], c["hip_loop.right.moment_range_error"]
            ka = sum(n - x["trials_passed"] for x in d["checks"]
                     if x["name"].startswith("joint_angles") and ("knee" in x["name"] or "ankle" in x["name"]))
            all_passed = d["trials_all_passed"]
        except (OSError, ValueError, KeyError) as e:
            print(f"trials8_table: {p}: {e!r}", file=sys.stderr)
            sys.exit(2)
        name = os.path.basename(os.path.dirname(os.path.abspath(p)))
        scores.append(per_trial)
        print(f"| {name} | {per_trial:.2f} | {all_passed} of {n} | {w['trials_passed']} of {n}, {w['median']:.1f} cm | "
              f"{h['trials_passed']} of {n}, {h['median']:.1f} cm | {hl['median']:+.0f} / {hr['median']:+.0f} % "
              f"({hl['trials_passed']}, {hr['trials_passed']} of {n}) | {ml['median']:+.0f} / {mr['median']:+.0f} % | {ka} |")
    print(f"\nmean checks per trial over the {len(scores)} rows: {statistics.mean(scores):.2f}")


if __name__ == "__main__":
    main()
