#!/usr/bin/env python3
"""Outcome shares of a recovery run's gated episodes per block of iterations.

    studies/episode_outcome_shares.py RUN/episode_stats.csv [...] [--block N]

Reads rank 0's `episode_stats.csv` (what `exoguard train recovery` writes) and prints, for each block
of N iterations (30 by default), recovered / fell / time limit as % of the episodes that ended in it.
The session_* counters restart at each --resume, so each row's increment is taken within its session.
"""
import argparse
import csv
import sys

KEYS = ["session_recovered", "session_fell", "session_time_limits"]


def fail(msg):
    print(f"episode_outcome_shares.py: {msg}", file=sys.stderr)
    sys.exit(2)


def shares(path, block):
    try:
        rows = list(csv.DictReader(open(path)))
        counts = [[int(r[k]) for k in KEYS + ["session_episodes"]] for r in rows]
    except (OSError, KeyError, ValueError) as e:
        fail(f"{path}: {e} (expected the episode_stats.csv of exoguard train recovery)")
    inc, prev = [], None
    for cur in counts:
        same_session = prev is not None and cur[3] >= prev[3]
        inc.append([c - p for c, p in zip(cur[:3], prev[:3])] if same_session else cur[:3])
        prev = cur
    out = []
    for i in range(0, len(rows), block):
        s = [sum(x[j] for x in inc[i:i + block]) for j in range(3)]
        n = sum(s)
        last = rows[min(i + block, len(rows)) - 1]["iteration"]
        out.append(f"{rows[i]['iteration']}-{last}: " + ("/".join(f"{100 * v / n:.0f}" for v in s) if n else "none ended"))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="+")
    ap.add_argument("--block", type=int, default=30, help="iterations per block")
    a = ap.parse_args()
    if a.block < 1:
        fail(f"--block = {a.block}: expected >= 1")
    print("recovered / fell / time limit, % of the episodes that ended")
    for f in a.files:
        print(f, "  ".join(shares(f, a.block)))


if __name__ == "__main__":
    main()
