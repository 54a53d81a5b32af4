#!/usr/bin/env python3
"""A Markdown table of several devices scored on the same paired pushes, and what the best of them
chosen push by push after the fact would save.

    studies/paired_probe_table.py EVALUATE_JSON...

Each file is the output of `exoguard evaluate walk --device DEV --json` (its "with_device" part
pairs each push alone and with the device). All files must hold the same pushes (same walker, seed,
count and distribution): the union of the devices' saves is then the falls that some device saves.
Rows: the file's name without .json, the walker alone, with the device, saved, lost, McNemar's
exact p. Files of different pushes, or without "with_device", exit 2 naming the file.
"""
import json
import os
import sys


def main(paths):
    if not paths:
        sys.exit(__doc__)
    runs = []
    for p in paths:
        try:
            with open(p) as f:
                d = json.load(f)
        except (OSError, json.JSONDecodeError) as e:
            print(f"paired_probe_table: {p}: {e}", file=sys.stderr)
            return 2
        if "with_device" not in d:
            print(f"paired_probe_table: {p}: field 'with_device' missing (evaluate walk --device DEV --json)",
                  file=sys.stderr)
            return 2
        runs.append((p, d))
    key = lambda d: (d.get("policy"), d.get("seed"), d.get("pushes"), json.dumps(d.get("push_distribution"), sort_keys=True))
    for p, d in runs[1:]:
        if key(d) != key(runs[0][1]):
            print(f"paired_probe_table: {p}: not the pushes of {runs[0][0]} (policy, seed, pushes or distribution differ)",
                  file=sys.stderr)
            return 2
    first = runs[0][1]
    n = first["pushes"]
    falls_alone = round(n * (1 - first["survival_rate"]))
    print("| device | walker alone | with the device | saved | lost | McNemar exact p |")
    print("|---|---|---|---|---|---|")
    saved_any = set()
    for p, d in runs:
        w = d["with_device"]
        saved = {s["trial"] for s in w["saved_by_device"]}
        saved_any |= saved
        print(f"| {os.path.basename(p)[:-5] if p.endswith('.json') else p} | {100 * d['survival_rate']:.0f} % "
              f"| {100 * w['survival_rate']:.0f} % | {len(saved)} | {len(w['lost_with_device'])} "
              f"| {w['mcnemar_exact_p']:.2g} |")
    print()
    print(f"The best of the {len(runs)} chosen push by push saves {len(saved_any)} of the {falls_alone} falls "
          f"of the walker alone (trials {', '.join(str(t) for t in sorted(saved_any)) or 'none'}).")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
