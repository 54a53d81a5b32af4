#!/usr/bin/env python3
"""Writes tests/data/spine_goldens/: the spine goldens (tools/spine_goldens.py) from one binary.

    python3 tools/write_spine_goldens.py --exe build/cli/exoguard [--commit SHA] [--case NAME]...

Run it only with a binary built from a commit whose outputs are the reference, before a change
that must not alter them. --commit names the commit the binary was built from in metadata.json;
without it the script records this repository's HEAD, which is only right when the binary was
built from a clean HEAD.
"""

import argparse
import datetime
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import spine_goldens  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(REPO, "tests", "data", "spine_goldens")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--exe", required=True, help="the exoguard binary that writes the goldens")
    ap.add_argument("--commit", help="the commit the binary was built from (default: HEAD)")
    ap.add_argument("--case", action="append", help="only these cases (default: all)")
    a = ap.parse_args()
    exe = os.path.abspath(a.exe)
    commit = a.commit or subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO, capture_output=True,
                                        text=True, check=True).stdout.strip()
    names = {c["name"] for c in spine_goldens.CASES}
    for n in a.case or []:
        if n not in names:
            sys.exit("write_spine_goldens: --case {}: expected one of {}".format(n, ", ".join(sorted(names))))
    os.makedirs(OUT, exist_ok=True)
    meta_path = os.path.join(OUT, "metadata.json")
    meta = json.load(open(meta_path)) if os.path.exists(meta_path) else {"cases": {}}
    meta["about"] = ("Goldens of the one control step, written by tools/write_spine_goldens.py; "
                     "checked by tests/regression/check_spine_goldens.py")
    for case in spine_goldens.CASES:
        if a.case and case["name"] not in a.case:
            continue
        t0 = time.time()
        kept = spine_goldens.run_case(exe, REPO, case)
        tmp = os.path.join(OUT, case["name"] + ".json.tmp")
        with open(tmp, "w") as f:
            json.dump(kept, f, indent=1)
            f.write("\n")
        os.replace(tmp, os.path.join(OUT, case["name"] + ".json"))
        meta["cases"][case["name"]] = {
            "command": "exoguard " + " ".join(case["args"]),
            "commit": commit,
            "written": datetime.date.today().isoformat(),
            "wall_seconds_to_write": round(time.time() - t0, 1),
        }
        print("{}: {:.0f} s".format(case["name"], time.time() - t0), flush=True)
    with open(meta_path + ".tmp", "w") as f:
        json.dump(meta, f, indent=1)
        f.write("\n")
    os.replace(meta_path + ".tmp", meta_path)


if __name__ == "__main__":
    main()
