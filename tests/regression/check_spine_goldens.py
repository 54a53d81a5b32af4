#!/usr/bin/env python3
"""Runs the spine golden cases with a binary and compares them bit for bit with
tests/data/spine_goldens/ (tools/spine_goldens.py says what is kept).

    python3 tests/regression/check_spine_goldens.py --exe build/cli/exoguard [--case NAME]...

Exit 0 when every case equals its golden, 1 when one differs or its golden is missing.
"""

import argparse
import json
import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "tools"))
import spine_goldens  # noqa: E402

GOLDENS = os.path.join(REPO, "tests", "data", "spine_goldens")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--exe", required=True)
    ap.add_argument("--case", action="append", help="only these cases (default: all)")
    a = ap.parse_args()
    failed = 0
    for case in spine_goldens.CASES:
        if a.case and case["name"] not in a.case:
            continue
        path = os.path.join(GOLDENS, case["name"] + ".json")
        if not os.path.exists(path):
            print("FAIL {}: no golden at {}".format(case["name"], os.path.relpath(path, REPO)))
            failed += 1
            continue
        golden = json.load(open(path))
        now = spine_goldens.run_case(os.path.abspath(a.exe), REPO, case)
        diff = spine_goldens.differences(golden, now)
        if diff:
            failed += 1
            print("FAIL {}: differs from the golden:\n  {}".format(case["name"], "\n  ".join(diff)))
        else:
            print("ok   {}".format(case["name"]))
        for f in spine_goldens.new_fields(golden, now):
            print("note {}: {} is new (not in the golden)".format(case["name"], f))
    print("{} passed, {} failed".format(
        sum(1 for c in spine_goldens.CASES if not a.case or c["name"] in a.case) - failed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
