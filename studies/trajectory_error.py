#!/usr/bin/env python3
"""Largest difference between two `exoguard simulate --out` trajectories, up to a time.

    studies/trajectory_error.py REF_DIR RUN_DIR [--until T ...]

For each T (s; default 0.1 0.5 1.0): the largest pelvis position difference (m) and the largest
joint angle difference (rad, the 23 actuated coordinates) over the rows with time <= T, and the
coordinate and time of the latter. Both runs must write on the same 2 ms grid (they do: one row per
control step). Used by bench/README.md, "Implicit damping", to compare integrators on a walk.
"""
import argparse
import csv
import math
import sys


def load(path):
    with open(path + "/trajectory.csv", newline="") as f:
        return list(csv.DictReader(f))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("ref")
    ap.add_argument("run")
    ap.add_argument("--until", type=float, nargs="+", default=[0.1, 0.5, 1.0])
    a = ap.parse_args()
    ref, run = load(a.ref), load(a.run)
    pelvis = ["pelvis_m_x", "pelvis_m_y", "pelvis_m_z"]
    joints = [c for c in ref[0] if c.endswith("_rad")][:23]
    if len(joints) != 23 or any(c not in ref[0] for c in pelvis):
        sys.exit(f"trajectory_error: {a.ref}/trajectory.csv lacks the pelvis or the 23 joint columns")
    for T in a.until:
        ep = eq = tq = 0.0
        cq = ""
        for r0, r1 in zip(ref, run):
            t0 = float(r0["time_s"])
            if t0 > T + 1e-9:
                break
            if abs(t0 - float(r1["time_s"])) > 1e-9:
                sys.exit(f"trajectory_error: the rows part at t = {t0} s: not the same time grid")
            ep = max(ep, math.sqrt(sum((float(r1[c]) - float(r0[c])) ** 2 for c in pelvis)))
            for c in joints:
                e = abs(float(r1[c]) - float(r0[c]))
                if e > eq:
                    eq, tq, cq = e, t0, c
        print(f"until {T:g} s: pelvis {ep:.2e} m, joints {eq:.2e} rad ({cq} at {tq:.3f} s)")


if __name__ == "__main__":
    main()
