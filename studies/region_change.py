#!/usr/bin/env python3
"""Paired change of stability regions at several onsets: a device's against a reference's.

    studies/region_change.py REFERENCE_DIR DEVICE_DIR [--json]

Each directory is what `exoguard stability --onsets K --out DIR` writes (region.json, region.csv and
region_onsetK.csv), e.g. the walker alone (`--device none`) and the walker with a device, with the
same walker, timing and search. Regions pair only if their pushes came at the same times, which the
tool checks. It prints, per onset, the areas and the change of the device's area against the
reference's; their mean and sample SD and at how many onsets the area grew; and, over all onsets,
the mean change of the boundary per 45-degree sector of push directions and how many
(onset, direction) pairs are better, worse or the same. Exit 2 on a missing file or unpaired regions.
"""
import argparse
import csv
import json
import os
import statistics
import sys


def fail(msg):
    print(f"region_change.py: {msg}", file=sys.stderr)
    sys.exit(2)


def read_run(d):
    path = os.path.join(d, "region.json")
    try:
        run = json.load(open(path))
    except (OSError, json.JSONDecodeError) as e:
        fail(f"{path}: {e} (expected the region.json of `exoguard stability --onsets K --out {d}`)")
    onsets = run.get("onsets") or [{"area_N2": run["area_N2"], "push_time_s": run["push_time_s"]}]
    regions = []
    for k in range(len(onsets)):
        name = "region.csv" if k == 0 else f"region_onset{k + 1}.csv"
        p = os.path.join(d, name)
        try:
            rows = list(csv.DictReader(line for line in open(p) if not line.startswith("#")))
            regions.append({float(r["direction_deg"]): float(r["max_survived_N"]) for r in rows})
        except (OSError, KeyError, ValueError) as e:
            fail(f"{p}: {e} (expected columns direction_deg, max_survived_N)")
    return onsets, regions


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("reference")
    ap.add_argument("device")
    ap.add_argument("--json", action="store_true", help="the same as JSON on stdout")
    a = ap.parse_args()
    ref_onsets, ref_regions = read_run(a.reference)
    dev_onsets, dev_regions = read_run(a.device)
    if len(ref_onsets) != len(dev_onsets):
        fail(f"{len(ref_onsets)} onsets in {a.reference}, {len(dev_onsets)} in {a.device}: expected the same number")
    changes, sectors, better, worse, same = [], {}, 0, 0, 0
    rows = []
    for k, (r, d) in enumerate(zip(ref_onsets, dev_onsets)):
        if abs(r["push_time_s"] - d["push_time_s"]) > 1e-9:
            fail(f"onset {k + 1}: push at {r['push_time_s']} s in {a.reference}, {d['push_time_s']} s in "
                 f"{a.device}: the regions are not paired")
        if set(ref_regions[k]) != set(dev_regions[k]):
            fail(f"onset {k + 1}: the two regions have different directions")
        c = 100.0 * (d["area_N2"] / r["area_N2"] - 1.0)
        changes.append(c)
        rows.append({"onset": k + 1, "push_time_s": r["push_time_s"], "reference_area_N2": r["area_N2"],
                     "device_area_N2": d["area_N2"], "change_pct": c})
        for deg, n_ref in ref_regions[k].items():
            diff = dev_regions[k][deg] - n_ref
            sectors.setdefault(int(deg // 45) * 45, []).append(diff)
            better += diff > 0
            worse += diff < 0
            same += diff == 0
    out = {
        "reference": a.reference, "device": a.device, "onsets": rows,
        "change_pct_mean": statistics.mean(changes),
        "change_pct_sd": statistics.stdev(changes) if len(changes) > 1 else 0.0,
        "onsets_with_gain": sum(c > 0 for c in changes),
        "boundary_change_N_by_sector": {f"{s} to {s + 45} deg": statistics.mean(v) for s, v in sorted(sectors.items())},
        "direction_pairs": {"better": better, "worse": worse, "same": same},
    }
    if a.json:
        json.dump(out, sys.stdout, indent=1)
        print()
        return
    for r in rows:
        print(f"onset {r['onset']} (push at {r['push_time_s']:.3f} s): {r['reference_area_N2']:.4g} -> "
              f"{r['device_area_N2']:.4g} N^2, {r['change_pct']:+.1f} %")
    print(f"mean {out['change_pct_mean']:+.1f} +- {out['change_pct_sd']:.1f} % (sample SD); "
          f"larger at {out['onsets_with_gain']} of {len(rows)} onsets")
    print("boundary change by sector (mean N): " +
          ", ".join(f"{k} {v:+.0f}" for k, v in out["boundary_change_N_by_sector"].items()))
    print(f"(onset, direction) pairs: {better} better, {worse} worse, {same} the same")


if __name__ == "__main__":
    main()
